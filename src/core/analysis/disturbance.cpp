#include "core/analysis/disturbance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dsp/smoothing.h"

namespace geste::analysis {
namespace {

// Centred moving average of each component (dsp::movingAverage: the window cut at the ends).
Result<std::vector<Vec3>> smooth(std::span<const Vec3> v, std::size_t window) {
  std::vector<Vec3> out(v.begin(), v.end());
  if (window <= 1) return out;
  dsp::MovingAverageOptions options;
  options.window_samples = window;
  std::vector<double> component(v.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < v.size(); ++i) component[i] = v[i][k];
    auto averaged = dsp::movingAverage(component, options);
    if (!averaged) return averaged.error();
    for (std::size_t i = 0; i < v.size(); ++i) out[i][k] = (*averaged)[i];
  }
  return out;
}

// Per sample, the standard deviation of the vector v over a centred window (√ of the sum of
// the axis variances), from moving averages of the deviations about the series' mean and of
// their squares (so values near 10 m/s² do not cancel a variance of 1e-3 away).
Result<std::vector<double>> windowedStd(std::span<const Vec3> v, std::size_t window) {
  std::vector<double> variance(v.size(), 0.0);
  if (v.empty()) return variance;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : v) mean += x;
  mean /= static_cast<double>(v.size());
  dsp::MovingAverageOptions options;
  options.window_samples = window;
  std::vector<double> d(v.size()), d2(v.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      d[i] = v[i][k] - mean[k];
      d2[i] = d[i] * d[i];
    }
    auto m1 = dsp::movingAverage(d, options);
    if (!m1) return m1.error();
    auto m2 = dsp::movingAverage(d2, options);
    if (!m2) return m2.error();
    for (std::size_t i = 0; i < v.size(); ++i) variance[i] += (*m2)[i] - (*m1)[i] * (*m1)[i];
  }
  for (double& x : variance) x = std::sqrt(std::max(x, 0.0));
  return variance;
}

double angleDeg(const Vec3& a, const Vec3& b) {
  // atan2 of |a×b| and a·b: accurate at every angle (acos loses digits near 0° and 180°).
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

bool nonNegativeFinite(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

bool DisturbanceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(norm_threshold_pct > 0.0) || !(dip_threshold_deg > 0.0) ||
      !(moving_threshold_mps2 > 0.0)) {
    return fail("the disturbance thresholds must be > 0 (+inf switches one off)");
  }
  if (!nonNegativeFinite(smoothing_s) || !nonNegativeFinite(min_interval_s) ||
      !nonNegativeFinite(merge_gap_s) || !nonNegativeFinite(steady_window_s)) {
    return fail("smoothing_s, steady_window_s, min_interval_s and merge_gap_s must be finite "
                "and >= 0 s");
  }
  if (!(steady_threshold_mps2 > 0.0)) {
    return fail("steady_threshold_mps2 must be > 0 (+inf switches it off)");
  }
  return true;
}

Result<DisturbanceSeries> flagDisturbances(std::span<const Vec3> acc, std::span<const Vec3> field,
                                           const TimeBase& time,
                                           const attitude::AttitudeReferences& references,
                                           const DisturbanceOptions& options,
                                           const ProgressCallback& progress) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("disturbance: " + why);
  if (!references.isValid(&why)) return Error::input("disturbance references: " + why);
  const std::size_t n = acc.size();
  if (field.size() != n || time.size() != n) {
    return Error::processing("disturbance: the acceleration, field and time series must have "
                             "one value per sample");
  }
  DisturbanceSeries out;
  out.reference_dip_deg = references.dipAngleDeg();
  if (n == 0) return out;
  const double dt = time.meanStepS();
  const std::size_t window =
      options.smoothing_s > 0.0 && dt > 0.0 ? dsp::oddWindowSamples(options.smoothing_s, 1.0 / dt) : 1;
  auto g = smooth(acc, window);
  if (!g) return g.error();
  if (!reportProgress(progress, 0.3)) return Error::cancelled();
  auto h = smooth(field, window);
  if (!h) return h.error();
  const std::size_t steady_window =
      options.steady_window_s > 0.0 && dt > 0.0 ? dsp::oddWindowSamples(options.steady_window_s, 1.0 / dt) : 1;
  auto steadiness = windowedStd(acc, steady_window);
  if (!steadiness) return steadiness.error();
  if (!reportProgress(progress, 0.6)) return Error::cancelled();

  const double field_ref = references.field_earth_unit.norm();
  const double gravity_ref = references.gravity_earth_mps2.norm();
  const double norm_limit = options.norm_threshold_pct / 100.0;
  out.norm_ratio.resize(n);
  out.dip_error_deg.resize(n);
  out.flags.assign(n, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& gi = (*g)[i];
    const Vec3& hi = (*h)[i];
    const double ratio = hi.norm() / field_ref;
    out.norm_ratio[i] = ratio;
    std::uint8_t f = 0;
    // Written so that NaN (a broken sample) is flagged rather than trusted.
    if (!(std::abs(ratio - 1.0) <= norm_limit)) f |= kNormFlag;
    const bool steady = std::abs(gi.norm() - gravity_ref) <= options.moving_threshold_mps2 &&
                        (*steadiness)[i] <= options.steady_threshold_mps2;
    if (steady && hi.norm() > 0.0) {
      const double error = angleDeg(gi, hi) - out.reference_dip_deg;
      out.dip_error_deg[i] = error;
      if (!(std::abs(error) <= options.dip_threshold_deg)) f |= kDipFlag;
    } else {
      out.dip_error_deg[i] = nan;
      f |= kDipUnjudged;
    }
    out.flags[i] = f;
    if (out.disturbed(i)) ++out.flagged_samples;
  }
  out.fraction_flagged = static_cast<double>(out.flagged_samples) / static_cast<double>(n);

  // Intervals: runs, merged across short gaps, short ones dropped.
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < n;) {
    if (!out.disturbed(i)) { ++i; continue; }
    std::size_t j = i;
    while (j < n && out.disturbed(j)) ++j;
    if (!runs.empty() && time.at(i) - time.at(runs.back().second - 1) < options.merge_gap_s) {
      runs.back().second = j;
    } else {
      runs.emplace_back(i, j);
    }
    i = j;
  }
  for (const auto& [begin, end] : runs) {
    if (time.at(end - 1) - time.at(begin) < options.min_interval_s) continue;
    DisturbanceInterval interval;
    interval.begin = begin;
    interval.end = end;
    interval.start_s = time.at(begin);
    interval.end_s = time.at(end - 1);
    interval.max_norm_ratio = *std::max_element(out.norm_ratio.begin() + begin, out.norm_ratio.begin() + end);
    interval.min_norm_ratio = *std::min_element(out.norm_ratio.begin() + begin, out.norm_ratio.begin() + end);
    for (std::size_t i = begin; i < end; ++i) {
      if (std::isfinite(out.dip_error_deg[i])) {
        interval.max_abs_dip_error_deg = std::max(interval.max_abs_dip_error_deg, std::abs(out.dip_error_deg[i]));
      }
    }
    out.intervals.push_back(interval);
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return out;
}

}  // namespace geste::analysis
