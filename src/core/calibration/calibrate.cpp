#include "core/calibration/calibrate.h"

#include <algorithm>
#include <cmath>

#include "core/calibration/alignment.h"
#include "core/calibration/quality.h"

namespace geste::calib {

namespace {

// The selection rounds refit on at most this many samples, evenly spread: a selection needs a
// model good to ~0.1 %, which 4000 samples give with a wide margin, at a third of the cost.
constexpr std::size_t kSelectionFitSamples = 4000;

std::vector<std::uint8_t> thinned(std::span<const std::uint8_t> use, std::size_t n,
                                  std::size_t max_samples) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += use.empty() || use[i] ? 1 : 0;
  const std::size_t stride = std::max<std::size_t>(1, (count + max_samples - 1) / max_samples);
  std::vector<std::uint8_t> out(n, 0);
  std::size_t seen = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!use.empty() && !use[i]) continue;
    if (seen++ % stride == 0) out[i] = 1;
  }
  return out;
}

Error forSensor(SensorKind kind, Error e) {
  e.message = std::string(toString(kind)) + ": " + e.message;
  return e;
}

Selection selectFor(SensorKind kind, std::span<const Vec3> ratios, const LinearModel& model,
                    double reference_norm, double rate_hz, const SelectionOptions& options) {
  return kind == SensorKind::kAccelerometer
             ? selectQuasiStatic(ratios, model, reference_norm, rate_hz, options)
             : rejectFieldOutliers(ratios, model, reference_norm, rate_hz, options);
}

Selection everything(std::size_t n) {
  Selection s;
  s.use.assign(n, 1);
  s.used = n;
  return s;
}

void setUncertainties(SensorReport& r, const RobustFit& fit) {
  r.residual_sigma_ratio = fit.residual_sigma_ratio;
  r.condition_number = fit.condition_number;
  if (r.method == Method::kExtremum || fit.covariance.size() == 0) return;
  r.covariance = fit.covariance;
  if (r.form == ModelForm::kAxisAligned) {
    r.sigma_eq3 = eq3Sigma(fit.covariance, fit.model.b);
    return;
  }
  Vec3 sb;
  Mat3 sk;
  for (int k = 0; k < 3; ++k) sb[k] = std::sqrt(fit.covariance(k, k));
  const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int p = 0; p < 6; ++p) {
    const double s = std::sqrt(fit.covariance(3 + p, 3 + p));
    sk(pairs[p][0], pairs[p][1]) = s;
    sk(pairs[p][1], pairs[p][0]) = s;
  }
  r.sigma_b = sb;
  r.sigma_K = sk;
}

// The linear start; when the samples are too far from an ellipsoid for it (a few poses, a
// disturbed field), the per-axis extremes give a start the robust fit can work from, so that
// the session is judged (and refused with its reasons) rather than failing without them.
Result<LinearModel> startModel(std::span<const Vec3> ratios, double reference_norm,
                               ModelForm form) {
  auto start = form == ModelForm::kAxisAligned ? fitAxisAlignedLinear(ratios, {}, reference_norm)
                                               : fitGeneralLinear(ratios, {}, reference_norm);
  if (start) return start;
  auto ext = fitExtremum(ratios, {}, reference_norm);
  if (!ext) return start.error();
  return toLinear(ext->eq3);
}

}  // namespace

