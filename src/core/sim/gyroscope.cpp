#include "core/sim/gyroscope.h"

#include <algorithm>
#include <cmath>

#include "core/sim/rng.h"

namespace geste::sim {

bool GyroOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!bias_rps.allFinite() || !scale_error.allFinite() || !misalignment_rad.allFinite()) {
    return fail("gyroscope bias, scale and misalignment must be finite");
  }
  if (!(bias_random_walk_rps_per_sqrt_s >= 0.0) || !(noise_rps >= 0.0) ||
      !(acc_noise_mps2 >= 0.0) || !(mag_noise_uT >= 0.0)) {
    return fail("noise and random-walk levels must be ≥ 0");
  }
  if (!(saturation_rps > 0.0)) return fail("the gyroscope saturation must be > 0 rad/s");
  if (!(field_norm_uT > 0.0) || !std::isfinite(field_norm_uT)) {
    return fail("the field norm must be > 0 µT");
  }
  return true;
}

Mat3 GyroOptions::scaleMisalignment() const {
  Mat3 m = Mat3::Identity();
  m.diagonal() += scale_error;
  m(1, 0) = misalignment_rad(0);
  m(2, 0) = misalignment_rad(1);
  m(2, 1) = misalignment_rad(2);
  return m;
}

Result<ImuSeries> simulateImu(const Truth& truth, const GyroOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (truth.series.empty()) {
    return Error::usage("the simulated IMU needs the truth samples (record_truth_samples)");
  }
  const std::size_t n = truth.series.size();
  const double dt = 1.0 / truth.rate_hz;
  // The medallion reports −B; a digital magnetometer +B.
  const double polarity = truth.polarity == FieldPolarity::kMinusB ? -1.0 : 1.0;
  const Mat3 m = options.scaleMisalignment();
  Rng rng(options.seed, RngStream::kGyro);
  Vec3 bias = options.bias_rps;

  ImuSeries imu;
  imu.source_path = "simulated";
  imu.sample_rate_hz = truth.rate_hz;
  imu.time_s.resize(n);
  imu.gyr_rps.resize(n);
  imu.acc_mps2.resize(n);
  imu.mag.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TruthSample& t = truth.series[i];
    imu.time_s[i] = t.time_s;
    Vec3 w = m * t.omega_sensor_radps + bias;
    for (int c = 0; c < 3; ++c) {
      w(c) = std::clamp(w(c) + options.noise_rps * rng.normal(), -options.saturation_rps,
                        options.saturation_rps);
    }
    imu.gyr_rps[i] = {w(0), w(1), w(2)};
    for (int c = 0; c < 3; ++c) {
      bias(c) += options.bias_random_walk_rps_per_sqrt_s * std::sqrt(dt) * rng.normal();
    }
    const Vec3& f = t.specific_force_sensor_mps2;
    imu.acc_mps2[i] = {f(0) + options.acc_noise_mps2 * rng.normal(),
                       f(1) + options.acc_noise_mps2 * rng.normal(),
                       f(2) + options.acc_noise_mps2 * rng.normal()};
    const Vec3 h = polarity * options.field_norm_uT * t.field_sensor;
    imu.mag[i] = {h(0) + options.mag_noise_uT * rng.normal(), h(1) + options.mag_noise_uT * rng.normal(),
                  h(2) + options.mag_noise_uT * rng.normal()};
  }
  return imu;
}

}  // namespace geste::sim
