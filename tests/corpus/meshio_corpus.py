"""meshio's side of the corpus test: files written by meshio itself, and meshio reading back.

  meshio_corpus.py write SOURCE.vtk OUTDIR
      reads SOURCE (a legacy VTK file with CellEntityIds region tags) and writes it in every
      format and encoding meshio writes that meshswap reads, under the region names a meshio
      user would give each format (gmsh:physical and gmsh:geometrical for .msh, medit:ref for
      .mesh, the source's CellEntityIds for .vtk and .vtu); prints the names written, one per
      line. .vtu: meshio's default (binary, zlib-compressed), binary uncompressed, and ascii
      (whose coordinates meshio rounds to 12 significant digits).
      Not msh 4.1: from a mesh without gmsh:dim_tags (which only a .msh read gives) meshio 5
      writes no $Entities, and gmsh itself refuses the file ("Unknown entity"): see write-msh41.
  meshio_corpus.py write-msh41 SOURCE.msh OUTDIR
      reads SOURCE (a .msh file gmsh wrote) and writes it again as msh 4.1, ASCII and binary:
      read from a .msh, meshio has the gmsh:dim_tags it needs to write $Entities; prints the
      names written.
  meshio_corpus.py read FILE
      prints what meshio reads from FILE as JSON: the number of points, the number of cells
      of each type, and the region tag of each cell of the mesh's own dimension (from the
      first of CellEntityIds, gmsh:geometrical, gmsh:physical, medit:ref it finds).
"""
import json
import sys

import meshio
import meshio.vtk
import meshio.vtu
import numpy

REGION_NAMES = ("CellEntityIds", "gmsh:geometrical", "gmsh:physical", "medit:ref")
TOP_TYPES = ("tetra", "triangle")  # the mesh's own cells, 3D first


def with_regions(mesh, names):
    """`mesh` with its cell data replaced by the region tags under each of `names`."""
    tags = [numpy.asarray(block, dtype=numpy.int64).ravel() for block in mesh.cell_data["CellEntityIds"]]
    return meshio.Mesh(mesh.points, mesh.cells, cell_data={name: tags for name in names})


def write(source, outdir):
    mesh = meshio.read(source)
    plain = with_regions(mesh, ["CellEntityIds"])
    gmsh = with_regions(mesh, ["gmsh:physical", "gmsh:geometrical"])
    medit = with_regions(mesh, ["medit:ref"])
    files = {
        "meshio-51-ascii.vtk": lambda f: meshio.vtk.write(f, plain, fmt_version="5.1", binary=False),
        "meshio-51-binary.vtk": lambda f: meshio.vtk.write(f, plain, fmt_version="5.1", binary=True),
        "meshio-42-ascii.vtk": lambda f: meshio.vtk.write(f, plain, fmt_version="4.2", binary=False),
        "meshio-42-binary.vtk": lambda f: meshio.vtk.write(f, plain, fmt_version="4.2", binary=True),
        "meshio-22-ascii.msh": lambda f: meshio.write(f, gmsh, file_format="gmsh22", binary=False),
        "meshio-22-binary.msh": lambda f: meshio.write(f, gmsh, file_format="gmsh22", binary=True),
        "meshio-ascii.mesh": lambda f: meshio.write(f, medit, file_format="medit"),
        "meshio-zlib.vtu": lambda f: meshio.write(f, plain, file_format="vtu"),
        "meshio-binary.vtu": lambda f: meshio.vtu.write(f, plain, binary=True, compression=None),
        "meshio-ascii.vtu": lambda f: meshio.vtu.write(f, plain, binary=False),
    }
    for name, writer in files.items():
        writer(f"{outdir}/{name}")
        print(name)


def write_msh41(source, outdir):
    mesh = meshio.read(source)
    for name, binary in (("meshio-41-ascii.msh", False), ("meshio-41-binary.msh", True)):
        meshio.write(f"{outdir}/{name}", mesh, file_format="gmsh", binary=binary)
        print(name)


def read(file):
    mesh = meshio.read(file)
    cells = {}
    for block in mesh.cells:
        cells[block.type] = cells.get(block.type, 0) + len(block.data)
    top = next((t for t in TOP_TYPES if t in cells), None)
    regions = []
    for name in REGION_NAMES:
        if name in mesh.cell_data:
            for block, data in zip(mesh.cells, mesh.cell_data[name]):
                if block.type == top:
                    regions += [int(v) for v in numpy.asarray(data).ravel()]
            break
    print(json.dumps({"points": len(mesh.points), "cells": cells, "regions": regions}))


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "write":
        write(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "write-msh41":
        write_msh41(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "read":
        read(sys.argv[2])
    else:
        sys.exit(__doc__)