Result<SensorReport> calibrateSensor(std::span<const Vec3> ratios, double rate_hz,
                                     SensorKind kind, const CalibrationOptions& options,
                                     const ProgressCallback& progress) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (!(rate_hz > 0.0)) return Error::usage("the sample rate must be positive");
  const std::size_t n = ratios.size();
  const double R =
      kind == SensorKind::kAccelerometer ? options.gravity_mps2 : options.field_norm;
  SensorReport r;
  r.kind = kind;
  r.method = options.method;
  r.form = options.method == Method::kFull ? ModelForm::kSymmetric : ModelForm::kAxisAligned;
  r.parameter_names = parameterNames(r.form);

  // 1. The linear start on every sample.
  auto start = startModel(ratios, R, r.form);
  if (!start) return forSensor(kind, start.error());
  r.residuals.before_percent = normStats(ratios, {}, *start, R).rms_percent;
  if (!reportProgress(progress, 0.1)) return Error::cancelled();

  // 2. Robust refinement and selection rounds.
  auto current = refineFit(ratios, thinned({}, n, kSelectionFitSamples), *start, R, r.form,
                           options.robust, false);
  if (!current) return forSensor(kind, current.error());
  Selection selection = everything(n);
  const int rounds = options.selection.rounds;
  for (int round = 0; round < rounds; ++round) {
    if (!reportProgress(progress, 0.2 + 0.5 * round / std::max(1, rounds))) {
      return Error::cancelled();
    }
    Selection next = selectFor(kind, ratios, current->model, R, rate_hz, options.selection);
    if (next.used < 10) {
      selection = std::move(next);  // judged below: too few samples
      break;
    }
    selection = std::move(next);
    if (round + 1 < rounds) {
      auto refit = refineFit(ratios, thinned(selection.use, n, kSelectionFitSamples),
                             current->model, R, r.form, options.robust, false);
      if (!refit) return forSensor(kind, refit.error());
      current = std::move(refit);
    }
  }
  if (!reportProgress(progress, 0.75)) return Error::cancelled();
  std::span<const std::uint8_t> use = selection.use;
  if (selection.used < 10) use = {};  // nothing left: the fit runs on every sample, refused
  // One robust pass: `current` is already a robust fit of (nearly) these samples.
  auto final_fit = refineFit(ratios, use, current->model, R, r.form, options.robust, true, 1);
  if (!final_fit) return forSensor(kind, final_fit.error());
  setUncertainties(r, *final_fit);

  // 3. The method.
  LinearModel model = final_fit->model;
  std::optional<DiagonalModel> eq3;
  if (options.method == Method::kExtremum) {
    const bool filter = kind == SensorKind::kAccelerometer
                            ? options.extremum.filter_accelerometer
                            : options.extremum.filter_magnetometer;
    std::vector<Vec3> filtered(ratios.begin(), ratios.end());
    if (filter) {
      auto lp = lowpassRatios(ratios, rate_hz, options.extremum.order, options.extremum.cutoff_hz);
      if (!lp) return forSensor(kind, lp.error());
      filtered = std::move(*lp);
    }
    auto ext = fitExtremum(filtered, selection.use, R);
    if (!ext) return forSensor(kind, ext.error());
    eq3 = ext->eq3;
    model = toLinear(ext->eq3);
    r.extremum = std::move(*ext);
  } else if (r.form == ModelForm::kAxisAligned && (model.b.array() != 0.0).all()) {
    auto d = toDiagonal(model);
    if (d) eq3 = *d;
  }
  r.calibration.model = model;
  r.calibration.eq3 = eq3;
  r.calibration.reference_norm = R;
  r.calibration.method = options.method;

  // 4. Residuals, coverage, counts, verdict.
  const NormStats after = normStats(ratios, selection.use, model, R);
  const NormStats all = normStats(ratios, {}, model, R);
  r.residuals.after_percent = after.rms_percent;
  r.residuals.max_abs_percent = after.max_abs_percent;
  r.residuals.all_samples_percent = all.rms_percent;
  r.residuals.all_max_abs_percent = all.max_abs_percent;
  std::vector<Vec3> vectors(n);
  for (std::size_t i = 0; i < n; ++i) vectors[i] = model.K * (ratios[i] - model.b);
  GuidanceContext context;
  context.kind = kind;
  context.polarity = options.profile.field_polarity;
  context.inclination_deg = options.inclination_deg;
  r.coverage = computeCoverage(vectors, selection.use, 1.0 / rate_hz, options.quality, context);
  r.counts.total = n;
  r.counts.used = selection.used;
  r.counts.rejected_motion = selection.rejected_motion;
  r.counts.rejected_norm = selection.rejected_norm;
  r.rejected_runs = std::move(selection.rejected_runs);
  r.use = std::move(selection.use);
  judgeSensor(r, options.quality);
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return r;
}

