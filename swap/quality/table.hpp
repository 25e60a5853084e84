#pragma once
// A plain-text table of one or two quality summaries, for a terminal.
#include <string>

#include "quality/summary.hpp"

namespace meshswap::quality {

/// Counts, min/max angle, mean min sine, non-Delaunay facets and the 18 angle bins of
/// `before`, with `after` in a second column when it is not null. Lines end in '\n'.
std::string format_quality_table(const QualitySummary& before, const QualitySummary* after);

}  // namespace meshswap::quality
