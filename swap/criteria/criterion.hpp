#pragma once
// The swap criteria of the paper's Appendix II and the user-defined quality measure.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace meshswap::swap {

enum class Criterion { delaunay, max_min_sine, min_max_angle, user };

/// "delaunay", "max-min-sine", "min-max-angle", "user" (the command line's names).
const char* criterion_name(Criterion c);
std::optional<Criterion> parse_criterion(std::string_view name);

/// The paper's QualMeasure: a cell quality supplied by the user. The swap keeps the worst
/// cell of a configuration as good as possible: the smallest quality when should_minimize()
/// is false, the largest when it is true.
class QualMeasure {
 public:
  virtual ~QualMeasure() = default;
  /// cell: the dim+1 vertex coordinates (x, y, z) of a triangle or tetrahedron, positively
  /// oriented.
  virtual double calc_quality(std::span<const std::array<double, 3>> cell) const = 0;
  virtual bool should_minimize() const = 0;
};

/// A quality-driven swap must improve its configuration's worst cell by more than this
/// (absolute; sines lie in [0, 1], angles are in radians): rounding can never make two
/// configurations each look better than the other, so swapping always terminates.
inline constexpr double kImprovementMargin = 1e-12;

}  // namespace meshswap::swap
