#include "core/calibration/quality.h"

#include "core/calibration/extremum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace geste::calib {

std::string_view toString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kGood: return "good";
    case Verdict::kUsable: return "usable";
    case Verdict::kRefuse: return "refuse";
  }
  return "?";
}

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

void add(SensorReport& r, Verdict level, std::string reason, Finding finding) {
  r.verdict = worst(r.verdict, level);
  r.reasons.push_back(std::move(reason));
  finding.level = level;
  r.findings.push_back(finding);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::string missingAdvice(const Coverage& c) {
  std::string out;
  std::size_t shown = 0;
  for (const MissingRegion& m : c.missing) {
    if (shown == 3) break;
    if (m.cells < 2 && shown > 0) break;
    out += (shown == 0 ? ": " : "; ") + m.advice;
    ++shown;
  }
  return out;
}

}  // namespace

NormStats normStats(std::span<const Vec3> ratios, SampleMask use, const LinearModel& model,
                    double reference_norm) {
  NormStats s;
  double sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    const double d = ((model.K * (ratios[i] - model.b)).norm() - reference_norm) / reference_norm;
    sum2 += d * d;
    s.max_abs_percent = std::max(s.max_abs_percent, 100.0 * std::abs(d));
    ++n;
  }
  s.rms_percent = n > 0 ? 100.0 * std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  return s;
}

void judgeSensor(SensorReport& r, const QualityOptions& q) {
  r.verdict = Verdict::kGood;
  r.reasons.clear();
  r.findings.clear();
  const SampleCounts& c = r.counts;
  if (c.used < q.min_samples) {
    add(r, Verdict::kRefuse, "only " + std::to_string(c.used) + " usable samples (at least " +
                                 std::to_string(q.min_samples) + " are needed): record a longer "
                                 "tumble, turning the sensor slowly",
        {.kind = FindingKind::kFewSamples,
         .limit = static_cast<double>(q.min_samples),
         .count = c.used});
  }
  const double coverage_pct = 100.0 * r.coverage.fraction;
  if (r.coverage.fraction < q.usable_coverage) {
    add(r, Verdict::kRefuse,
        format("the tumble covers only %.0f %% of the directions (%.0f %% needed)", coverage_pct,
               100.0 * q.usable_coverage) + missingAdvice(r.coverage),
        {.kind = FindingKind::kCoverage, .value = coverage_pct, .limit = 100.0 * q.usable_coverage});
  } else if (r.coverage.fraction < q.good_coverage) {
    add(r, Verdict::kUsable,
        format("the tumble covers %.0f %% of the directions (%.0f %% for a good calibration)",
               coverage_pct, 100.0 * q.good_coverage) + missingAdvice(r.coverage),
        {.kind = FindingKind::kCoverage, .value = coverage_pct, .limit = 100.0 * q.good_coverage});
  }
  const double res = r.residuals.after_percent;
  if (res > q.usable_residual_percent) {
    add(r, Verdict::kRefuse, format("the norm still varies by %.2f %% RMS after calibration "
                                    "(%.2f %% at most): the data do not fit the sensor model",
                                    res, q.usable_residual_percent),
        {.kind = FindingKind::kResidual, .value = res, .limit = q.usable_residual_percent});
  } else if (res > q.good_residual_percent) {
    add(r, Verdict::kUsable, format("the norm varies by %.2f %% RMS after calibration (%.2f %% "
                                    "for a good calibration)", res, q.good_residual_percent),
        {.kind = FindingKind::kResidual, .value = res, .limit = q.good_residual_percent});
  }
  if (!(r.condition_number <= q.usable_condition)) {
    add(r, Verdict::kRefuse,
        format("the fit is ill-conditioned (condition number %.3g): the directions seen do not "
               "separate offset from scale; turn the sensor through every direction",
               r.condition_number),
        {.kind = FindingKind::kCondition, .value = r.condition_number, .limit = q.usable_condition});
  } else if (r.condition_number > q.good_condition) {
    add(r, Verdict::kUsable,
        format("the fit is weakly conditioned (condition number %.3g)", r.condition_number),
        {.kind = FindingKind::kCondition, .value = r.condition_number, .limit = q.good_condition});
  }
  if (r.method != Method::kExtremum && r.covariance.size() == 0) {
    add(r, Verdict::kRefuse, "the fit is singular: its parameters are not determined by the data",
        {.kind = FindingKind::kSingular});
  }
  const double rejected = c.rejectedFraction();
  const bool field = r.kind == SensorKind::kMagnetometer;
  const double norm_fraction =
      c.total ? static_cast<double>(c.rejected_norm) / static_cast<double>(c.total) : 0.0;
  if (field && norm_fraction > q.metal_rejected_fraction) {
    add(r, Verdict::kRefuse,
        format("the field norm is unstable: %.0f %% of the samples are off the earth's field by "
               "more than the tolerance (up to %.0f %%): metal nearby? Calibrate away from metal",
               100.0 * norm_fraction, r.residuals.all_max_abs_percent),
        {.kind = FindingKind::kUnstableFieldNorm,
         .value = 100.0 * norm_fraction,
         .limit = r.residuals.all_max_abs_percent});
  }
  const double motion_pct =
      c.total ? 100.0 * static_cast<double>(c.rejected_motion) / static_cast<double>(c.total)
              : 0.0;
  const Finding rejected_finding{.kind = FindingKind::kRejected,
                                 .value = 100.0 * rejected,
                                 .motion = field ? 0.0 : motion_pct,
                                 .acceleration = field ? 0.0 : 100.0 * norm_fraction};
  const std::string what =
      field ? format("%.0f %% of the samples were rejected as magnetically disturbed",
                     100.0 * rejected)
            : format("%.0f %% of the samples were rejected (moving: %.0f %%, parasitic "
                     "acceleration: %.0f %%)",
                     100.0 * rejected,
                     c.total ? 100.0 * static_cast<double>(c.rejected_motion) /
                                   static_cast<double>(c.total)
                             : 0.0,
                     100.0 * norm_fraction);
  if (rejected > q.usable_rejected_fraction) {
    add(r, Verdict::kRefuse, what + (field ? "" : ": hold the sensor gently, turn it slowly"),
        rejected_finding);
  } else if (rejected > q.good_rejected_fraction) {
    add(r, Verdict::kUsable, what, rejected_finding);
  }
}

