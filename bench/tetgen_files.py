#!/usr/bin/env python3
"""Converts tetrahedral meshes to and from TetGen's .node/.ele/.face files (which
Stellar reads and writes too), for bench/quality_vs.sh.

  tetgen_files.py to-tetgen IN PREFIX [--faces]
      IN (.msh, .vtk, .vtu, ... anything meshio reads) -> PREFIX.node, PREFIX.ele
      (1-based; one attribute per tet: its region, from gmsh:physical, gmsh:geometrical,
      CellEntityIds or medit:ref, else 1). --faces also writes PREFIX.face: the boundary
      facets and those between two regions, each marked with its gmsh physical surface
      tag when the input has one, else 1 (boundary) or 2 (between regions), so that
      TetGen's -r -Y keeps interfaces as well as the boundary. Each tet is written in the
      orientation Stellar takes.
  tetgen_files.py from-tetgen PREFIX OUT.vtk
      PREFIX.node + PREFIX.ele (any first index, with or without attributes) -> legacy
      VTK (binary) with a CellEntityIds cell array (the first .ele attribute, when it is a positive
      integer everywhere), the tets alone.

Coordinates are written with 17 significant digits, so a round trip keeps them exactly.
Uses numpy and meshio (Debian: python3-numpy, python3-meshio).
"""
import contextlib
import io
import sys

import meshio
import numpy as np

REGION_KEYS = ("gmsh:physical", "gmsh:geometrical", "CellEntityIds", "medit:ref")


def cell_blocks(mesh, kind):
    """(connectivity, tags or None) of every block of cell type `kind`."""
    out = []
    for i, block in enumerate(mesh.cells):
        if block.type != kind:
            continue
        tags = None
        for key in REGION_KEYS:
            if key in mesh.cell_data:
                tags = np.asarray(mesh.cell_data[key][i]).astype(np.int64).ravel()
                break
        out.append((np.asarray(block.data, dtype=np.int64), tags))
    return out


def to_tetgen(src, prefix, faces):
    with contextlib.redirect_stdout(io.StringIO()):  # meshio's gmsh reader prints a line
        mesh = meshio.read(src)
    tets, regions = [], []
    for conn, tags in cell_blocks(mesh, "tetra"):
        tets.append(conn)
        regions.append(tags if tags is not None else np.ones(len(conn), np.int64))
    if not tets:
        sys.exit(f"{src}: no tetrahedra")
    tets = np.concatenate(tets)
    regions = np.concatenate(regions)
    regions[regions <= 0] = 1
    # Keep only the vertices the tets use (gmsh files also hold curve and surface nodes).
    used, tets = np.unique(tets, return_inverse=True)
    tets = tets.reshape(-1, 4)
    pts = np.asarray(mesh.points, dtype=float)[used]
    if pts.shape[1] == 2:
        sys.exit(f"{src}: not a 3D mesh")
    # Stellar takes a tet (a, b, c, d) with Shewchuk's orient3d(a, b, c, d) =
    # det[a-d, b-d, c-d] > 0 (d below the plane of a, b, c); TetGen takes either.
    p = pts[tets]
    det = np.einsum("ij,ij->i", p[:, 0] - p[:, 3],
                    np.cross(p[:, 1] - p[:, 3], p[:, 2] - p[:, 3]))
    tets[det < 0] = tets[det < 0][:, [1, 0, 2, 3]]
    with open(prefix + ".node", "w") as f:
        f.write(f"{len(pts)} 3 0 0\n")
        for i, p in enumerate(pts):
            f.write(f"{i + 1} {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
    with open(prefix + ".ele", "w") as f:
        f.write(f"{len(tets)} 4 1\n")
        for i, (t, r) in enumerate(zip(tets, regions)):
            f.write(f"{i + 1} {t[0] + 1} {t[1] + 1} {t[2] + 1} {t[3] + 1} {r}\n")
    if faces:
        write_faces(mesh, used, tets, regions, prefix + ".face")


def write_faces(mesh, used, tets, regions, path):
    """Boundary facets and facets between two regions, with their markers."""
    # The facets of every tet, sorted by vertex so the two copies of a facet meet.
    local = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])
    tri = tets[:, local].reshape(-1, 3)
    owner = np.repeat(np.arange(len(tets)), 4)
    key = np.sort(tri, axis=1)
    order = np.lexsort(key.T[::-1])
    key, tri, owner = key[order], tri[order], owner[order]
    same = np.all(key[1:] == key[:-1], axis=1)
    keep = []
    i = 0
    while i < len(key):
        if i + 1 < len(key) and same[i]:
            if regions[owner[i]] != regions[owner[i + 1]]:
                keep.append((i, 2))
            i += 2
        else:
            keep.append((i, 1))
            i += 1
    # Markers from the input's own surface triangles, when it has physical tags.
    marker_of = {}
    renum = -np.ones(int(used.max()) + 1, np.int64)
    renum[used] = np.arange(len(used))
    for conn, tags in cell_blocks(mesh, "triangle"):
        if tags is None:
            continue
        conn = renum[conn]
        for t, m in zip(np.sort(conn, axis=1), tags):
            if t.min() >= 0:
                marker_of[tuple(t)] = int(m)
    with open(path, "w") as f:
        f.write(f"{len(keep)} 1\n")
        for n, (i, default) in enumerate(keep):
            t = tri[i]
            m = marker_of.get(tuple(key[i]), default)
            f.write(f"{n + 1} {t[0] + 1} {t[1] + 1} {t[2] + 1} {m}\n")


def numbers(path):
    """The numbers of a TetGen file, comments and blank lines left out, line by line."""
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                yield line


def from_tetgen(prefix, out):
    lines = numbers(prefix + ".node")
    n, dim, nattr, nmark = (int(x) for x in next(lines)[:4])
    if dim != 3:
        sys.exit(f"{prefix}.node: not 3D")
    index, pts = {}, np.empty((n, 3))
    for i in range(n):
        row = next(lines)
        index[int(row[0])] = i
        pts[i] = [float(x) for x in row[1:4]]
    lines = numbers(prefix + ".ele")
    m, per, nattr = (int(x) for x in next(lines)[:3])
    if per != 4:
        sys.exit(f"{prefix}.ele: {per} nodes per element, not 4")
    tets = np.empty((m, 4), np.int64)
    attr = np.ones(m)
    for i in range(m):
        row = next(lines)
        tets[i] = [index[int(x)] for x in row[1:5]]
        if nattr:
            attr[i] = float(row[5])
    cell_data = {}
    if nattr and np.all(attr == np.round(attr)) and attr.min() >= 1:
        cell_data["CellEntityIds"] = [attr.astype(np.int32)]
    meshio.write(out, meshio.Mesh(pts, [("tetra", tets)], cell_data=cell_data),
                 file_format="vtk", binary=True)


def main(argv):
    if len(argv) >= 3 and argv[0] == "to-tetgen":
        to_tetgen(argv[1], argv[2], "--faces" in argv[3:])
    elif len(argv) == 3 and argv[0] == "from-tetgen":
        from_tetgen(argv[1], argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
