#pragma once
// Centred moving average and running median over a window of samples. At the ends the window
// is cut to the samples that exist (no padding invents values), which is what
// pandas.Series.rolling(window, center=True, min_periods=1).mean() / .median() compute
// (tests/data/dsp/smoothing.json).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace geste::dsp {

struct MovingAverageOptions {
  // Window length [samples]: odd (centred), at least 1 (1 = unchanged).
  std::size_t window_samples = 5;
  bool isValid(std::string* why) const;
};

// Mean of x[i − w/2 .. i + w/2] cut to [0, n). A running sum with Neumaier compensation keeps
// the error at a few ulps even over hours of samples (a plain running sum drifts).
Result<std::vector<double>> movingAverage(std::span<const double> x,
                                          const MovingAverageOptions& options = {});

struct RunningMedianOptions {
  // Window length [samples]: odd (centred), at least 1.
  std::size_t window_samples = 5;
  bool isValid(std::string* why) const;
};

// Median of the same windows (the mean of the two middle values when a cut window holds an
// even number of samples). Rejects outliers that a moving average would smear. Cost: a sorted
// window updated in place, O(w) per sample (fast for windows up to a few thousand samples).
Result<std::vector<double>> runningMedian(std::span<const double> x,
                                          const RunningMedianOptions& options = {});

// The odd window length nearest to `window_s` seconds at `sample_rate_hz` (at least 1).
std::size_t oddWindowSamples(double window_s, double sample_rate_hz);

}  // namespace geste::dsp
