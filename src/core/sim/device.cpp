#include "core/sim/device.h"

#include <Eigen/LU>
#include <cmath>

#include "core/sim/rng.h"

namespace geste::sim {

bool DeviceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  for (const Vec3* v : {&accel_S_centre, &accel_O_centre, &field_S_centre, &field_O_centre}) {
    if (!v->allFinite() || (v->array() <= 0.0).any()) {
      return fail("device O/S centres must be finite and positive");
    }
  }
  if (!(S_spread >= 0.0 && S_spread < 0.5) || !(O_spread >= 0.0 && O_spread < 0.5)) {
    return fail("device S/O spreads must be in [0, 0.5)");
  }
  if (!(misalignment_deg >= 0.0 && misalignment_deg <= 20.0)) {
    return fail("misalignment must be in [0, 20] degrees");
  }
  if (!(cross_axis >= 0.0 && cross_axis <= 0.2)) return fail("cross-axis must be in [0, 0.2]");
  return true;
}

namespace {

DiagonalModel drawDiagonal(Rng& rng, const Vec3& S_centre, const Vec3& O_centre,
                           const DeviceOptions& o) {
  DiagonalModel d;
  for (int k = 0; k < 3; ++k) {
    d.S[k] = S_centre[k] * (1.0 + rng.uniform(-o.S_spread, o.S_spread));
    d.O[k] = O_centre[k] * (1.0 + rng.uniform(-o.O_spread, o.O_spread));
  }
  return d;
}

// Rows are the sensing directions (tilted unit axes) plus cross-axis terms: the voltage
// ratio of axis k is (row_k · A) / S_k + b_k.
Mat3 drawSensingMatrix(Rng& rng, const DeviceOptions& o) {
  Mat3 u = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k);
    // A random direction perpendicular to the axis, tilted by an angle up to the bound.
    const Vec3 p1 = Vec3::Unit((k + 1) % 3);
    const Vec3 p2 = Vec3::Unit((k + 2) % 3);
    const double az = rng.uniform(0.0, 2.0 * kPi);
    const double tilt = rng.uniform(0.0, o.misalignment_deg) * kRadPerDeg;
    const Vec3 dir = std::cos(tilt) * e + std::sin(tilt) * (std::cos(az) * p1 + std::sin(az) * p2);
    u.row(k) = dir.transpose();
    for (int j = 0; j < 3; ++j) {
      if (j != k) u(k, j) += rng.uniform(-o.cross_axis, o.cross_axis);
    }
  }
  return u;
}

SensorTruth finishSensor(Rng& rng, const DiagonalModel& nominal, const DeviceOptions& o) {
  SensorTruth s;
  s.nominal = nominal;
  if (!o.full_model) {
    s.eq3 = nominal;
    s.model = toLinear(nominal);
    return s;
  }
  const Mat3 u = drawSensingMatrix(rng, o);
  s.model.K = u.inverse() * nominal.S.asDiagonal();
  s.model.b = nominal.O.cwiseInverse();
  return s;
}

SensorCalibration toSensorCalibration(const SensorTruth& s, double reference_norm) {
  SensorCalibration c;
  c.model = s.model;
  c.eq3 = s.eq3;
  c.reference_norm = reference_norm;
  c.method = CalibrationMethod::kTruth;
  return c;
}

}  // namespace

DeviceTruth drawDevice(const DeviceOptions& options, std::uint64_t seed, double vcc_nominal_V) {
  Rng rng(seed, RngStream::kDevice);
  DeviceTruth d;
  d.vcc_nominal_V = vcc_nominal_V;
  d.full_model = options.full_model;
  // Both diagonal parts first, then the axis tilts: --full-model keeps the same O/S.
  const DiagonalModel acc = drawDiagonal(rng, options.accel_S_centre, options.accel_O_centre,
                                         options);
  const DiagonalModel mag = drawDiagonal(rng, options.field_S_centre, options.field_O_centre,
                                         options);
  d.accelerometer = finishSensor(rng, acc, options);
  d.magnetometer = finishSensor(rng, mag, options);
  if (options.full_model) {
    d.misalignment_deg = options.misalignment_deg;
    d.cross_axis = options.cross_axis;
  }
  return d;
}

Calibration trueCalibration(const DeviceTruth& device, double gravity_mps2) {
  Calibration c;
  c.vcc_V = device.vcc_nominal_V;
  c.accelerometer = toSensorCalibration(device.accelerometer, gravity_mps2);
  c.magnetometer = toSensorCalibration(device.magnetometer, 1.0);
  return c;
}

}  // namespace geste::sim
