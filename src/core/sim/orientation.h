#pragma once
// Orientation paths with their exact angular velocity. C(t) is the rotation sensor → earth
// (NWU), stored as a unit quaternion; ω is the angular velocity of the sensor expressed in the
// sensor frame (what a gyroscope would read), related by dC/dt = C · [ω]×.
//
// Two constructions cover every scenario:
// - KeyframePath: holds at given attitudes joined by geodesic (single-axis) transitions timed
//   by the minimum-jerk law, so ω = axis · angle · s'(τ) / T is exact.
// - axis chains: C = R(a1, θ1) · R(a2, θ2) · ... with each θi a ScalarProfile; then
//   ω = Σ (R_{i+1} ⋯ R_n)ᵀ · ai · θi' (the composition rule, applied factor by factor).

#include <Eigen/Geometry>
#include <vector>

#include "core/common/math_types.h"
#include "core/sim/profiles.h"

namespace geste::sim {

using Quat = Eigen::Quaterniond;

struct Attitude {
  Quat q_sensor_to_earth = Quat::Identity();
  Vec3 omega_sensor_radps = Vec3::Zero();
};

// Euler Z-Y-X (docs/method.md §2): C = Rz(yaw) · Ry(pitch) · Rx(roll), angles in degrees.
Quat quatFromEulerDeg(double roll_deg, double pitch_deg, double yaw_deg);
// roll, pitch, yaw [deg]; roll and yaw in (−180, 180], pitch in [−90, 90].
Vec3 eulerDegFromQuat(const Quat& q);
// Rotation by angle_rad about a unit axis (active, right-handed).
Quat axisAngle(const Vec3& axis_unit, double angle_rad);

// C = A · B, with ω = Bᵀ ω_A + ω_B.
Attitude compose(const Attitude& a, const Attitude& b);

// One factor R(axis, θ(t)) of an axis chain.
struct AxisFactor {
  Vec3 axis_unit;
  ScalarProfile angle_rad;
};
// The product of the factors, left to right, at time t.
Attitude evaluateAxisChain(const std::vector<AxisFactor>& factors, double t_s);
// Same, with the angles (and rates) already evaluated.
struct AxisAngleRate { Vec3 axis_unit; double angle_rad; double rate_radps; };
Attitude evaluateAxisChain(const std::vector<AxisAngleRate>& factors);

class KeyframePath {
 public:
  explicit KeyframePath(const Quat& start = Quat::Identity());
  // Stays at the current attitude until t_s (no-op if t_s is not after the last segment).
  void holdUntil(double t_s);
  // Turns from the current attitude to `target` along the shortest geodesic, starting at the
  // end of the last segment and lasting duration_s (minimum-jerk time law).
  void turnTo(const Quat& target, double duration_s);
  double endTimeS() const { return end_s_; }
  const Quat& endAttitude() const { return end_q_; }
  Attitude at(double t_s) const;

 private:
  struct Segment {
    double t0_s, duration_s;
    Quat q0;
    Vec3 axis_unit;
    double angle_rad;
  };
  std::vector<Segment> segments_;
  Quat start_q_;
  Quat end_q_;
  double end_s_ = 0.0;
};

}  // namespace geste::sim
