#pragma once
// A simulated 9-axis IMU on the simulator's ground truth: a gyroscope (bias, bias random walk,
// scale factor and misalignment, white noise, saturation) next to an accelerometer and a
// magnetometer in physical units, for truth tests of the orientation filters (docs/fusion.md).
//
// Model, per sample i at the truth's rate:
//   ω_meas = sat( M · ω_true + b_i + σ_n · n_i ),   b_{i+1} = b_i + σ_rw · √Δt · w_i
// with M = I + diag(scale_error) + the small misalignment matrix, n and w independent standard
// Gaussian triples from the simulator's own random stream (bit-reproducible), and sat clipping
// each axis at ±saturation. The accelerometer is the truth's specific force plus white noise; the
// magnetometer the truth's field (+B polarity, scaled to field_norm_uT) plus white noise.

#include <cstdint>
#include <string>

#include "core/common/math_types.h"
#include "core/model/imu_series.h"
#include "core/sim/simulator.h"

namespace geste::sim {

struct GyroOptions {
  Vec3 bias_rps = Vec3::Zero();            // initial bias [rad/s]
  double bias_random_walk_rps_per_sqrt_s = 0.0;  // bias drift σ after 1 s [rad/s/√s]
  Vec3 scale_error = Vec3::Zero();         // per-axis scale factor error [-] (0.01 = +1 %)
  // Misalignment: small rotations of the axes [rad]: m(0) = x axis toward y, m(1) = x toward z,
  // m(2) = y toward z (M = I + diag(scale) + skew-free lower part of these, imu_tk's convention).
  Vec3 misalignment_rad = Vec3::Zero();
  double noise_rps = 0.0;                  // white noise σ per sample [rad/s]
  double saturation_rps = 2000.0 * kRadPerDeg;  // full scale ± [rad/s]
  double acc_noise_mps2 = 0.0;             // accelerometer white noise σ [m/s²]
  double field_norm_uT = 48.0;             // magnetometer field norm [µT]
  double mag_noise_uT = 0.0;               // magnetometer white noise σ [µT]
  std::uint64_t seed = 1;

  bool isValid(std::string* why) const;
  // The matrix M of the model.
  Mat3 scaleMisalignment() const;
};

// Needs truth.series (ScenarioOptions::record_truth_samples). Errors: no truth samples,
// invalid options.
Result<ImuSeries> simulateImu(const Truth& truth, const GyroOptions& options);

}  // namespace geste::sim
