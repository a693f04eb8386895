#pragma once
// Helpers shared by the simulator tests: independent checks of rotations.

#include <cmath>

#include "core/sim/orientation.h"

namespace geste::sim::test {

// Angle of the rotation between two attitudes [rad] (sign of the quaternion irrelevant).
inline double rotationAngle(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// Body-frame angular velocity from a central difference of the orientation:
// ω ≈ log(C(t−h)ᵀ C(t+h)) / 2h (the rotation vector of the relative rotation).
template <typename F>
Vec3 finiteDifferenceOmega(F at, double t, double h = 1e-5) {
  Quat d = at(t - h).q_sensor_to_earth.conjugate() * at(t + h).q_sensor_to_earth;
  if (d.w() < 0) d.coeffs() *= -1.0;
  const double n = d.vec().norm();
  if (n == 0.0) return Vec3::Zero();
  const double angle = 2.0 * std::atan2(n, d.w());
  return d.vec() / n * angle / (2.0 * h);
}

}  // namespace geste::sim::test