CrossChecks crossChecks(std::span<const Vec3> acc, const LinearModel* acc_model,
                        std::span<const std::uint8_t> acc_use, std::span<const Vec3> mag,
                        const SensorReport* mag_report, double rate_hz,
                        const CalibrationOptions& options) {
  CrossChecks x;
  const Vec3 field_ref = options.profile.referenceFieldNWU(options.inclination_deg);
  x.expected_dip_angle_deg = std::acos(std::clamp(field_ref.normalized().z(), -1.0, 1.0)) *
                             kDegPerRad;
  if (acc_model == nullptr || mag_report == nullptr || acc.size() != mag.size() || acc.empty()) {
    return x;
  }
  const LinearModel& mag_model = mag_report->calibration.model;
  const double g = options.gravity_mps2;

  // Dip angle over the samples both sensors used.
  std::vector<double> angles;
  angles.reserve(acc.size());
  for (std::size_t i = 0; i < acc.size(); ++i) {
    if (!acc_use.empty() && !acc_use[i]) continue;
    if (!mag_report->use.empty() && !mag_report->use[i]) continue;
    const Vec3 a = acc_model->K * (acc[i] - acc_model->b);
    const Vec3 h = mag_model.K * (mag[i] - mag_model.b);
    const double c = a.dot(h) / (a.norm() * h.norm());
    if (std::isfinite(c)) angles.push_back(std::acos(std::clamp(c, -1.0, 1.0)) * kDegPerRad);
  }
  if (angles.size() >= 10) {
    const double m = median(angles);
    std::vector<double> dev(angles.size());
    for (std::size_t i = 0; i < angles.size(); ++i) dev[i] = std::abs(angles[i] - m);
    x.dip_angle_deg = m;
    x.dip_spread_deg = 1.4826 * median(std::move(dev));
  }

  // Field change while still. "Still" is the accelerometer's word, and a turn about the vertical
  // is invisible to it (a tumble that starts by spinning about the up axis, as the simulator's
  // half-sphere tumble does, reads still), so the measure must be blind to such a yaw too. With
  // a trustworthy field fit: the change of the low-passed |H|. With a degenerate one (a few
  // poses, the fit pulled by the disturbance) |H| means nothing, but the change of the field's
  // vertical component ĝ · K Δr needs only the channels' scale, not their offsets (the fit's K
  // if sane, else the nominal sensitivity), and a yaw leaves it unchanged. The whole vector
  // |K Δr|, used before, called a yaw metal (17 % on a clean half-sphere tumble); a disturbance
  // that changes only the horizontal field is missed by this branch, and caught by the norm
  // test once the fit is trustworthy.
  const QualityOptions& q = options.quality;
  const SelectionOptions& s = options.selection;
  const std::vector<SampleRun> runs =
      stillRuns(acc, *acc_model, g, rate_hz, s.window_s, q.still_std_fraction, q.still_min_s);
  x.still_runs = runs.size();
  if (runs.empty()) return x;
  const bool trustworthy = mag_report->coverage.fraction >= q.usable_coverage &&
                           mag_report->condition_number <= q.usable_condition;
  std::vector<double> change(mag.size(), 0.0);
  std::vector<double> h;
  std::vector<Vec3> lp;
  Mat3 scale = mag_model.K;
  if (trustworthy) {
    h = lowpassed(norms(mag, mag_model), s.norm_lowpass_hz, rate_hz);
  } else {
    if (options.nominal_field_S) scale = options.nominal_field_S->asDiagonal();
    auto filtered = lowpassRatios(mag, rate_hz, 2, s.norm_lowpass_hz);
    lp = filtered ? std::move(*filtered) : std::vector<Vec3>(mag.begin(), mag.end());
  }
  for (const SampleRun& run : runs) {
    double value = 0.0;
    if (trustworthy) {
      const auto first = h.begin() + static_cast<std::ptrdiff_t>(run.begin);
      const auto last = h.begin() + static_cast<std::ptrdiff_t>(run.end);
      const auto [lo, hi] = std::minmax_element(first, last);
      const double mid = median(std::vector<double>(first, last));
      if (!(mid > 0.0)) continue;
      value = (*hi - *lo) / mid;
    } else {
      Vec3 centre;
      for (int k = 0; k < 3; ++k) {
        std::vector<double> axis;
        for (std::size_t i = run.begin; i < run.end; ++i) axis.push_back(lp[i][k]);
        centre[k] = median(std::move(axis));
      }
      Vec3 up = Vec3::Zero();  // the specific force of a still sensor points up
      for (std::size_t i = run.begin; i < run.end; ++i) {
        up += acc_model->K * (acc[i] - acc_model->b);
      }
      if (!(up.norm() > 0.0)) continue;
      up.normalize();
      for (std::size_t i = run.begin; i < run.end; ++i) {
        value = std::max(value, std::abs(up.dot(scale * (lp[i] - centre))) / options.field_norm);
      }
    }
    if (!x.still_field_change || value > *x.still_field_change) {
      x.still_field_change = value;
      x.still_change_start_s = static_cast<double>(run.begin) / rate_hz;
      x.still_change_end_s = static_cast<double>(run.end) / rate_hz;
    }
  }
  return x;
}

