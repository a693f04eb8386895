#pragma once
// Synthetic ratio samples for the unit tests: directions drawn uniformly on the sphere (or a
// chosen subset), mapped through a known model, with white Gaussian noise on each channel.

#include <Eigen/LU>
#include <random>
#include <vector>

#include "core/common/math_types.h"
#include "core/model/sensor_model.h"

namespace geste::calib::testing {

inline Vec3 randomUnit(std::mt19937& prng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do {
    v = Vec3(n(prng), n(prng), n(prng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// The medallion's accelerometer, roughly: S ≈ 140, b = 1/O ≈ 0.5.
inline LinearModel accelLikeModel() {
  LinearModel m;
  m.K = Vec3(140.3, 139.4, 134.8).asDiagonal();
  m.b = Vec3(1.0 / 2.046, 1.0 / 2.005, 1.0 / 1.940);
  return m;
}

// r = K⁻¹ (R u) + b + noise for `count` uniform directions u.
inline std::vector<Vec3> sphereSamples(const LinearModel& model, double reference_norm,
                                       std::size_t count, double sigma, std::mt19937& prng) {
  std::normal_distribution<double> noise(0.0, sigma);
  const Mat3 inverse = model.K.inverse();
  std::vector<Vec3> out(count);
  for (Vec3& r : out) {
    r = inverse * (reference_norm * randomUnit(prng)) + model.b;
    for (int k = 0; k < 3; ++k) r[k] += noise(prng);
  }
  return out;
}

}  // namespace geste::calib::testing
