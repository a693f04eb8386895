#include "core/pipeline/process.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/huge_pages.h"
#include "core/fusion/imu_from_session.h"
#include "core/pipeline/calibrated_blocks.h"
#include "core/pipeline/series_ops.h"
#include "core/pipeline/steps.h"
#include "core/common/number_text.h"

namespace geste::pipeline {
namespace detail {

Error sessionError(const Session& session, ErrorKind kind, std::string message) {
  Error e;
  e.kind = kind;
  e.file = session.source_path;
  e.message = std::move(message);
  return e;
}

void allocateCurve(std::vector<double>& curve, std::size_t n) {
  curve.clear();
  curve.reserve(n);
  adviseHugePages(curve.data(), n * sizeof(double));
  curve.resize(n);
}

std::string number(double value, int digits) { return formatSignificant(value, digits); }

}  // namespace detail

namespace {

using detail::number;
using detail::sessionError;

// Progress shares of the steps (measured proportions of a static run, roughly).
constexpr double kCalibratedAt = 0.15;
constexpr double kPrefilteredAt = 0.25;

// The prefilter works on the six calibrated components at once (one multi-channel filtfilt).
Status prefilter(analysis::CalibratedSeries& series, double rate_hz, const FilterOptions& filter,
                 const ProgressCallback& progress) {
  const std::size_t n = series.size();
  std::vector<std::vector<double>> components(6, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      components[k][i] = series.acc_sensor_mps2[i][k];
      components[3 + k][i] = series.field_sensor_unit[i][k];
    }
  }
  std::vector<std::span<double>> spans(components.begin(), components.end());
  if (Status s = lowpassChannels(spans, rate_hz, filter.prefilter_hz, filter.order,
                                 filter.zero_phase, "{prefilter_hz}", progress);
      !s) {
    return s;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      series.acc_sensor_mps2[i][k] = components[k][i];
      series.field_sensor_unit[i][k] = components[3 + k][i];
    }
  }
  return {};
}

void keepCalibrated(const analysis::CalibratedSeries& series, ProcessingResult& r) {
  const std::size_t n = series.size();
  for (auto* v : {&r.acc_x_mps2, &r.acc_y_mps2, &r.acc_z_mps2, &r.acc_norm_mps2, &r.field_x,
                  &r.field_y, &r.field_z, &r.field_norm}) {
    detail::allocateCurve(*v, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = series.acc_sensor_mps2[i];
    const Vec3& h = series.field_sensor_unit[i];
    r.acc_x_mps2[i] = a.x();
    r.acc_y_mps2[i] = a.y();
    r.acc_z_mps2[i] = a.z();
    r.acc_norm_mps2[i] = a.norm();
    r.field_x[i] = h.x();
    r.field_y[i] = h.y();
    r.field_z[i] = h.z();
    r.field_norm[i] = h.norm();
  }
}

void countFlags(ProcessingResult& r) {
  ProcessingSummary& s = r.summary;
  s.samples = r.flags.size();
  s.moving = s.disturbed = s.no_attitude = s.unconstrained = s.unreliable = s.unfiltered = 0;
  for (std::uint8_t f : r.flags) {
    s.moving += (f & kFlagMoving) ? 1 : 0;
    s.disturbed += (f & kFlagDisturbed) ? 1 : 0;
    s.no_attitude += (f & kFlagNoAttitude) ? 1 : 0;
    s.unconstrained += (f & kFlagUnconstrained) ? 1 : 0;
    s.unfiltered += (f & kFlagUnfiltered) ? 1 : 0;
    if (r.mode == Mode::kStatic) s.unreliable += (f & kUnreliableFlags) ? 1 : 0;
  }
}

}  // namespace

Result<RunReferences> resolveRunReferences(const ProcessingOptions& options) {
  auto earth_references = earth::resolveEarthReferences(options.earth);
  if (!earth_references) return earth_references.error();
  RunReferences r;
  r.earth = *earth_references;
  r.attitude.gravity_earth_mps2 = earth::gravityReferenceNWU(r.earth);
  r.attitude.field_earth_unit = earth::fieldReferenceNWU(r.earth, options.profile, options.north);
  std::string why;
  if (!r.attitude.isValid(&why)) {
    return Error::input("the Earth references cannot give an attitude: " + why);
  }
  return r;
}

namespace {

Result<ProcessingResult> processUniform(const Session& session, const ProcessingOptions& options);

}  // namespace

