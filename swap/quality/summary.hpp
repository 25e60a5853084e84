#pragma once
// The quality of a whole flat-array mesh (see flat_mesh.hpp) in a few numbers: what the
// client reports before and after swapping.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace meshswap::quality {

/// The angles users count cells by (in degrees): a cell's smallest under each of the first,
/// its largest over each of the second.
inline constexpr std::array<double, 4> kSmallAngleCounts{5, 10, 20, 30};
inline constexpr std::array<double, 3> kLargeAngleCounts{150, 160, 170};

/// "Angles" are the 3 angles of each triangle (2D) or the 6 dihedrals of each tet (3D).
/// For a mesh without cells, every field but dim is 0.
struct QualitySummary {
  int dim;
  std::size_t cells;
  double min_angle_deg, max_angle_deg;  // over all angles
  std::array<std::size_t, 18> angle_bins;  // bin k: [10k, 10k + 10) degrees; bin 17 holds 180
  std::array<std::size_t, 4> cells_min_below;  // cells whose smallest angle is < kSmallAngleCounts[i]
  std::array<std::size_t, 3> cells_max_above;  // cells whose largest angle is > kLargeAngleCounts[i]
  double mean_min_sine;                    // mean over cells of the min sine of its angles
  std::optional<std::size_t> non_delaunay_facets;  // interior facets, each once (see delaunay.hpp);
                                                   // counted by Statistics::full only

  /// The counts users quote most: cells with an angle under 10 degrees, over 160.
  std::size_t cells_min_below_10() const { return cells_min_below[1]; }
  std::size_t cells_max_above_160() const { return cells_max_above[1]; }
};
static_assert(kSmallAngleCounts[1] == 10 && kLargeAngleCounts[1] == 160);

/// basic: the angles, one pass over the cells. full: also the non-Delaunay facets, which
/// matches every facet with its neighbour and tests each interior one (about as long again).
enum class Statistics { basic, full };

/// Throws std::invalid_argument as check_flat_mesh does, and (full) as interior_facets does.
QualitySummary summarize_quality(int dim, std::span<const double> xyz,
                                 const std::vector<std::uint32_t>& cells, Statistics statistics = Statistics::full);

}  // namespace meshswap::quality
