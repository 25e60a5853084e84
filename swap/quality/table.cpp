#include "quality/table.hpp"

#include <cstdio>
#include <string>

namespace meshswap::quality {
namespace {

std::string count_text(std::size_t n) { return std::to_string(n); }

std::string fixed_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", x);
  return buf;
}

// One line per figure:  <label, 26 wide> <before, 12 wide> [<after, 12 wide>]
class Columns {
 public:
  Columns(const QualitySummary& before, const QualitySummary* after)
      : before_(before), after_(after) {}

  template <class Field>  // Field: const QualitySummary& -> std::string
  void row(const std::string& label, const Field& field) {
    line(label, field(before_), after_ ? field(*after_) : "");
  }

  void title(const std::string& label, const std::string& b, const std::string& a) {
    line(label, b, after_ ? a : "");
  }

  const std::string& text() const { return text_; }

 private:
  void line(const std::string& label, const std::string& b, const std::string& a) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%-26s%12s%12s", label.c_str(), b.c_str(), a.c_str());
    std::string l = buf;
    l.erase(l.find_last_not_of(' ') + 1);
    text_ += l + '\n';
  }

  const QualitySummary& before_;
  const QualitySummary* after_;
  std::string text_;
};

void add_bins(Columns& t, const std::string& angle) {
  t.title(angle + "s per 10 deg", "", "");
  for (int k = 0; k < 18; ++k) {
    char label[32];
    std::snprintf(label, sizeof label, "  [%3d,%3d%c", 10 * k, 10 * k + 10, k == 17 ? ']' : ')');
    t.row(label, [k](const QualitySummary& s) { return count_text(s.angle_bins[k]); });
  }
}

}  // namespace

std::string format_quality_table(const QualitySummary& before, const QualitySummary* after) {
  const std::string angle = before.dim == 3 ? "dihedral" : "angle";
  const std::string cells = before.dim == 3 ? "tets" : "triangles";
  using S = const QualitySummary&;
  Columns t(before, after);
  if (after) t.title("", "before", "after");
  t.row(cells, [](S s) { return count_text(s.cells); });
  t.row("min " + angle + " (deg)", [](S s) { return fixed_text(s.min_angle_deg); });
  t.row("max " + angle + " (deg)", [](S s) { return fixed_text(s.max_angle_deg); });
  const auto counts_by_angle = [&](const char* which, const auto& angles, auto counts) {
    for (std::size_t i = 0; i < angles.size(); ++i) {
      t.row(cells + " with " + which + std::to_string(static_cast<int>(angles[i])) + " deg",
            [i, counts](S s) { return count_text((s.*counts)[i]); });
    }
  };
  counts_by_angle("min < ", kSmallAngleCounts, &QualitySummary::cells_min_below);
  counts_by_angle("max > ", kLargeAngleCounts, &QualitySummary::cells_max_above);
  t.row("mean min sine", [](S s) { return fixed_text(s.mean_min_sine); });
  if (before.non_delaunay_facets && (!after || after->non_delaunay_facets))
    t.row("non-Delaunay facets", [](S s) { return count_text(*s.non_delaunay_facets); });
  add_bins(t, angle);
  return t.text();
}

}  // namespace meshswap::quality
