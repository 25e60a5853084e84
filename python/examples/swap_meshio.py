"""Swaps a tetrahedral mesh read by meshio and prints its smallest dihedral angle before and
after: python3 swap_meshio.py IN OUT (any format meshio reads and writes)."""
import sys

import meshio
import numpy

import meshswap


def min_dihedral_degrees(points, tets):
    """The smallest dihedral angle over the tets, in degrees."""
    p = points[tets]  # (m, 4, 3)
    smallest = 180.0
    for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        k, l = (v for v in range(4) if v not in (i, j))
        edge = p[:, j] - p[:, i]
        n1 = numpy.cross(edge, p[:, k] - p[:, i])
        n2 = numpy.cross(edge, p[:, l] - p[:, i])
        # n1, n2: the two faces' normals, each the edge crossed with the way to its third
        # vertex, so the angle between them is the angle between the faces inside the tet.
        cos = numpy.einsum("ij,ij->i", n1, n2) / numpy.linalg.norm(n1, axis=1) / numpy.linalg.norm(n2, axis=1)
        smallest = min(smallest, numpy.degrees(numpy.arccos(numpy.clip(cos, -1, 1))).min())
    return smallest


mesh = meshio.read(sys.argv[1])
swapped = meshswap.swap_meshio(mesh, criterion="delaunay,max-min-sine")
meshio.write(sys.argv[2], swapped)
print(f"min dihedral before {min_dihedral_degrees(mesh.points, mesh.cells_dict['tetra']):.2f} "
      f"after {min_dihedral_degrees(swapped.points, swapped.cells_dict['tetra']):.2f} degrees")
