#pragma once
// BlockGrid: the box of a mesh cut into n x n x n equal blocks, for the worst-first queue
// (worst_first_queue.hpp). A face's block is the one holding the corner of its vertices'
// bounding box that is lowest on every axis. That corner is a per-axis minimum, so it does
// not depend on the order the vertices come in, nor does the block on how a linkage numbers
// anything: every linkage puts every face in the same block. Points outside the box (none,
// when the box holds every vertex) go to the nearest block.
//
//   blocks are numbered x fastest, then y, then z:   block = x + n (y + n z)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace meshswap::swap {

class BlockGrid {
 public:
  using Point = std::array<double, 3>;

  /// One block: every face in block 0.
  BlockGrid() = default;

  /// n >= 1 blocks along each axis of the box [lo, hi].
  BlockGrid(const Point& lo, const Point& hi, std::uint32_t n) : lo_(lo), n_(std::max<std::uint32_t>(n, 1)) {
    for (std::size_t a = 0; a < 3; ++a) {
      const double side = hi[a] - lo[a];
      scale_[a] = side > 0 ? n_ / side : 0;
    }
  }

  /// Blocks along each axis for a mesh of `faces` faces: 1 below `blocked_from` faces (or
  /// when faces_per_block is 0), else ~faces_per_block in each, the cube root of their ratio
  /// rounded.
  static std::uint32_t blocks_per_axis(std::size_t faces, std::size_t faces_per_block, std::size_t blocked_from) {
    if (faces_per_block == 0 || faces < blocked_from) return 1;
    const double per_axis = std::round(std::cbrt(static_cast<double>(faces) / static_cast<double>(faces_per_block)));
    return static_cast<std::uint32_t>(std::clamp(per_axis, 1.0, 1024.0));
  }

  std::uint32_t blocks() const { return n_ * n_ * n_; }

  /// The block of the lowest corner of three points' bounding box.
  std::uint32_t block_of(const Point& p, const Point& q, const Point& r) const {
    if (n_ == 1) return 0;
    std::array<std::uint32_t, 3> at{};
    for (std::size_t a = 0; a < 3; ++a) at[a] = slab(a, std::min({p[a], q[a], r[a]}));
    return at[0] + n_ * (at[1] + n_ * at[2]);
  }

 private:
  // floor(t) is the integer part of t for t >= 1, so the conversion alone takes it, in fewer
  // instructions than std::floor.
  std::uint32_t slab(std::size_t axis, double x) const {
    const double t = (x - lo_[axis]) * scale_[axis];
    if (!(t >= 1)) return 0;  // in the first slab, below the box, or NaN
    return t >= n_ ? n_ - 1 : static_cast<std::uint32_t>(t);
  }

  Point lo_{};
  Point scale_{};  // blocks per unit length along each axis
  std::uint32_t n_ = 1;
};

}  // namespace meshswap::swap
