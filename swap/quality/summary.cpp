#include "quality/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "quality/angles.hpp"
#include "quality/delaunay.hpp"
#include "quality/flat_mesh.hpp"

namespace meshswap::quality {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// cot θ falls from +inf to -inf as θ goes from 0 to π, so an angle's bin and the order of
// two angles follow from c / s alone: atan2 only for each cell's two extreme angles.
double cotangent(ScaledSinCos a) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return a.s > 0 ? a.c / a.s : (a.c < 0 ? -inf : inf);  // s = c = 0 is the angle 0
}

// An angle is in bin k or above iff its cotangent is <= cot(10k degrees), k = 1..17.
class CotangentBins {
 public:
  CotangentBins() {
    for (int k = 1; k <= 17; ++k) bound_[k - 1] = 1.0 / std::tan(10.0 * k / kDegreesPerRadian);
  }
  std::size_t bin(double cot) const {
    std::size_t k = 0;
    for (double b : bound_) k += cot <= b;  // no branch: angles come in no order
    return k;
  }

 private:
  std::array<double, 17> bound_{};
};

// Accumulates cells' angles into a summary; finish() makes the empty mesh all zeros.
class AngleTally {
 public:
  explicit AngleTally(QualitySummary& s) : s_(s) {
    s_.min_angle_deg = std::numeric_limits<double>::infinity();
    s_.max_angle_deg = -std::numeric_limits<double>::infinity();
  }

  template <std::size_t N>
  void add_cell(const std::array<ScaledSinCos, N>& angles) {
    ScaledSinCos smallest = angles[0], largest = angles[0];
    double most_cot = cotangent(angles[0]), least_cot = most_cot, min_sine = 1.0;
    for (const ScaledSinCos& a : angles) {
      const double cot = cotangent(a);
      ++s_.angle_bins[bins_.bin(cot)];
      if (cot > most_cot) most_cot = cot, smallest = a;
      if (cot < least_cot) least_cot = cot, largest = a;
      min_sine = std::min(min_sine, a.sine());
    }
    add_extremes(smallest.radians() * kDegreesPerRadian, largest.radians() * kDegreesPerRadian,
                 min_sine);
  }

  void finish() {
    if (s_.cells == 0) {
      s_.min_angle_deg = s_.max_angle_deg = 0.0;
      return;
    }
    s_.mean_min_sine = sum_min_sine_ / static_cast<double>(s_.cells);
  }

 private:
  void add_extremes(double lo, double hi, double min_sine) {
    s_.min_angle_deg = std::min(s_.min_angle_deg, lo);
    s_.max_angle_deg = std::max(s_.max_angle_deg, hi);
    for (std::size_t i = 0; i < kSmallAngleCounts.size(); ++i) s_.cells_min_below[i] += lo < kSmallAngleCounts[i];
    for (std::size_t i = 0; i < kLargeAngleCounts.size(); ++i) s_.cells_max_above[i] += hi > kLargeAngleCounts[i];
    sum_min_sine_ += min_sine;
  }

  QualitySummary& s_;
  CotangentBins bins_;
  double sum_min_sine_ = 0.0;
};

void tally_angles(int dim, std::span<const double> xyz, const std::vector<std::uint32_t>& cells,
                  AngleTally& tally) {
  const auto per_cell = static_cast<std::size_t>(dim + 1);
  const double* p[4] = {};
  for (std::size_t c = 0; c < cells.size(); c += per_cell) {
    for (std::size_t i = 0; i < per_cell; ++i) p[i] = &xyz[3 * std::size_t{cells[c + i]}];
    if (dim == 2) {
      tally.add_cell(triangle_sincos(p[0], p[1], p[2]));
    } else {
      tally.add_cell(tet_dihedral_sincos(p[0], p[1], p[2], p[3]));
    }
  }
}

}  // namespace

QualitySummary summarize_quality(int dim, std::span<const double> xyz,
                                 const std::vector<std::uint32_t>& cells, Statistics statistics) {
  QualitySummary s{};
  if (statistics == Statistics::full) s.non_delaunay_facets = count_non_delaunay_facets(dim, xyz, cells);  // checks the input
  else check_flat_mesh(dim, xyz, cells);
  s.dim = dim;
  s.cells = cell_count(dim, cells);
  AngleTally tally(s);
  tally_angles(dim, xyz, cells, tally);
  tally.finish();
  return s;
}

}  // namespace meshswap::quality
