#include "core/protocols/protocol_session.h"

#include <algorithm>
#include <cmath>

#include "core/attitude/rotation.h"
#include "core/attitude/static_attitude.h"

namespace geste::protocols {

bool ProtocolSessionOptions::isValid(std::string* why) const {
  return apply.isValid(why) && references.isValid(why) && static_periods.isValid(why);
}

Result<ProtocolSession> prepareReadings(std::vector<Vec3> acc_sensor_mps2,
                                        std::vector<Vec3> field_sensor_unit, TimeBase time,
                                        const ProtocolSessionOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (acc_sensor_mps2.size() != time.size() || field_sensor_unit.size() != time.size()) {
    return Error::input("the readings and the time base have different lengths");
  }
  if (time.size() < 3) {
    return Error::input("the session has " + std::to_string(time.size()) +
                        " samples: a protocol needs at least a few seconds of recording");
  }
  const double step = time.meanStepS();
  if (!(step > 0.0) || !std::isfinite(step)) {
    return Error::input("the session's time does not increase: no sample rate");
  }
  ProtocolSession out;
  out.sample_rate_hz = 1.0 / step;
  if (!time.isUniform()) {
    out.warnings.push_back("the time column is irregular: the integrals use its mean rate (" +
                           std::to_string(out.sample_rate_hz) + " Hz)");
  }
  out.references = options.references;
  auto still = analysis::detectStaticPeriods(acc_sensor_mps2, field_sensor_unit, time,
                                             options.static_periods);
  if (!still) return still.error();
  out.still = std::move(*still);
  out.time = std::move(time);
  out.acc_sensor_mps2 = std::move(acc_sensor_mps2);
  out.field_sensor_unit = std::move(field_sensor_unit);
  return out;
}

Result<ProtocolSession> prepareSession(const Session& session,
                                       const std::optional<Calibration>& calibration,
                                       const SensorProfile& profile,
                                       const ProtocolSessionOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (profile.ratiometric && !calibration) {
    return Error::usage("a calibration is required: the " + profile.name +
                        " profile's channels are voltages (make one with geste calibrate)");
  }
  auto series = analysis::applyCalibration(session, calibration.value_or(Calibration{}),
                                           profile, options.apply);
  if (!series) return series.error();
  auto out = prepareReadings(std::move(series->acc_sensor_mps2),
                             std::move(series->field_sensor_unit), session.time, options);
  if (!out) return out.error();
  out->warnings.insert(out->warnings.begin(), series->warnings.begin(), series->warnings.end());
  return out;
}

Result<Mat3> stillAttitude(const analysis::StaticPeriod& period,
                           const attitude::AttitudeReferences& references) {
  return attitude::triadAttitude(period.mean_acc_sensor_mps2, period.mean_field_sensor_unit,
                                 references);
}

Vec3 eulerDeg(const Mat3& sensor_to_earth) {
  const attitude::EulerZyxDeg e = attitude::eulerFromMatrix(sensor_to_earth);
  return Vec3(e.roll_deg, e.pitch_deg, e.yaw_deg);
}

std::size_t sampleAtOrAfter(const TimeBase& time, double t_s) {
  const std::size_t n = time.size();
  if (n == 0) return 0;
  if (time.isUniform()) {
    const double rate = *time.rateHz();
    const double k = std::ceil((t_s - time.startS()) * rate - 1e-9);
    if (k <= 0.0) return 0;
    return std::min(n, static_cast<std::size_t>(k));
  }
  const auto& ts = time.explicitTimesS();
  return static_cast<std::size_t>(std::lower_bound(ts.begin(), ts.end(), t_s) - ts.begin());
}

}  // namespace geste::protocols
