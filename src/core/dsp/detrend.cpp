#include "core/dsp/detrend.h"
#include "core/common/number_text.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace geste::dsp {
namespace {

// Pairwise summation (as numpy sums): the rounding error grows with log n, not n.
double pairwiseSum(std::span<const double> x) {
  if (x.size() <= 8) {
    double s = 0.0;
    for (double v : x) s += v;
    return s;
  }
  const std::size_t half = x.size() / 2;
  return pairwiseSum(x.first(half)) + pairwiseSum(x.subspan(half));
}

std::string number(double v) { return formatSignificant(v, 9); }

Error tooFew(std::size_t n) {
  return Error::input("a derivative needs at least 2 samples, found " + std::to_string(n));
}

}  // namespace

std::vector<double> detrend(std::span<const double> x, DetrendType type) {
  const std::size_t n = x.size();
  std::vector<double> out(x.begin(), x.end());
  if (n == 0) return out;
  const double m = pairwiseSum(x) / static_cast<double>(n);
  if (type == DetrendType::kConstant) {
    for (double& v : out) v -= m;
    return out;
  }
  // Least squares on a centred index t = i − (n−1)/2: the intercept is the mean and the slope
  // Σ t·(x − mean) / Σ t² decouples from it (no ill-conditioned normal equations, unlike a fit
  // against i itself on millions of samples).
  const double centre = 0.5 * static_cast<double>(n - 1);
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) - centre;
    sxy += t * (x[i] - m);
    sxx += t * t;
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = (x[i] - m) - slope * (static_cast<double>(i) - centre);
  }
  return out;
}

Result<std::vector<double>> derivative(std::span<const double> x, double sample_rate_hz) {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0) {
    return Error::input("a derivative needs a positive sample rate, found " +
                        number(sample_rate_hz) + " Hz");
  }
  const std::size_t n = x.size();
  if (n < 2) return tooFew(n);
  const double dt = 1.0 / sample_rate_hz;
  std::vector<double> out(n);
  out[0] = (x[1] - x[0]) / dt;
  for (std::size_t i = 1; i + 1 < n; ++i) out[i] = (x[i + 1] - x[i - 1]) / (2.0 * dt);
  out[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  return out;
}

Result<std::vector<double>> derivative(std::span<const double> x,
                                       std::span<const double> times_s) {
  const std::size_t n = x.size();
  if (times_s.size() != n) {
    return Error::input("a derivative needs one time per sample, found " +
                        std::to_string(times_s.size()) + " times for " + std::to_string(n) +
                        " samples");
  }
  if (n < 2) return tooFew(n);
  std::vector<double> dt(n - 1);
  bool uniform = true;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dt[i] = times_s[i + 1] - times_s[i];
    if (!std::isfinite(dt[i]) || dt[i] <= 0.0) {
      return Error::input("times must increase strictly, found " + number(times_s[i]) +
                          " s then " + number(times_s[i + 1]) + " s at sample " +
                          std::to_string(i + 1));
    }
    uniform = uniform && dt[i] == dt[0];
  }
  std::vector<double> out(n);
  out[0] = (x[1] - x[0]) / dt[0];
  out[n - 1] = (x[n - 1] - x[n - 2]) / dt[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (uniform) {  // numpy takes its uniform formula when every step is equal
      out[i] = (x[i + 1] - x[i - 1]) / (2.0 * dt[0]);
      continue;
    }
    const double h1 = dt[i - 1];
    const double h2 = dt[i];
    const double a = -h2 / (h1 * (h1 + h2));
    const double b = (h2 - h1) / (h1 * h2);
    const double c = h1 / (h2 * (h1 + h2));
    out[i] = a * x[i - 1] + b * x[i] + c * x[i + 1];
  }
  return out;
}

}  // namespace geste::dsp
