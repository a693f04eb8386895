#pragma once
// Shared pieces of the attitude tests: seeded random rotations, the report's sensor noise, and
// synthetic static samples.

#include <cmath>
#include <random>

#include "core/attitude/references.h"
#include "core/attitude/rotation.h"
#include "core/common/math_types.h"

namespace geste::attitude::testing {

// The report's static noise in physical units (docs/method.md §1 with the report's typical
// calibration, Vcc = 5 V): 0.7 mV / (5/140 V per m/s²) and 1 mV / (5/6.1 V per field unit).
inline constexpr double kSeedSigmaAcc_mps2 = 0.7e-3 / (5.0 / 140.0);  // ≈ 0.0196
inline constexpr double kSeedSigmaField = 1.0e-3 / (5.0 / 6.1);       // ≈ 0.00122

// Uniform on SO(3): a normalised 4-D Gaussian is uniform on the unit quaternions.
inline Mat3 randomRotation(std::mt19937& prng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q(n(prng), n(prng), n(prng), n(prng));
  q.normalize();
  return q.toRotationMatrix();
}

inline Vec3 gaussianVec3(std::mt19937& prng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  return Vec3(n(prng), n(prng), n(prng));
}

inline double maxAbs(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

// What a sensor at rest with attitude C sees: Gc = Cᵀ Gt, Hc = Cᵀ Ht, plus optional noise.
struct StaticSample {
  Vec3 acc_mps2;
  Vec3 field_unit;
};
inline StaticSample sensedAtRest(const Mat3& sensor_to_earth, const AttitudeReferences& refs) {
  return {sensor_to_earth.transpose() * refs.gravity_earth_mps2,
          sensor_to_earth.transpose() * refs.field_earth_unit};
}
inline StaticSample sensedWithNoise(const Mat3& sensor_to_earth, const AttitudeReferences& refs,
                                    std::mt19937& prng, double sigma_acc_mps2,
                                    double sigma_field) {
  StaticSample s = sensedAtRest(sensor_to_earth, refs);
  s.acc_mps2 += gaussianVec3(prng, sigma_acc_mps2);
  s.field_unit += gaussianVec3(prng, sigma_field);
  return s;
}

}  // namespace geste::attitude::testing
