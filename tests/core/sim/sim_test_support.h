#pragma once
// Shared pieces of the simulator tests: an ideal chain, small statistics and independent
// checks of rotations.

#include <cmath>
#include <vector>

#include "core/sim/orientation.h"
#include "core/sim/simulator.h"

namespace geste::sim::testing {

// Shared by the simulator tests: options for an ideal chain and small statistics.

// No bandwidth, no noise, no quantization, no clipping: the voltages are Eq. 3 exactly.
inline ScenarioOptions idealOptions(Scenario scenario) {
  ScenarioOptions o;
  o.scenario = scenario;
  o.chain.bandwidth = false;
  o.chain.noise = false;
  o.chain.quantize = false;
  o.chain.clip_to_supply = false;
  return o;
}

inline SimulatedSession run(const ScenarioOptions& o) {
  auto r = simulate(o);
  if (!r) {
    ADD_FAILURE() << r.error().toString();
    return {};
  }
  return std::move(*r);
}

inline double mean(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = v.size();
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return s / static_cast<double>(to - from);
}

inline double stddev(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = v.size();
  const double m = mean(v, from, to);
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += (v[i] - m) * (v[i] - m);
  return std::sqrt(s / static_cast<double>(to - from - 1));
}

inline Vec3 channels3(const Session& s, const char* a, const char* b, const char* c,
                      std::size_t i) {
  return Vec3(s.find(a)->values[i], s.find(b)->values[i], s.find(c)->values[i]);
}

// Helpers shared by the simulator tests: independent checks of rotations.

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

}  // namespace geste::sim::testing