Result<CalibrationReport> calibrateRatios(const RatioSeries& series,
                                          const CalibrationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const bool acc = options.sensors.accelerometer;
  const bool mag = options.sensors.magnetometer;
  if (acc && series.accelerometer.empty()) {
    return Error::input("no accelerometer channels to calibrate");
  }
  if (mag && series.magnetometer.empty()) {
    return Error::input("no magnetometer channels to calibrate");
  }
  CalibrationReport report;
  report.samples = series.size();
  report.rate_hz = series.rate_hz;
  report.start_s = series.start_s;
  report.duration_s = static_cast<double>(series.size()) / series.rate_hz;
  report.vcc_measured = series.vcc_measured;
  report.vcc_mean_V = series.vcc_mean_V;
  const double acc_end = acc && mag ? 0.5 : 1.0;
  if (acc) {
    auto r = calibrateSensor(series.accelerometer, series.rate_hz, SensorKind::kAccelerometer,
                             options, subProgress(options.progress, 0.0, acc_end));
    if (!r) return r.error();
    report.accelerometer = std::move(*r);
  }
  if (mag) {
    auto r = calibrateSensor(series.magnetometer, series.rate_hz, SensorKind::kMagnetometer,
                             options, subProgress(options.progress, acc ? acc_end : 0.0, 1.0));
    if (!r) return r.error();
    report.magnetometer = std::move(*r);
  }

  // Full model with both sensors: the field frame turned onto the accelerometer's.
  if (options.method == Method::kFull && report.accelerometer && report.magnetometer) {
    auto aligned = alignFieldFrame(series.accelerometer, report.accelerometer->calibration.model,
                                   report.accelerometer->use, series.magnetometer,
                                   report.magnetometer->calibration.model,
                                   report.magnetometer->use, options.robust);
    if (aligned) {
      LinearModel& m = report.magnetometer->calibration.model;
      m.K = aligned->rotation * m.K;
      report.field_alignment = *aligned;
    } else {
      report.magnetometer->verdict = worst(report.magnetometer->verdict, Verdict::kUsable);
      report.magnetometer->reasons.push_back(
          "the field frame could not be aligned on the accelerometer's: " +
          aligned.error().message);
    }
  }

  // The still-sensor check needs an accelerometer model even when only the field is asked for.
  std::optional<LinearModel> acc_model;
  std::span<const std::uint8_t> acc_use;
  if (report.accelerometer) {
    acc_model = report.accelerometer->calibration.model;
    acc_use = report.accelerometer->use;
  } else if (series.accelerometer.size() == series.magnetometer.size() &&
             !series.accelerometer.empty()) {
    if (auto start = fitAxisAlignedLinear(series.accelerometer, {}, options.gravity_mps2)) {
      acc_model = *start;
    }
  }
  report.cross = crossChecks(series.accelerometer, acc_model ? &*acc_model : nullptr, acc_use,
                             series.magnetometer,
                             report.magnetometer ? &*report.magnetometer : nullptr,
                             series.rate_hz, options);

  report.calibration.vcc_V = series.vcc_mean_V;
  if (report.accelerometer) report.calibration.accelerometer = report.accelerometer->calibration;
  if (report.magnetometer) report.calibration.magnetometer = report.magnetometer->calibration;
  judgeReport(report, options);
  return report;
}

Result<CalibrationReport> calibrateSession(const Session& session,
                                           const CalibrationOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  // The accelerometer is read whenever the session has it: the field's still-sensor check uses it.
  const bool has_acc = session.find("ax") && session.find("ay") && session.find("az");
  auto series = ratiosFromSession(session, options.profile,
                                  options.sensors.accelerometer || has_acc,
                                  options.sensors.magnetometer);
  if (!series) return series.error();
  auto report = calibrateRatios(*series, options);
  if (!report) {
    Error e = report.error();
    if (e.file.empty() && e.kind != ErrorKind::kCancelled) e.file = session.source_path;
    return e;
  }
  return report;
}

}  // namespace geste::calib
