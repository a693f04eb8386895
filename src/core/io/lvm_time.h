#pragma once
// The time base of an LVM file: from X0 and Delta_X (X_Columns No) or from an X column
// (One, Multi), over one or more segments. Pure functions on numbers, apart from the parser,
// so the rules (uniformity, segments whose time restarts) are tested on their own.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::io::lvm {

// Where a segment's rows sit in the concatenated data.
struct SegmentSpan {
  std::size_t first_row = 0;
  std::size_t rows = 0;
  std::size_t line = 0;  // first line of the segment header, for messages
};

// A segment's X axis as its header gives it.
struct SegmentAxis {
  double x0_s = 0.0;
  double delta_x_s = 0.0;  // > 0
};

// The smallest step a number written as `text` can show: "0.001000" -> 1e-6,
// "1.953125E-5" -> 1e-11, "3" -> 1. It sets the tolerance of the uniformity test: each
// printed time is off by up to half of it, and the end-to-end fit of the step carries the
// last time's rounding too, so uniform times lie within one quantum of the fitted line.
double printedQuantum(std::string_view text, char decimal_separator);

// The step of `times_s` when every time lies within tolerance_s of t0 + i * step, trying
// `preferred_step_s` (the header's exact Delta_X) before the end-to-end fit; nullopt when
// the times are not uniform or there are fewer than two (then `preferred_step_s` if any).
std::optional<double> uniformStep(const std::vector<double>& times_s, double tolerance_s,
                                  std::optional<double> preferred_step_s);

// Times of X_Columns No: X0 + i * Delta_X in each segment. `axes` has one entry per span.
TimeBase impliedTime(const std::vector<SegmentSpan>& spans, const std::vector<SegmentAxis>& axes,
                     std::vector<std::string>& warnings);

// Times of an X column (strictly increasing inside each segment, as the parser checks),
// shifted where a segment restarts; uniform when they pass uniformStep. Fails only when a
// segment restarts and no step is known to continue with (single-row segments).
Result<TimeBase> columnTime(std::vector<double> times_s, double tolerance_s,
                            const std::vector<SegmentSpan>& spans, std::optional<double> delta_x_s,
                            std::vector<std::string>& warnings);

}  // namespace geste::io::lvm
