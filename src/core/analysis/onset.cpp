#include "core/analysis/onset.h"

#include <algorithm>
#include <cmath>

namespace geste::analysis {

bool OnsetOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!std::isfinite(baseline_s) || baseline_s <= 0.0) return fail("baseline_s must be > 0 s");
  if (!std::isfinite(k_sigma) || k_sigma < 0.0) return fail("k_sigma must be a finite number >= 0");
  if (!std::isfinite(min_duration_s) || min_duration_s < 0.0) {
    return fail("min_duration_s must be a finite number >= 0 s");
  }
  if (max_delay_s && (!std::isfinite(*max_delay_s) || *max_delay_s < 0.0)) {
    return fail("max_delay_s must be a finite number >= 0 s");
  }
  return true;
}

Result<std::optional<Onset>> detectOnset(std::span<const double> x, const TimeBase& time,
                                         double trigger_s, const OnsetOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("onset: " + why);
  const std::size_t n = x.size();
  if (time.size() != n) return Error::processing("onset: one time per sample is needed");
  if (n == 0 || !std::isfinite(trigger_s) || trigger_s < time.at(0) || trigger_s > time.at(n - 1)) {
    return Error::input("onset: the trigger time is outside the recording");
  }
  // First sample at or after the trigger (times are non-decreasing).
  std::size_t first = 0;
  while (first < n && time.at(first) < trigger_s) ++first;
  double sum = 0.0, sum_sq = 0.0;
  std::size_t count = 0;
  const double baseline_start = trigger_s - options.baseline_s;
  for (std::size_t i = first; i-- > 0 && time.at(i) >= baseline_start;) {
    sum += x[i];
    ++count;
  }
  if (count < 2) {
    return Error::input("onset: fewer than 2 baseline samples in the " +
                        std::to_string(options.baseline_s) + " s before the trigger");
  }
  const double mean = sum / static_cast<double>(count);
  for (std::size_t i = first - count; i < first; ++i) sum_sq += (x[i] - mean) * (x[i] - mean);
  const double sigma = std::sqrt(sum_sq / static_cast<double>(count));
  const double threshold = options.k_sigma * sigma;

  const double dt = time.meanStepS();
  const std::size_t needed = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(options.min_duration_s / dt)));
  auto beyond = [&](double v) {
    switch (options.direction) {
      case OnsetDirection::kAbove: return v - mean > threshold;
      case OnsetDirection::kBelow: return mean - v > threshold;
      case OnsetDirection::kEither: break;
    }
    return std::abs(v - mean) > threshold;
  };
  std::size_t run = 0;
  for (std::size_t i = first; i < n; ++i) {
    if (options.max_delay_s && time.at(i) - trigger_s > *options.max_delay_s && run == 0) break;
    run = beyond(x[i]) ? run + 1 : 0;
    if (run == needed) {
      const std::size_t onset = i + 1 - needed;
      Onset out;
      out.sample = onset;
      out.time_s = time.at(onset);
      out.reaction_time_s = out.time_s - trigger_s;
      out.baseline_mean = mean;
      out.baseline_sigma = sigma;
      out.threshold = threshold;
      return std::optional<Onset>(out);
    }
  }
  return std::optional<Onset>();
}

std::optional<std::size_t> findTriggerEdge(std::span<const double> trigger, double threshold,
                                           EdgeDirection direction, std::size_t from) {
  for (std::size_t i = std::max<std::size_t>(from, 1); i < trigger.size(); ++i) {
    const bool crossed = direction == EdgeDirection::kRising
                             ? trigger[i - 1] < threshold && trigger[i] >= threshold
                             : trigger[i - 1] >= threshold && trigger[i] < threshold;
    if (crossed) return i;
  }
  return std::nullopt;
}

}  // namespace geste::analysis
