"""meshswap: better triangle and tetrahedral meshes by swapping, vertices never moved.

    import meshswap
    result = meshswap.swap(points, cells, criterion="delaunay,max-min-sine")
    result.cells, result.regions, result.report

    mesh = meshswap.swap_meshio(meshio.read("in.vtk"), criterion="max-min-sine")

The same swap as `meshswap swap` (its native linkage), on numpy arrays: the same cells come
out. A mesh error (an index out of range, a flat cell, a facet on three cells, a bad option)
raises ValueError with the command line's message; Ctrl-C stops a swap with
KeyboardInterrupt and returns nothing.
"""
import json
from dataclasses import dataclass

import numpy

from . import _meshswap

# The cell data names a region tag is found under in a meshio mesh, most preferred first
# (the names meshswap's VTK reader looks for).
REGION_NAMES = _meshswap.REGION_NAMES


@dataclass
class Result:
    cells: numpy.ndarray    # (m, 3) triangles or (m, 4) tets, indices into the points given
    regions: numpy.ndarray  # (m,) the region of each cell
    report: dict            # as `meshswap swap --report` writes it, and reoriented_cells


def swap(points, cells, *, regions=None, criterion="delaunay", minimize=False, recursion=True,
         edge_swap=True, boundary_mutable=False, max_edge_ring=32, attack=True, only_worse_than=None,
         time_limit=None, threads=None, patch_cells=None, stats="basic"):
    """Swaps the mesh (points (n, 2) or (n, 3); cells (m, 3) or (m, 4)) until nothing improves it.

    points are only read: an (n, 3) float64 array in C order (meshio's points) is read in place,
    never copied, until swap returns; another layout or type is converted once.

    criterion: "delaunay", "max-min-sine", "min-max-angle", a comma-separated list or a list of
    those, run in order; or a callable measure(cell) -> float of a cell's (k, 3) vertex
    coordinates (positively oriented), whose worst value over the cells a swap changes must
    improve: the smallest rises, or with minimize=True the largest falls.
    regions: one positive integer per cell, or None for one region. The boundary and the
    interfaces between regions are kept (in 3D with boundary_mutable, coplanar boundary faces
    of one flat side may be reconnected). Inverted cells are re-oriented first and counted in
    report["reoriented_cells"].
    max_edge_ring: 3D, edge swaps of at most this many tets (3..32). attack: 3D quality
    criteria, once the face passes find nothing, attack the bad tets (a dihedral under 23.6 or
    over 156.4 degrees) by edge swaps and multi-face removal (False: `--no-attack`).
    only_worse_than: 3D, degrees; work only around tets with a dihedral under it or over 180
    minus it (`--only-worse-than`). time_limit: 3D, seconds; stop swapping then, the cells whole
    (report["steps"][i]["time_limit_hit"]; `--time-limit`).
    threads: 3D, swap by rounds of patches on this many threads (`meshswap swap --threads`):
    the same cells for any number; None, the serial kernel. patch_cells: the patches' size
    (None: 32768 tets, fewer blocks where the cells are long). A callable measure is called
    from every thread, one call at a time (it holds the GIL).
    stats: "basic", the report's quality without the non-Delaunay facet count; "full", with it
    (`meshswap swap --stats`).
    """
    measure = None
    if callable(criterion):
        measure, criterion = criterion, "user"
    elif not isinstance(criterion, str):
        criterion = ",".join(criterion)
    regions = None if regions is None else numpy.asarray(regions, dtype=numpy.int64).ravel()
    out_cells, out_regions, report_json, reoriented = _meshswap.swap(
        numpy.asarray(points, dtype=numpy.float64), numpy.asarray(cells, dtype=numpy.int64), regions,
        criterion, measure, minimize, recursion, edge_swap, boundary_mutable, max_edge_ring, attack,
        only_worse_than, time_limit, threads, patch_cells or 0, stats)
    report = json.loads(report_json)
    report["reoriented_cells"] = reoriented
    return Result(out_cells, out_regions, report)


def swap_meshio(mesh, **options):
    """A meshio.Mesh swapped: its tetrahedra (or, without any, its triangles) with their regions
    (the first cell data of REGION_NAMES), returned as a new meshio.Mesh of the same points with
    those cells and their regions under the same name. Lower cells are not kept."""
    import meshio

    kind = next((t for t in ("tetra", "triangle") if any(b.type == t for b in mesh.cells)), None)
    if kind is None:
        raise ValueError("the mesh has neither tetrahedra nor triangles")
    blocks = [i for i, b in enumerate(mesh.cells) if b.type == kind]
    cells = numpy.concatenate([mesh.cells[i].data for i in blocks])
    name = next((n for n in REGION_NAMES if n in mesh.cell_data), None)
    regions = None
    if name is not None:
        regions = numpy.concatenate([numpy.asarray(mesh.cell_data[name][i]).ravel() for i in blocks])
    result = swap(mesh.points, cells, regions=regions, **options)
    cell_data = {} if name is None else {name: [result.regions]}
    return meshio.Mesh(mesh.points, [(kind, result.cells)], cell_data=cell_data)
