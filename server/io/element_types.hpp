#pragma once
// The node counts of the .msh element types numbered 1 to 31 (gmsh's GmshDefines.h: points,
// lines, triangles, quadrangles, tetrahedra, hexahedra, prisms and pyramids of the first
// orders), so that reading a .msh file of them needs no gmsh (internal to io/).
// test_gmsh_files holds every entry to gmsh's own count.
#include <array>

namespace meshswap::io::detail {

inline constexpr std::array<int, 32> kMshNodesPerType{
    0,                             // no type 0
    2,  3,  4,  4,  8,  6,  5,     // 1-7: line, triangle, quadrangle, tetrahedron, hexahedron, prism, pyramid
    3,  6,  9,  10, 27, 18, 14,    // 8-14: their second order (complete)
    1,                             // 15: point
    8,  20, 15, 13,                // 16-19: quadrangle, hexahedron, prism, pyramid of second order (incomplete)
    9,  10, 12, 15, 15, 21,        // 20-25: triangles of orders 3 (incomplete, complete), 4 (incomplete, complete), 5
    4,  5,  6,                     // 26-28: lines of orders 3, 4, 5
    20, 35, 56,                    // 29-31: tetrahedra of orders 3, 4, 5
};

/// The node count of a listed type; 0 for a type not listed here (gmsh may know it).
constexpr int listed_nodes_per_type(int type) {
  return type > 0 && type < static_cast<int>(kMshNodesPerType.size()) ? kMshNodesPerType[type] : 0;
}

}  // namespace meshswap::io::detail