void judgeReport(CalibrationReport& report, const CalibrationOptions& options) {
  const QualityOptions& q = options.quality;
  const CrossChecks& x = report.cross;
  if (report.magnetometer) {
    SensorReport& m = *report.magnetometer;
    if (x.still_field_change && *x.still_field_change > q.metal_still_change) {
      add(m, Verdict::kRefuse,
          format("the field changed by %.0f %% while the sensor was still (%.1f-%.1f s): a "
                 "magnetic disturbance, metal nearby? Calibrate away from metal",
                 100.0 * *x.still_field_change, report.start_s + x.still_change_start_s,
                 report.start_s + x.still_change_end_s),
          {.kind = FindingKind::kFieldChangedWhileStill,
           .value = 100.0 * *x.still_field_change,
           .from_s = report.start_s + x.still_change_start_s,
           .to_s = report.start_s + x.still_change_end_s});
    }
    if (x.dip_angle_deg && std::abs(*x.dip_angle_deg - x.expected_dip_angle_deg) >
                               q.dip_tolerance_deg) {
      add(m, Verdict::kUsable,
          format("the angle between gravity and field is %.1f° where the site gives %.1f°: a "
                 "wrong site or inclination, or a steady disturbance (metal nearby)",
                 *x.dip_angle_deg, x.expected_dip_angle_deg),
          {.kind = FindingKind::kDipAngle,
           .value = *x.dip_angle_deg,
           .limit = x.expected_dip_angle_deg});
    }
  }
  report.verdict = Verdict::kGood;
  report.reasons.clear();
  for (const std::optional<SensorReport>* s : {&report.accelerometer, &report.magnetometer}) {
    if (!*s) continue;
    report.verdict = worst(report.verdict, (*s)->verdict);
    for (const std::string& reason : (*s)->reasons) {
      report.reasons.push_back(std::string(toString((*s)->kind)) + ": " + reason);
    }
  }
}

}  // namespace geste::calib
