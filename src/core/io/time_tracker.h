#pragma once
// Decides, while streaming, whether a time column is uniform, without storing it.
//
// The column is uniform when one step s fits every row: |t_j - t_0 - j·s| <= tol_j, where
// tol_j is the printed precision of t_j and t_0 (a 6-decimal column is exact to 1e-6 s, and a
// clock printed in whole milliseconds is exact to 1 ms), plus a jitter of 1e-6 of the step and
// the rounding of the doubles. Each row bounds s to an interval; the column is uniform while the
// intersection of those intervals is not empty — O(1) per row, exact, and a slow drift cannot
// slip through (checking only consecutive differences would accept one).
// Rejected: a least-squares fit at the end (needs the times stored: +1/8 of the memory of an
// 8-column file) and a fixed relative tolerance (refuses %g-printed times whose precision falls
// as they grow, and a 3 kHz clock printed with 6 decimals).
//
// Once no step fits, the tracker switches to explicit times. The first kExactRows times are
// always kept as read (512 KiB), so a column that is irregular from its start — jittery
// timestamps, the usual case — keeps its exact values; rows beyond that, seen while the column
// still looked uniform, are put back on the last fitting grid (each was within its tolerance
// of it).

#include <cstddef>
#include <optional>
#include <vector>

#include "core/model/session.h"

namespace geste::io {

class TimeTracker {
 public:
  enum class Verdict {
    kOk,
    kNotIncreasing,  // t went backwards, or repeated where no uniform step explains it
  };

  // `expected_rows` reserves the explicit-times vector if it is ever needed (untouched
  // reserved pages cost no memory).
  static constexpr std::size_t kExactRows = 1 << 16;

  explicit TimeTracker(std::size_t expected_rows = 0) : expected_rows_(expected_rows) {}

  // One row's time [s] and the resolution of its text [s].
  Verdict add(double t_s, double quantum_s);

  std::size_t count() const { return count_; }
  bool uniform() const { return uniform_; }
  // Row index (0-based) of the first row no uniform step fits; nullopt while uniform.
  std::optional<std::size_t> irregularFrom() const { return irregular_from_; }
  double first() const { return t0_; }
  double last() const { return last_; }
  // Bounds of the steps that fit every row so far [s] (meaningful while uniform, count >= 2).
  double stepLow() const { return lo_; }
  double stepHigh() const { return hi_; }
  // True when a step of `step_s` fits every row so far.
  bool fits(double step_s) const;

  // The time base. A uniform column takes, in order, the first of `preferred_rates_hz` whose
  // step fits, else the round rate closest to the mean step that fits, else the mean step.
  // A uniform column whose steps are not positive (a constant column) is not a time base:
  // nullopt. Explicit times need at least strictly increasing values (checked by add()).
  std::optional<TimeBase> finish(const std::vector<double>& preferred_rates_hz);

 private:
  // Uniform to explicit times; false, changing nothing, when the rows so far have no
  // explicit form (repeated times, or no positive step).
  bool switchToExplicit();

  std::size_t expected_rows_ = 0;
  std::size_t count_ = 0;
  double t0_ = 0.0;
  double q0_ = 0.0;
  double last_ = 0.0;
  double lo_ = 0.0;
  double hi_ = 0.0;
  bool uniform_ = true;
  std::optional<std::size_t> irregular_from_;
  std::vector<double> times_;  // the first kExactRows times; all of them once irregular
};

}  // namespace geste::io
