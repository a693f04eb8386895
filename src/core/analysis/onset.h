#pragma once
// Reaction time: after a trigger (a start signal at a known time, or the edge of a trigger
// channel logged with the sensor), the first instant the motion begins.
//
// The rule: a baseline before the trigger gives the statistic's mean μ and standard deviation
// σ; the onset is the first sample at or after the trigger from which the statistic stays
// beyond μ ± k·σ for at least min_duration_s (so one noise spike is not a start). The
// reaction time is t_onset − t_trigger. Rejected: a fixed threshold in units, which would
// have to be retuned for every sensor, gain and statistic.

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::analysis {

enum class OnsetDirection {
  kEither,  // |x − μ| > k·σ
  kAbove,   // x > μ + k·σ
  kBelow,   // x < μ − k·σ
};

struct OnsetOptions {
  double baseline_s = 0.5;       // the baseline ends at the trigger and lasts this [s]
  double k_sigma = 3.0;          // threshold in baseline standard deviations [-]
  // The statistic must stay beyond the threshold this long [s] (at least one sample).
  double min_duration_s = 0.02;
  OnsetDirection direction = OnsetDirection::kEither;
  std::optional<double> max_delay_s;  // search no further than this after the trigger [s]

  bool isValid(std::string* why) const;
};

struct Onset {
  std::size_t sample = 0;
  double time_s = 0.0;           // time of the onset sample [s]
  double reaction_time_s = 0.0;  // time_s − trigger [s]
  double baseline_mean = 0.0;    // μ
  double baseline_sigma = 0.0;   // σ (population)
  double threshold = 0.0;        // k·σ, the distance from μ that counts
};

// `x` (e.g. |a| − g, or the acceleration along the expected direction) on `time`. nullopt when
// the statistic never leaves the band long enough. Errors: sizes differ, invalid options, a
// trigger outside the series, fewer than 2 baseline samples before it.
Result<std::optional<Onset>> detectOnset(std::span<const double> x, const TimeBase& time,
                                         double trigger_s, const OnsetOptions& options = {});

enum class EdgeDirection { kRising, kFalling };

// The first sample at or after `from` where the trigger channel crosses `threshold` (rising:
// the previous sample below, this one at or above; falling: the reverse), or nullopt.
std::optional<std::size_t> findTriggerEdge(std::span<const double> trigger, double threshold,
                                           EdgeDirection direction = EdgeDirection::kRising,
                                           std::size_t from = 0);

}  // namespace geste::analysis