Result<ProcessingResult> process(const Session& session, const ProcessingOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (options.mode == Mode::kFusion) {
    // The filters step at one rate: repeated samples go, jittery times are resampled.
    std::vector<std::string> notes;
    auto uniform = fusion::uniformTimeBase(session, options.fusion.units.max_jitter, &notes);
    if (!uniform) return uniform.error();
    if (*uniform) {
      auto r = processUniform(**uniform, options);
      if (r) r->warnings.insert(r->warnings.begin(), notes.begin(), notes.end());
      return r;
    }
  }
  return processUniform(session, options);
}

namespace {

Result<ProcessingResult> processUniform(const Session& session, const ProcessingOptions& options) {
  std::string why;
  const ProgressCallback& progress = options.progress;
  if (!reportProgress(progress, 0.0)) return Error::cancelled();
  const std::size_t n = session.rows();
  if (n < 3) {
    return sessionError(session, ErrorKind::kInput,
                        "the session has " + std::to_string(n) +
                            " samples: the attitude needs at least 3");
  }

  ProcessingResult r;
  r.mode = options.mode;
  r.time = session.time;
  if (auto rate = session.time.rateHz(); rate && std::isfinite(*rate) && *rate > 0.0) {
    r.sample_rate_hz = *rate;
  } else {
    const double step = session.time.meanStepS();
    if (!(step > 0.0) || !std::isfinite(step)) {
      return sessionError(session, ErrorKind::kInput,
                          "the time column does not increase: no sample rate can be derived");
    }
    r.sample_rate_hz = 1.0 / step;
    r.warnings.push_back("the time column is not uniform: filters and integrals use its mean "
                         "rate, " + number(r.sample_rate_hz, 6) + " Hz");
  }

  auto references = resolveRunReferences(options);
  if (!references) return references.error();
  r.references = references->earth;
  r.attitude_references = references->attitude;

  if (options.mode == Mode::kFusion && !session.find("hx") && !options.calibration) {
    // 6D from a gyro + accelerometer session: nothing to calibrate but the units.
    Status s = detail::runFusion(session, nullptr, options, r, progress);
    if (!s) return s.error();
    countFlags(r);
    if (!reportProgress(progress, 1.0)) return Error::cancelled();
    return r;
  }

  const Calibration none;  // generic readings used as they are
  auto blocks = CalibratedBlocks::create(
      session, options.calibration ? *options.calibration : none, options.profile, options.apply);
  if (!blocks) return blocks.error();
  r.warnings.insert(r.warnings.end(), blocks->warnings().begin(), blocks->warnings().end());

  // The static mode streams the calibration block by block unless something needs the whole
  // calibrated series: the prefilter, the kept curves, the still periods.
  const bool whole_series = options.mode != Mode::kStatic || options.filter.prefilter_hz > 0.0 ||
                            options.contents.calibrated || options.contents.static_periods;
  std::optional<analysis::CalibratedSeries> series;
  if (whole_series) {
    auto all = blocks->all();
    if (!all) return all.error();
    series = std::move(*all);
    if (!reportProgress(progress, kCalibratedAt)) return Error::cancelled();
    if (options.filter.prefilter_hz > 0.0) {
      if (Status s = prefilter(*series, r.sample_rate_hz, options.filter,
                               subProgress(progress, kCalibratedAt, kPrefilteredAt));
          !s) {
        if (s.error().kind != ErrorKind::kCancelled) s.error().file = session.source_path;
        return s.error();
      }
      if (auto warning = lowpassTransientWarning(n, r.sample_rate_hz, options.filter.prefilter_hz,
                                                 options.filter.order, options.filter.zero_phase,
                                                 "{prefilter_hz}")) {
        r.warnings.push_back(std::move(*warning));
      }
    }
    if (options.contents.calibrated) keepCalibrated(*series, r);
  }

  const double begin = whole_series ? kPrefilteredAt : 0.0;
  const ProgressCallback rest = subProgress(progress, begin, 1.0);
  Status s = options.mode == Mode::kStatic
                 ? detail::runStatic(session, *blocks, series ? &*series : nullptr, options, r,
                                     rest)
             : options.mode == Mode::kDynamic ? detail::runDynamic(session, *series, options, r, rest)
                                              : detail::runFusion(session, &*series, options, r, rest);
  if (!s) return s.error();
  countFlags(r);
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return r;
}

}  // namespace

}  // namespace geste::pipeline
