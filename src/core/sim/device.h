#pragma once
// The simulated medallion's own transfer function: the per-session calibration truth.
//
// Eq. 3 parameters are drawn around the means of the report's ten regression calibrations
// (docs/method.md §4, the repeatability table): each S gets a relative spread, each O a smaller one, because the
// report's repeatability is ~0.4 % on S and ~0.05 % on O, and the extremum and regression
// methods differ by 2-3 % on S. In full-model mode each sensing axis is also tilted (a random
// direction, angle up to misalignment_deg) and picks up cross-axis sensitivity, giving a
// non-diagonal K = U⁻¹ · diag(S) with b = 1/O, converted through LinearModel exactly as the
// calibration code will invert it.

#include <cstdint>
#include <optional>
#include <string>

#include "core/model/calibration.h"
#include "core/model/sensor_model.h"

namespace geste::sim {

struct DeviceOptions {
  // Centre of the draw: the report's regression means, x y z (docs/method.md §4).
  Vec3 accel_S_centre = Vec3(140.283, 139.404, 134.795);   // m/s² per (V/Vcc)
  Vec3 accel_O_centre = Vec3(2.04626, 2.00455, 1.93976);   // Vcc / zero-g voltage
  Vec3 field_S_centre = Vec3(6.2254, 6.2128, 5.9850);      // field units per (V/Vcc)
  Vec3 field_O_centre = Vec3(2.74272, 1.65162, 2.26297);   // Vcc / zero-field voltage
  double S_spread = 0.01;    // half-width of the uniform relative draw of each S [-]
  double O_spread = 0.005;   // half-width of the uniform relative draw of each O [-]
  bool full_model = false;   // tilt the axes and add cross-axis terms (3×3 K)
  double misalignment_deg = 2.0;  // largest tilt of a sensing axis [deg] (full model)
  double cross_axis = 0.01;  // largest cross-axis sensitivity, fraction of the axis gain
  bool isValid(std::string* why) const;
};

struct SensorTruth {
  LinearModel model;                 // what the voltages are made with
  std::optional<DiagonalModel> eq3;  // the O/S form (absent in full-model mode)
  DiagonalModel nominal;             // the drawn per-axis O/S before misalignment
};

struct DeviceTruth {
  SensorTruth accelerometer;
  SensorTruth magnetometer;
  double vcc_nominal_V = 5.0;
  bool full_model = false;
  double misalignment_deg = 0.0;
  double cross_axis = 0.0;
};

// Draws a device from `seed` (stream RngStream::kDevice): the same seed gives the same device
// whatever the scenario.
DeviceTruth drawDevice(const DeviceOptions& options, std::uint64_t seed, double vcc_nominal_V);

// The true calibration as a model::Calibration (method "truth"), for the calibration JSON.
Calibration trueCalibration(const DeviceTruth& device, double gravity_mps2);

}  // namespace geste::sim
