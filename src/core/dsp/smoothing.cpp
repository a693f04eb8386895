#include "core/dsp/smoothing.h"

#include <algorithm>
#include <cmath>

namespace geste::dsp {
namespace {

bool checkWindow(std::size_t window_samples, std::string* why) {
  if (window_samples == 0 || window_samples % 2 == 0) {
    if (why != nullptr) {
      *why = "the window must be an odd number of samples (centred), found " +
             std::to_string(window_samples);
    }
    return false;
  }
  return true;
}

// Neumaier's compensated sum: `sum + compensation` is the exact running total to a few ulps.
struct CompensatedSum {
  double sum = 0.0;
  double compensation = 0.0;

  void add(double v) {
    const double t = sum + v;
    if (std::fabs(sum) >= std::fabs(v)) {
      compensation += (sum - t) + v;
    } else {
      compensation += (v - t) + sum;
    }
    sum = t;
  }
  double value() const { return sum + compensation; }
};

// NaN would poison a running sum for good and breaks the sorted window's ordering.
bool allFinite(std::span<const double> x, std::string* why) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      *why = "sample " + std::to_string(i) + " is not a finite number";
      return false;
    }
  }
  return true;
}

}  // namespace

bool MovingAverageOptions::isValid(std::string* why) const {
  return checkWindow(window_samples, why);
}

bool RunningMedianOptions::isValid(std::string* why) const {
  return checkWindow(window_samples, why);
}

Result<std::vector<double>> movingAverage(std::span<const double> x,
                                          const MovingAverageOptions& options) {
  std::string why;
  if (!options.isValid(&why) || !allFinite(x, &why)) {
    return Error::input("moving average: " + why);
  }
  const std::size_t n = x.size();
  const std::size_t half = options.window_samples / 2;
  std::vector<double> out(n);
  CompensatedSum sum;
  // The window of sample i is [lo, hi): add samples up to i + half, drop those before i − half.
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t want_hi = std::min(n, i + half + 1);
    while (hi < want_hi) sum.add(x[hi++]);
    const std::size_t want_lo = i > half ? i - half : 0;
    while (lo < want_lo) sum.add(-x[lo++]);
    out[i] = sum.value() / static_cast<double>(hi - lo);
  }
  return out;
}

Result<std::vector<double>> runningMedian(std::span<const double> x,
                                          const RunningMedianOptions& options) {
  std::string why;
  if (!options.isValid(&why) || !allFinite(x, &why)) {
    return Error::input("running median: " + why);
  }
  const std::size_t n = x.size();
  const std::size_t half = options.window_samples / 2;
  std::vector<double> out(n);
  std::vector<double> window;  // sorted
  window.reserve(std::min(n, options.window_samples));
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t want_hi = std::min(n, i + half + 1);
    for (; hi < want_hi; ++hi) {
      window.insert(std::upper_bound(window.begin(), window.end(), x[hi]), x[hi]);
    }
    const std::size_t want_lo = i > half ? i - half : 0;
    for (; lo < want_lo; ++lo) window.erase(std::lower_bound(window.begin(), window.end(), x[lo]));
    const std::size_t m = window.size();
    out[i] = m % 2 == 1 ? window[m / 2] : 0.5 * (window[m / 2 - 1] + window[m / 2]);
  }
  return out;
}

std::size_t oddWindowSamples(double window_s, double sample_rate_hz) {
  const double samples = window_s * sample_rate_hz;
  if (!(samples >= 1.0)) return 1;
  // Nearest odd integer: 2·round((s − 1) / 2) + 1.
  return 2 * static_cast<std::size_t>(std::llround((samples - 1.0) / 2.0)) + 1;
}

}  // namespace geste::dsp
