#pragma once
// Trend removal and numerical differentiation, with the definitions of scipy.signal.detrend and
// numpy.gradient (tests/data/dsp/smoothing.json), so scripts and Geste agree.

#include <span>
#include <vector>

#include "core/common/result.h"

namespace geste::dsp {

enum class DetrendType {
  kConstant,  // subtract the mean
  kLinear,    // subtract the least-squares line through the samples (against sample index)
};

// scipy.signal.detrend(x, type=...) with no break points. The line is fitted against the sample
// index, i.e. time for uniformly sampled data. An empty input gives an empty output.
std::vector<double> detrend(std::span<const double> x, DetrendType type = DetrendType::kLinear);

// numpy.gradient(x, 1 / sample_rate_hz): central differences (x[i+1] − x[i−1]) / (2·dt)
// inside, one-sided differences at both ends [units of x per second]. Needs 2 samples or more
// and a positive finite rate.
Result<std::vector<double>> derivative(std::span<const double> x, double sample_rate_hz);

// numpy.gradient(x, times_s) for irregular sampling: the second-order accurate three-point
// formula on uneven steps inside, one-sided differences at the ends. `times_s` must be strictly
// increasing, finite and as long as `x`.
Result<std::vector<double>> derivative(std::span<const double> x,
                                       std::span<const double> times_s);

}  // namespace geste::dsp
