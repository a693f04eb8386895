#include "core/analysis/static_periods.h"

#include <algorithm>
#include <cmath>

namespace geste::analysis {
namespace {

struct Stats {
  Vec3 mean_acc = Vec3::Zero(), mean_field = Vec3::Zero();
  Vec3 std_acc = Vec3::Zero(), std_field = Vec3::Zero();
};

Stats statsOf(std::span<const Vec3> acc, std::span<const Vec3> field, SampleRange r) {
  Stats s;
  const double m = static_cast<double>(r.size());
  const bool has_field = !field.empty();
  for (std::size_t i = r.begin; i < r.end; ++i) {
    s.mean_acc += acc[i];
    if (has_field) s.mean_field += field[i];
  }
  s.mean_acc /= m;
  s.mean_field /= m;
  for (std::size_t i = r.begin; i < r.end; ++i) {
    s.std_acc += (acc[i] - s.mean_acc).cwiseAbs2();
    if (has_field) s.std_field += (field[i] - s.mean_field).cwiseAbs2();
  }
  s.std_acc = (s.std_acc / m).cwiseSqrt();
  s.std_field = (s.std_field / m).cwiseSqrt();
  return s;
}

// Squared deviation of sample i from the reference statistics, in units of each axis's
// variance: Σ (x_k − μ_k)² / σ_k² over the axes used (3 or 6), ≈ that count on a still sample.
struct Deviation {
  Vec3 mean_acc, mean_field, inv_var_acc, inv_var_field;
  bool use_field = true;
  int dof() const { return use_field ? 6 : 3; }
  double at(std::span<const Vec3> acc, std::span<const Vec3> field, std::size_t i) const {
    double z = (acc[i] - mean_acc).cwiseAbs2().dot(inv_var_acc);
    if (use_field) z += (field[i] - mean_field).cwiseAbs2().dot(inv_var_field);
    return z;
  }
};

Deviation deviationFrom(const Stats& s, bool use_field) {
  // A floor keeps a noise-free axis (synthetic data, a rail) from dividing by zero: any change
  // on it then counts as a departure, which is what no noise means.
  auto inv = [](const Vec3& sd) {
    return Vec3(sd.cwiseMax(1e-12).cwiseAbs2().cwiseInverse());
  };
  return {s.mean_acc, s.mean_field, inv(s.std_acc), inv(s.std_field), use_field};
}

bool positive(double v) { return v > 0.0 && !std::isnan(v); }

}  // namespace

// The running sums are kept in long double and about a reference value (the first sample's),
// so that a variance of 1e-4 is not lost in the sum of squares of values near 10 over
// millions of samples.
StillnessDetector::StillnessDetector(const StaticPeriodOptions& options, std::size_t half)
    : options_(options), half_(std::max<std::size_t>(1, half)),
      features_(options.use_field ? kFeatures : 4), history_(2 * half_ + 2) {
  acc_limit_sq_ = options.acc_threshold_mps2 * options.acc_threshold_mps2;
  norm_limit_sq_ = options.acc_norm_threshold_mps2 * options.acc_norm_threshold_mps2;
  field_limit_sq_ = options.field_threshold * options.field_threshold;
}

void StillnessDetector::add(const Vec3& a, const Vec3& h) {
  std::array<double, kFeatures>& x = history_[added_ % history_.size()];
  x = {a[0], a[1], a[2], a.norm(), h[0], h[1], h[2]};
  for (int f = 0; f < features_; ++f) {
    Moments& m = moments_[f];
    if (added_ == 0) m.reference = static_cast<long double>(x[f]);
    const long double d = static_cast<long double>(x[f]) - m.reference;
    m.sum += d;
    m.sum_sq += d * d;
  }
  ++added_;
}

unsigned char StillnessDetector::decide(std::size_t hi) {
  const std::size_t i = decided_++;
  const std::size_t want_lo = i >= half_ ? i - half_ : 0;
  while (removed_ < want_lo) {
    const std::array<double, kFeatures>& x = history_[removed_ % history_.size()];
    for (int f = 0; f < features_; ++f) {
      Moments& m = moments_[f];
      const long double d = static_cast<long double>(x[f]) - m.reference;
      m.sum -= d;
      m.sum_sq -= d * d;
    }
    ++removed_;
  }
  const long double count = static_cast<long double>(hi - removed_);
  auto variance = [count](const Moments& m) {
    const long double v = (m.sum_sq - m.sum * m.sum / count) / count;
    return v > 0.0L ? static_cast<double>(v) : 0.0;
  };
  const double acc_var = variance(moments_[0]) + variance(moments_[1]) + variance(moments_[2]);
  bool still = acc_var <= acc_limit_sq_ && variance(moments_[3]) <= norm_limit_sq_;
  if (still && options_.use_field) {
    still = variance(moments_[4]) + variance(moments_[5]) + variance(moments_[6]) <=
            field_limit_sq_;
  }
  return still ? 1 : 0;
}

bool StaticPeriodOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!positive(window_s) || !std::isfinite(window_s)) return fail("window_s must be > 0 s");
  if (!positive(acc_threshold_mps2) || !positive(acc_norm_threshold_mps2) ||
      !positive(field_threshold)) {
    return fail("the static-period thresholds must be > 0 (+inf switches one off)");
  }
  if (!(min_duration_s >= 0.0) || !std::isfinite(min_duration_s)) {
    return fail("min_duration_s must be a finite number >= 0 s");
  }
  if (!positive(edge_drift) || !std::isfinite(edge_drift) || !positive(edge_alarm) ||
      !std::isfinite(edge_alarm)) {
    return fail("edge_drift and edge_alarm must be finite and > 0");
  }
  return true;
}

