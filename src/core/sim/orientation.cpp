#include "core/sim/orientation.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace geste::sim {

Quat axisAngle(const Vec3& axis_unit, double angle_rad) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis_unit));
}

Quat quatFromEulerDeg(double roll_deg, double pitch_deg, double yaw_deg) {
  return axisAngle(Vec3::UnitZ(), yaw_deg * kRadPerDeg) *
         axisAngle(Vec3::UnitY(), pitch_deg * kRadPerDeg) *
         axisAngle(Vec3::UnitX(), roll_deg * kRadPerDeg);
}

namespace {
// atan2 gives [−π, π]; the contract is (−180, 180].
double wrapDeg(double angle_rad) {
  double deg = angle_rad * kDegPerRad;
  if (deg <= -180.0) deg += 360.0;
  if (deg > 180.0) deg -= 360.0;
  return deg;
}
}  // namespace

Vec3 eulerDegFromQuat(const Quat& q) {
  const Mat3 c = q.normalized().toRotationMatrix();
  const double roll = std::atan2(c(2, 1), c(2, 2));
  const double pitch = std::asin(std::clamp(-c(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(c(1, 0), c(0, 0));
  return Vec3(wrapDeg(roll), pitch * kDegPerRad, wrapDeg(yaw));
}

Attitude compose(const Attitude& a, const Attitude& b) {
  Attitude out;
  out.q_sensor_to_earth = a.q_sensor_to_earth * b.q_sensor_to_earth;
  out.omega_sensor_radps =
      b.q_sensor_to_earth.conjugate() * a.omega_sensor_radps + b.omega_sensor_radps;
  return out;
}

Attitude evaluateAxisChain(const std::vector<AxisAngleRate>& factors) {
  Attitude out;
  for (const AxisAngleRate& f : factors) {
    Attitude step;
    step.q_sensor_to_earth = axisAngle(f.axis_unit, f.angle_rad);
    step.omega_sensor_radps = f.axis_unit * f.rate_radps;
    out = compose(out, step);
  }
  return out;
}

Attitude evaluateAxisChain(const std::vector<AxisFactor>& factors, double t_s) {
  std::vector<AxisAngleRate> evaluated;
  evaluated.reserve(factors.size());
  for (const AxisFactor& f : factors) {
    const ScalarState s = f.angle_rad.at(t_s);
    evaluated.push_back({f.axis_unit, s.value, s.rate});
  }
  return evaluateAxisChain(evaluated);
}

KeyframePath::KeyframePath(const Quat& start) : start_q_(start.normalized()), end_q_(start_q_) {}

void KeyframePath::holdUntil(double t_s) { end_s_ = std::max(end_s_, t_s); }

void KeyframePath::turnTo(const Quat& target, double duration_s) {
  assert(duration_s > 0.0);
  Quat dq = end_q_.conjugate() * target.normalized();
  if (dq.w() < 0.0) dq.coeffs() *= -1.0;  // shortest way round
  const double vec_norm = dq.vec().norm();
  Segment seg{end_s_, duration_s, end_q_, Vec3::UnitX(), 0.0};
  if (vec_norm > 0.0) {
    seg.axis_unit = dq.vec() / vec_norm;
    seg.angle_rad = 2.0 * std::atan2(vec_norm, dq.w());
  }
  segments_.push_back(seg);
  end_q_ = (end_q_ * axisAngle(seg.axis_unit, seg.angle_rad)).normalized();
  end_s_ += duration_s;
}

Attitude KeyframePath::at(double t_s) const {
  Attitude out;
  out.q_sensor_to_earth = start_q_;
  // The last segment that started at or before t; segments are in time order.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.t0_s; });
  if (it == segments_.begin()) return out;
  const Segment& seg = *(it - 1);
  const double tau = (t_s - seg.t0_s) / seg.duration_s;
  if (tau >= 1.0) {
    out.q_sensor_to_earth = seg.q0 * axisAngle(seg.axis_unit, seg.angle_rad);
    return out;
  }
  out.q_sensor_to_earth = seg.q0 * axisAngle(seg.axis_unit, seg.angle_rad * minJerk(tau));
  out.omega_sensor_radps = seg.axis_unit * (seg.angle_rad * minJerkRate(tau) / seg.duration_s);
  return out;
}

}  // namespace geste::sim
