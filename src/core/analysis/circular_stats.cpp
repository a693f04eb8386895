#include "core/analysis/circular_stats.h"

#include <algorithm>
#include <cmath>

#include "core/attitude/rotation.h"

namespace geste::analysis {

CircularMean circularMeanFromSums(double sum_sin, double sum_cos, std::size_t count) {
  CircularMean m;
  m.count = count;
  if (count == 0) return m;
  const double n = static_cast<double>(count);
  const double length = std::hypot(sum_sin, sum_cos) / n;
  m.resultant_length = length > 1.0 ? 1.0 : length;  // rounding; a NaN stays NaN
  // Written so that a NaN length (a non-finite sample) is undefined too.
  m.defined = m.resultant_length >= kMinResultantLength;
  if (m.defined) {
    // atan2 is in [−π, π]; −π (a −0 sine sum) folds to 180°.
    const double d = std::atan2(sum_sin, sum_cos) * (180.0 / 3.14159265358979323846);
    m.mean_deg = d <= -180.0 ? d + 360.0 : d;
  }
  return m;
}

void DeviationAccumulator::add(double d) {
  if (n == 0.0) {
    min = max = d;
  } else {
    min = std::min(min, d);
    max = std::max(max, d);
  }
  n += 1.0;
  const double delta = d - mean;
  mean += delta / n;
  m2 += delta * (d - mean);
}

void DeviationAccumulator::merge(double nb, double mean_b, double m2_b, double min_b,
                                 double max_b) {
  if (nb == 0.0) return;
  if (n == 0.0) {
    *this = {nb, mean_b, m2_b, min_b, max_b};
    return;
  }
  const double total = n + nb;
  const double delta = mean_b - mean;
  mean += delta * (nb / total);
  m2 += m2_b + delta * delta * (n * nb / total);
  n = total;
  min = std::min(min, min_b);
  max = std::max(max, max_b);
}

CircularStats circularStatsFrom(const CircularMean& mean, const DeviationAccumulator& d) {
  CircularStats s;
  s.count = mean.count;
  s.resultant_length = mean.resultant_length;
  if (!mean.defined || d.n == 0.0) return s;
  s.mean_defined = true;
  s.mean_deg = mean.mean_deg;
  const double variance = std::max(0.0, d.m2 / d.n);
  s.std_deg = std::min(180.0, std::sqrt(variance + d.mean * d.mean));
  s.offset_mean_deg = d.mean;
  s.min_offset_deg = d.min;
  s.max_offset_deg = d.max;
  s.min_deg = attitude::wrapDeg180(mean.mean_deg + d.min);
  s.max_deg = attitude::wrapDeg180(mean.mean_deg + d.max);
  return s;
}

CircularStats circularStats(std::span<const double> angles_deg) {
  double sum_sin = 0.0;
  double sum_cos = 0.0;
  for (const double x : angles_deg) {
    double s = 0.0;
    double c = 0.0;
    attitude::sinCosDeg(x, &s, &c);
    sum_sin += s;
    sum_cos += c;
  }
  CircularMean mean = circularMeanFromSums(sum_sin, sum_cos, angles_deg.size());
  // One sample is its own mean, exactly (atan2 of its sine and cosine may round by an ulp).
  if (angles_deg.size() == 1 && mean.defined) mean.mean_deg = attitude::wrapDeg180(angles_deg[0]);
  DeviationAccumulator deviations;
  if (mean.defined) {
    for (const double x : angles_deg) deviations.add(attitude::wrapDeg180(x - mean.mean_deg));
  }
  return circularStatsFrom(mean, deviations);
}

}  // namespace geste::analysis
