// Dynamic mode (docs/method.md §6): the static interval, M and H0, θ(t) about the free axis,
// at = C(t)·Ac − Gt, the constraint check, and the kinematic chain with ZUPT (§7).

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/analysis/kinematics.h"
#include "core/attitude/dynamic_mode.h"
#include "core/pipeline/series_ops.h"
#include "core/pipeline/steps.h"

namespace geste::pipeline::detail {
namespace {

constexpr double kPeriodsShare = 0.3;   // of this step's progress
constexpr double kDynamicShare = 0.6;
constexpr double kFilterShare = 0.75;

// The vector std about the mean, √(Σ axis variances) [m/s²].
double vectorStd(std::span<const Vec3> v, const Vec3& mean) {
  double sum = 0.0;
  for (const Vec3& x : v) sum += (x - mean).squaredNorm();
  return std::sqrt(sum / static_cast<double>(v.size()));
}

Result<StaticInterval> staticInterval(const Session& session,
                                      const analysis::CalibratedSeries& series,
                                      const std::vector<analysis::StaticPeriod>& periods,
                                      const ProcessingOptions& o, ProcessingResult& r) {
  StaticInterval interval;
  const TimeBase& time = series.time;
  if (o.dynamic.static_until_s) {
    const double until = *o.dynamic.static_until_s;
    std::size_t end = 0;
    while (end < series.size() && time.at(end) <= until) ++end;
    if (end < 3) {
      return sessionError(session, ErrorKind::kInput,
                          "{static_until_s=" + number(until, 6) + " s} leaves " +
                              std::to_string(end) + " samples before it (the session starts at " +
                              number(time.startS(), 6) + " s): at least 3 are needed");
    }
    interval.samples = {0, end};
    interval.automatic = false;
  } else {
    const analysis::StaticPeriod* first =
        analysis::firstPeriodLasting(periods, o.dynamic.min_static_s);
    if (first == nullptr) {
      return sessionError(
          session, ErrorKind::kInput,
          "no still period of at least " + number(o.dynamic.min_static_s) +
              " s was found: the dynamic mode needs the sensor still first, to know its "
              "attitude (give the still interval with {static_until_s SECONDS})");
    }
    interval.samples = first->samples;
  }
  const auto acc = std::span(series.acc_sensor_mps2)
                       .subspan(interval.samples.begin, interval.samples.size());
  const auto field = std::span(series.field_sensor_unit)
                         .subspan(interval.samples.begin, interval.samples.size());
  Vec3 g = Vec3::Zero(), h = Vec3::Zero();
  for (std::size_t i = 0; i < acc.size(); ++i) {
    g += acc[i];
    h += field[i];
  }
  interval.mean_acc_sensor_mps2 = g / static_cast<double>(acc.size());
  interval.mean_field_sensor_unit = h / static_cast<double>(acc.size());
  interval.acc_std_mps2 = vectorStd(acc, interval.mean_acc_sensor_mps2);
  interval.start_s = time.at(interval.samples.begin);
  interval.end_s = time.at(interval.samples.end - 1);
  if (!interval.automatic && interval.acc_std_mps2 > o.static_periods.acc_threshold_mps2) {
    r.warnings.push_back("the static interval " + number(interval.start_s, 6) + "–" +
                         number(interval.end_s, 6) + " s ({static_until_s}) is not still: the "
                         "acceleration varies by " + number(interval.acc_std_mps2, 3) +
                         " m/s² rms (a still sensor: below " +
                         number(o.static_periods.acc_threshold_mps2, 3) +
                         "), so M, H0 and every output are off");
  }
  auto m = attitude::staticAttitude(interval.mean_acc_sensor_mps2,
                                    interval.mean_field_sensor_unit, r.attitude_references,
                                    o.method, o.noise);
  if (!m) {
    return sessionError(session, ErrorKind::kProcessing,
                        "the static interval " + number(interval.start_s, 6) + "–" +
                            number(interval.end_s, 6) + " s gives no attitude: " +
                            m.error().message);
  }
  interval.sensor_to_earth = *m;
  return interval;
}

// The moving mean of the axial deviation over ≈ window samples (centred), and the flags.
void constraintCheck(const ProcessingOptions& o, ProcessingResult& r) {
  const std::size_t n = r.axial_field_deviation.size();
  const std::vector<double>& d = r.axial_field_deviation;
  const std::size_t half = static_cast<std::size_t>(
      std::floor(0.5 * o.dynamic.constraint_window_s * r.sample_rate_hz));
  // Prefix sums over the finite deviations (held samples have NaN): O(n) for any window.
  std::vector<double> sum(n + 1, 0.0);
  std::vector<std::size_t> count(n + 1, 0);
  double sq = 0.0, worst = 0.0;
  std::size_t finite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = std::isfinite(d[i]);
    sum[i + 1] = sum[i] + (ok ? d[i] : 0.0);
    count[i + 1] = count[i] + (ok ? 1 : 0);
    if (ok) {
      sq += d[i] * d[i];
      worst = std::max(worst, std::abs(d[i]));
      ++finite;
    }
  }
  double worst_smoothed = 0.0;
  std::size_t first = n, last = n;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i >= half ? i - half : 0;
    const std::size_t b = std::min(n, i + half + 1);
    const std::size_t c = count[b] - count[a];
    if (c == 0) continue;
    const double mean = (sum[b] - sum[a]) / static_cast<double>(c);
    worst_smoothed = std::max(worst_smoothed, std::abs(mean));
    if (std::abs(mean) > o.dynamic.constraint_threshold) {
      r.flags[i] |= kFlagUnconstrained;
      if (first == n) first = i;
      last = i;
    }
  }
  ProcessingSummary& s = r.summary;
  s.rms_axial_deviation = finite ? std::sqrt(sq / static_cast<double>(finite)) : 0.0;
  s.max_abs_axial_deviation = worst;
  s.max_abs_smoothed_axial_deviation = worst_smoothed;
  if (first < n) {
    std::size_t flagged = 0;
    for (std::uint8_t f : r.flags) flagged += (f & kFlagUnconstrained) ? 1 : 0;
    r.warnings.push_back(
        "the motion was not constrained to the free axis " +
        std::string(attitude::freeAxisName(o.dynamic.axis)) + ": the field along it moved by up "
        "to " + number(worst_smoothed, 3) + " (threshold " +
        number(o.dynamic.constraint_threshold, 3) + ") on " + std::to_string(flagged) +
        " samples between " + number(r.time.at(first), 6) + " s and " +
        number(r.time.at(last), 6) + " s; the sensor turned about another axis there (or the "
        "field was disturbed), so the earth-frame acceleration is wrong on those samples");
  }
}

