#include "gen/cube_model.hpp"

#include <algorithm>
#include <cassert>
#include <string>

#include "geometry/predicates.hpp"

namespace meshswap::gen::cube {
namespace {

bool bit(std::uint32_t c, int axis) { return ((c >> axis) & 1u) != 0; }

// Edge index 4a + r of the edge along axis a through corner c.
int edge_through(int axis, std::uint32_t c) {
  const int lower = axis == 0 ? 1 : 0;
  const int upper = axis == 2 ? 1 : 2;
  return 4 * axis + static_cast<int>(bit(c, lower)) + 2 * static_cast<int>(bit(c, upper));
}

// The four edges of face (axis, side): along each other axis b, through the corners with
// x_axis = side and x_b = -1.
std::vector<int> face_edge_tags(int axis, int side) {
  std::vector<int> tags;
  for (std::uint32_t c = 0; c < kCorners; ++c) {
    for (int b = 0; b < 3; ++b) {
      if (b != axis && bit(c, axis) == (side == 1) && !bit(c, b)) tags.push_back(edge_through(b, c) + 1);
    }
  }
  std::sort(tags.begin(), tags.end());
  return tags;
}

const char* face_name(int axis, int side) {
  static const char* const names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  return names[axis][side];
}

}  // namespace

std::vector<double> corner_xyz() {
  std::vector<double> xyz;
  for (std::uint32_t c = 0; c < kCorners; ++c) {
    for (int a = 0; a < 3; ++a) xyz.push_back(bit(c, a) ? 1.0 : -1.0);
  }
  return xyz;
}

std::vector<std::uint32_t> kuhn_tets() {
  const std::vector<double> xyz = corner_xyz();
  std::array<int, 3> axes = {0, 1, 2};
  std::vector<std::uint32_t> tets;
  do {
    const std::uint32_t a = 1u << axes[0], ab = a | (1u << axes[1]);
    std::array<std::uint32_t, 4> tet = {0, a, ab, 7};
    if (geom::orient3d(&xyz[3 * tet[0]], &xyz[3 * tet[1]], &xyz[3 * tet[2]], &xyz[3 * tet[3]]) < 0) {
      std::swap(tet[1], tet[2]);  // odd permutations of the axes mirror the tet
    }
    tets.insert(tets.end(), tet.begin(), tet.end());
  } while (std::next_permutation(axes.begin(), axes.end()));
  return tets;
}

std::array<std::uint32_t, 2> edge_corners(int e) {
  assert(e >= 0 && e < kEdges);
  const int axis = e / 4, r = e % 4;
  const int lower = axis == 0 ? 1 : 0;
  const int upper = axis == 2 ? 1 : 2;
  const std::uint32_t c = (static_cast<std::uint32_t>(r & 1) << lower) |
                          (static_cast<std::uint32_t>(r >> 1) << upper);
  return {c, c | (1u << axis)};
}

io::ModelRef face_of(const std::array<std::uint32_t, 3>& corners) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const bool all = std::all_of(corners.begin(), corners.end(),
                                   [&](std::uint32_t c) { return bit(c, axis) == (side == 1); });
      if (all) return {2, 2 * axis + side + 1};
    }
  }
  assert(false && "triangle not on a cube face");
  return {};
}

std::vector<io::ModelEntity> model() {
  std::vector<io::ModelEntity> out;
  for (int c = 0; c < kCorners; ++c) out.push_back({{0, c + 1}, "", {}});
  for (int e = 0; e < kEdges; ++e) {
    const auto ends = edge_corners(e);
    out.push_back({{1, e + 1}, "", {static_cast<int>(ends[0]) + 1, static_cast<int>(ends[1]) + 1}});
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      out.push_back({{2, 2 * axis + side + 1}, face_name(axis, side), face_edge_tags(axis, side)});
    }
  }
  out.push_back({kRegion, "", {1, 2, 3, 4, 5, 6}});
  return out;
}

std::vector<io::PhysicalGroup> physicals() {
  return {{2, 1, "boundary", {1, 2, 3, 4, 5, 6}}, {3, 1, "domain", {1}}};
}

}  // namespace meshswap::gen::cube
