#include "core/io/time_tracker.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace geste::io {
namespace {
constexpr double kJitter = 1e-6;  // accepted deviation from the grid, relative to the step
constexpr double kEps = std::numeric_limits<double>::epsilon();
}  // namespace

TimeTracker::Verdict TimeTracker::add(double t_s, double quantum_s) {
  if (count_ == 0) {
    times_.reserve(std::min(expected_rows_ + 1, kExactRows));
    times_.assign(1, t_s);
    t0_ = t_s;
    q0_ = quantum_s;
    last_ = t_s;
    lo_ = -std::numeric_limits<double>::infinity();
    hi_ = std::numeric_limits<double>::infinity();
    count_ = 1;
    return Verdict::kOk;
  }
  if (t_s < last_) return Verdict::kNotIncreasing;
  if (uniform_) {
    const double j = static_cast<double>(count_);
    const double d = t_s - t0_;
    // Printing errs by at most half a quantum each way when it rounds, and by up to a whole
    // quantum in one direction when it truncates: either way t_j - t_0 is off by at most the
    // larger quantum. Plus the jitter and the rounding of the doubles themselves.
    const double tol = std::max(quantum_s, q0_) + kJitter * std::abs(d / j) +
                       4 * kEps * std::max(std::abs(t_s), std::abs(t0_));
    // Divide only when the bound moves (rarely, once the interval has narrowed).
    const double lo = (d - tol) > lo_ * j ? (d - tol) / j : lo_;
    const double hi = (d + tol) < hi_ * j ? (d + tol) / j : hi_;
    if (lo <= hi && hi > 0.0) {
      lo_ = lo;
      hi_ = hi;
      if (count_ < kExactRows) times_.push_back(t_s);
      last_ = t_s;
      ++count_;
      return Verdict::kOk;
    }
    // A refused time leaves the tracker as it was, so that a damaged row can be left out
    // (ReadOptions::skip_bad_rows) and the rows after it tracked as if it were not there.
    const std::size_t kept = times_.size();
    if (!switchToExplicit()) return Verdict::kNotIncreasing;  // no positive step so far
    if (t_s <= times_.back()) {
      times_.resize(kept);
      uniform_ = true;
      return Verdict::kNotIncreasing;
    }
    irregular_from_ = count_;
  }
  if (!uniform_) {
    if (times_.empty() || t_s <= times_.back()) return Verdict::kNotIncreasing;
    times_.push_back(t_s);
  }
  last_ = t_s;
  ++count_;
  return Verdict::kOk;
}

bool TimeTracker::switchToExplicit() {
  double step = count_ >= 2 ? (last_ - t0_) / static_cast<double>(count_ - 1) : 0.0;
  if (count_ >= 2) step = std::clamp(step, lo_, hi_);
  // Repeated times (allowed while a uniform step explained them) have no explicit form.
  const bool repeated = std::adjacent_find(times_.begin(), times_.end(),
                                           std::greater_equal<double>()) != times_.end();
  if (repeated || (count_ > times_.size() && !(step > 0.0))) return false;
  uniform_ = false;
  times_.reserve(std::max(expected_rows_, count_ + 1));
  for (std::size_t i = times_.size(); i < count_; ++i) {
    times_.push_back(t0_ + static_cast<double>(i) * step);
  }
  return true;
}

bool TimeTracker::fits(double step_s) const {
  if (count_ < 2) return step_s > 0.0;
  return uniform_ && step_s > 0.0 && lo_ <= step_s && step_s <= hi_;
}

std::optional<TimeBase> TimeTracker::finish(const std::vector<double>& preferred_rates_hz) {
  if (count_ == 0) return std::nullopt;
  if (!uniform_) return TimeBase::explicitTimes(std::move(times_));
  for (const double r : preferred_rates_hz) {
    if (r > 0.0 && std::isfinite(r) && fits(1.0 / r)) return TimeBase::uniform(r, t0_, count_);
  }
  if (count_ == 1) return TimeBase::explicitTimes({t0_});
  const double mean = (last_ - t0_) / static_cast<double>(count_ - 1);
  if (!(mean > 0.0)) return std::nullopt;
  if (!std::isfinite(1.0 / std::clamp(mean, lo_, hi_))) {
    // Steps so small that no rate is a double (subnormal seconds): the exact times if all
    // were kept, else nothing usable.
    const bool increasing = std::adjacent_find(times_.begin(), times_.end(),
                                               std::greater_equal<double>()) == times_.end();
    if (times_.size() == count_ && increasing) return TimeBase::explicitTimes(std::move(times_));
    return std::nullopt;
  }
  // A round rate (200 Hz) or a round step (0.0003 s) when one fits: it is what the logger was
  // set to, and what the user will recognise.
  const double rate = 1.0 / mean;
  double scale = 1.0;
  for (int decimals = 0; decimals <= 6; ++decimals, scale *= 10.0) {
    const double r = std::round(rate * scale) / scale;
    if (r > 0.0 && fits(1.0 / r)) return TimeBase::uniform(r, t0_, count_);
  }
  scale = 10.0;
  for (int decimals = 1; decimals <= 12; ++decimals, scale *= 10.0) {
    const double s = std::round(mean * scale) / scale;
    if (s > 0.0 && fits(s)) return TimeBase::uniform(1.0 / s, t0_, count_);
  }
  return TimeBase::uniform(1.0 / std::clamp(mean, lo_, hi_), t0_, count_);
}

}  // namespace geste::io