// Velocity and position integrate the unfiltered at: integrating is a low-pass already, and a
// zero-phase filter would spread each push's acceleration past the still instants where the
// ZUPT pins v = 0 (measured on dynamic-x/y/z: velocity RMS error 0.7 mm/s unfiltered, 3.8 mm/s
// with the 2 Hz filter first). Force and power use the output acceleration (filtered when
// asked), so that fx = m·ax holds in the written file.
Status kinematics(const Session& session, const std::vector<Vec3>& acc_earth,
                  const ProcessingOptions& o, ProcessingResult& r) {
  analysis::KinematicsOptions k = o.kinematics;
  k.zero_velocity_updates = o.dynamic.zero_velocity_updates;
  k.mass_kg.reset();
  k.gravity_earth_mps2 = r.attitude_references.gravity_earth_mps2;
  const std::vector<analysis::SampleRange> still = analysis::sampleRanges(r.static_periods);
  auto out = analysis::integrateKinematics(acc_earth, r.sample_rate_hz, still, k);
  if (!out) {
    Error e = out.error();
    e.file = session.source_path;
    return e;
  }
  const std::size_t n = acc_earth.size();
  for (auto* v : {&r.vel_x_mps, &r.vel_y_mps, &r.vel_z_mps, &r.pos_x_m, &r.pos_y_m, &r.pos_z_m}) {
    allocateCurve(*v, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.vel_x_mps[i] = out->velocity_mps[i].x();
    r.vel_y_mps[i] = out->velocity_mps[i].y();
    r.vel_z_mps[i] = out->velocity_mps[i].z();
    r.pos_x_m[i] = out->position_m[i].x();
    r.pos_y_m[i] = out->position_m[i].y();
    r.pos_z_m[i] = out->position_m[i].z();
  }
  if (o.mass_kg) {
    const double m = *o.mass_kg;
    const Vec3 offset = k.force_includes_gravity ? k.gravity_earth_mps2 : Vec3::Zero();
    for (auto* v : {&r.force_x_N, &r.force_y_N, &r.force_z_N, &r.power_W}) {
      allocateCurve(*v, n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 f = m * (Vec3(r.acc_earth_x_mps2[i], r.acc_earth_y_mps2[i],
                               r.acc_earth_z_mps2[i]) + offset);
      r.force_x_N[i] = f.x();
      r.force_y_N[i] = f.y();
      r.force_z_N[i] = f.z();
      // + 0.0 turns the −0 of a force times a zero velocity into 0 ("-0" in a CSV puzzles).
      r.power_W[i] = f.dot(out->velocity_mps[i]) + 0.0;
    }
  }
  r.zupt_segments = std::move(out->segments);
  r.summary.max_residual_drift_mps2 = out->max_residual_drift_mps2;
  return {};
}

}  // namespace

Status runDynamic(const Session& session, const analysis::CalibratedSeries& series,
                  const ProcessingOptions& o, ProcessingResult& r,
                  const ProgressCallback& progress) {
  const std::size_t n = series.size();
  auto periods = analysis::detectStaticPeriods(series.acc_sensor_mps2, series.field_sensor_unit,
                                               series.time, o.static_periods,
                                               subProgress(progress, 0.0, kPeriodsShare));
  if (!periods) {
    if (periods.error().kind == ErrorKind::kCancelled) return periods.error();
    Error e = periods.error();
    e.file = session.source_path;
    e.message = "still periods: " + e.message;
    return e;
  }
  r.static_periods = std::move(*periods);
  auto interval = staticInterval(session, series, r.static_periods, o, r);
  if (!interval) return interval.error();
  r.static_interval = *interval;

  attitude::DynamicSetup setup;
  setup.static_sensor_to_earth = interval->sensor_to_earth;
  setup.static_field_sensor_unit = interval->mean_field_sensor_unit;
  setup.axis = o.dynamic.axis;
  setup.min_field_projection = o.dynamic.min_field_projection;
  std::string why;
  if (!setup.isValid(&why)) {
    return sessionError(session, ErrorKind::kInput,
                        "free axis " + std::string(attitude::freeAxisName(o.dynamic.axis)) +
                            ": " + why + " (is it the axis the sensor turned about?)");
  }

  allocateCurve(r.theta_deg, n);
  allocateCurve(r.axial_field_deviation, n);
  std::vector<Vec3> acc_earth(n);
  std::vector<attitude::Quat> q(o.contents.quaternions ? n : 0);
  std::vector<attitude::DynamicStatus> status(n);
  auto summary = attitude::computeDynamicInto(
      series.acc_sensor_mps2, series.field_sensor_unit, setup, r.attitude_references,
      attitude::DynamicOutputs{r.theta_deg, acc_earth, r.axial_field_deviation, q, status},
      subProgress(progress, kPeriodsShare, kDynamicShare));
  if (!summary) return summary.error();
  r.summary.static_axial_field = summary->static_axial_field;

  r.flags.assign(n, 0);
  const double field_norm_ref = r.attitude_references.field_earth_unit.norm();
  std::size_t held = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] != attitude::DynamicStatus::kOk) {
      r.flags[i] |= kFlagNoAttitude;
      ++held;
    }
    // Only the field's norm can be judged while accelerating (|G| and the dip see the motion).
    const double dh = series.field_sensor_unit[i].norm() - field_norm_ref;
    if (!(std::abs(dh) <= o.confidence.field_norm_threshold)) r.flags[i] |= kFlagDisturbed;
  }
  if (held > 0) {
    r.warnings.push_back(std::to_string(held) + " samples have no usable field about the free "
                         "axis: their angle is held at the last usable value");
  }
  if (!q.empty()) {
    for (auto* v : {&r.q_w, &r.q_x, &r.q_y, &r.q_z}) allocateCurve(*v, n);
    for (std::size_t i = 0; i < n; ++i) {
      r.q_w[i] = q[i].w();
      r.q_x[i] = q[i].x();
      r.q_y[i] = q[i].y();
      r.q_z[i] = q[i].z();
    }
  }

  for (auto* v : {&r.acc_earth_x_mps2, &r.acc_earth_y_mps2, &r.acc_earth_z_mps2}) {
    allocateCurve(*v, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.acc_earth_x_mps2[i] = acc_earth[i].x();
    r.acc_earth_y_mps2[i] = acc_earth[i].y();
    r.acc_earth_z_mps2[i] = acc_earth[i].z();
  }
  if (o.filter.lowpass_hz > 0.0) {
    const std::span<double> channels[] = {r.acc_earth_x_mps2, r.acc_earth_y_mps2,
                                          r.acc_earth_z_mps2};
    if (Status s = lowpassChannels(channels, r.sample_rate_hz, o.filter.lowpass_hz,
                                   o.filter.order, o.filter.zero_phase, "{lowpass_hz}",
                                   subProgress(progress, kDynamicShare, kFilterShare));
        !s) {
      if (s.error().kind != ErrorKind::kCancelled) s.error().file = session.source_path;
      return s;
    }
    if (auto warning = lowpassTransientWarning(n, r.sample_rate_hz, o.filter.lowpass_hz,
                                               o.filter.order, o.filter.zero_phase,
                                               "{lowpass_hz}")) {
      r.warnings.push_back(std::move(*warning));
    }
  }

  constraintCheck(o, r);
  if (!reportProgress(progress, kFilterShare)) return Error::cancelled();
  if (o.dynamic.kinematics) {
    if (Status s = kinematics(session, acc_earth, o, r); !s) return s;
  }
  return {};
}

}  // namespace geste::pipeline::detail