Result<std::vector<StaticPeriod>> detectStaticPeriods(std::span<const Vec3> acc,
                                                      std::span<const Vec3> field,
                                                      const TimeBase& time,
                                                      const StaticPeriodOptions& options,
                                                      const ProgressCallback& progress) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("static periods: " + why);
  const std::size_t n = acc.size();
  if (time.size() != n || (options.use_field && field.size() != n)) {
    return Error::processing("static periods: the acceleration, field and time series must "
                             "have one value per sample");
  }
  if (n < 3) return Error::input("static periods: fewer than 3 samples");
  const double dt = time.meanStepS();
  if (!(dt > 0.0)) return Error::input("static periods: the time base has no positive step");
  const std::size_t half = static_cast<std::size_t>(std::llround(options.window_s / (2.0 * dt)));
  if (half < 1) {
    return Error::input("static periods: a window of " + std::to_string(options.window_s) +
                        " s is shorter than 3 samples at this rate");
  }
  std::span<const Vec3> used_field = options.use_field ? field : std::span<const Vec3>{};

  // Pass 1: candidates from the centred-window deviations.
  StillnessDetector detector(options, half);
  std::vector<unsigned char> candidate;
  candidate.reserve(n);
  const std::size_t progress_every = std::max<std::size_t>(1, n / 50);
  const Vec3 no_field = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (i % progress_every == 0 &&
        !reportProgress(progress, 0.8 * static_cast<double>(i) / static_cast<double>(n))) {
      return Error::cancelled();
    }
    detector.push(acc[i], options.use_field ? field[i] : no_field, candidate);
  }
  detector.finish(candidate);

  std::vector<SampleRange> cores;
  for (std::size_t i = 0; i < n;) {
    if (!candidate[i]) { ++i; continue; }
    std::size_t j = i;
    while (j < n && candidate[j]) ++j;
    cores.push_back({i, j});
    i = j;
  }

  // Pass 2: the edges. The reference statistics come from the core's interior (trimmed by
  // half a window, where no motion can have leaked into the window). From each end of the
  // interior a CUSUM walks outwards, S = max(0, S + z − (1 + drift)·dof) with z the sample's
  // normalised squared deviation (deviationFrom): it stays near 0 on still samples and climbs
  // once the motion begins; when S reaches alarm·dof the motion is certain, and the edge is the
  // last sample where S was 0 — where the climb began (Page's CUSUM change-point estimate).
  // This grows a core that stopped short and trims one whose window let it run into the slow
  // start of a motion. Rejected: stopping at the first sample beyond a threshold, which a
  // single noise spike triggers, or after a run of them, which lands late on a slow start.
  std::vector<SampleRange> grown;
  for (const SampleRange& core : cores) {
    SampleRange r = core;
    if (options.refine_edges) {
      SampleRange interior = core;
      if (core.size() > 2 * half + 4) interior = {core.begin + half, core.end - half};
      const Deviation deviation =
          deviationFrom(statsOf(acc, used_field, interior), options.use_field);
      const double dof = deviation.dof();
      const double reference = (1.0 + options.edge_drift) * dof;
      const double alarm = options.edge_alarm * dof;
      const std::size_t floor = grown.empty() ? 0 : grown.back().end;
      // Reaching the previous period or the end of the series without an alarm: still to
      // there (no departure was confirmed).
      double cusum = 0.0;
      r.begin = interior.begin;  // before the floor: the previous period walked into this one
      std::size_t i = interior.begin;
      for (; i > floor && cusum < alarm;) {
        --i;
        cusum = std::max(0.0, cusum + deviation.at(acc, used_field, i) - reference);
        if (cusum == 0.0) r.begin = i;
      }
      if (cusum < alarm) r.begin = std::min(r.begin, floor);
      cusum = 0.0;
      r.end = interior.end;
      std::size_t j = interior.end;
      for (; j < n && cusum < alarm; ++j) {
        cusum = std::max(0.0, cusum + deviation.at(acc, used_field, j) - reference);
        if (cusum == 0.0) r.end = j + 1;
      }
      if (cusum < alarm) r.end = n;
    }
    if (r.end <= r.begin) continue;
    // Overlapping: one walked into the other without seeing a departure, so they are one
    // period. (Merely touching is not enough: the previous one's walk stopped there.)
    if (!grown.empty() && r.begin < grown.back().end) {
      grown.back().end = std::max(grown.back().end, r.end);
    } else {
      grown.push_back(r);
    }
  }
  if (!reportProgress(progress, 0.95)) return Error::cancelled();

  std::vector<StaticPeriod> periods;
  for (const SampleRange& r : grown) {
    const double start = time.at(r.begin);
    const double end = time.at(r.end - 1);
    if (end - start < options.min_duration_s) continue;
    StaticPeriod p;
    p.samples = r;
    p.start_s = start;
    p.end_s = end;
    p.duration_s = end - start;
    const Stats s = statsOf(acc, used_field, r);
    p.mean_acc_sensor_mps2 = s.mean_acc;
    p.std_acc_sensor_mps2 = s.std_acc;
    if (options.use_field) {
      p.mean_field_sensor_unit = s.mean_field;
      p.std_field_sensor_unit = s.std_field;
    }
    periods.push_back(p);
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return periods;
}

std::vector<SampleRange> sampleRanges(std::span<const StaticPeriod> periods) {
  std::vector<SampleRange> out;
  out.reserve(periods.size());
  for (const StaticPeriod& p : periods) out.push_back(p.samples);
  return out;
}

const StaticPeriod* firstPeriodLasting(std::span<const StaticPeriod> periods,
                                       double min_duration_s) {
  for (const StaticPeriod& p : periods) {
    if (p.duration_s >= min_duration_s) return &p;
  }
  return nullptr;
}

}  // namespace geste::analysis
