// dynamic-x|y|z: the report's constrained mode (docs/method.md §6). A still start at C0, then
// C(t) = C0 · R_axis(θ(t)): the box only turns about one of its own axes while it is pushed
// around (minimum-jerk pushes, peak acceleration ≤ max_acc_mps2, stops between pushes).
// The first push is the report's example: straight south (−x, x being north), no turn, so the
// earth-frame acceleration first points south and then north while the box stops.

#include <algorithm>
#include <cmath>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

namespace {

Pose defaultInitialPose(int axis) {
  switch (axis) {
    case 0: return {0.0, 0.0, 30.0};   // x horizontal, 30° west of north
    case 1: return {0.0, 0.0, -45.0};  // y horizontal, pointing north-west
    default: return {0.0, 0.0, 0.0};   // flat on the table
  }
}

Vec3 horizontal(double azimuth_rad) { return Vec3(std::cos(azimuth_rad), std::sin(azimuth_rad), 0); }

}  // namespace

Trajectory buildDynamic(const ScenarioOptions& options, int free_axis, Rng& rng) {
  const DynamicScenario& d = options.dynamic;
  Trajectory t;
  const Quat c0 = quatFromPose(d.initial_attitude.value_or(defaultInitialPose(free_axis)));
  t.free_axis = free_axis;
  t.initial_attitude = c0;
  const Vec3 axis = Vec3::Unit(free_axis);
  ScalarProfile theta(0.0);

  addPhase(t, "still", 0.0, d.still_s);
  t.holds.push_back({0.0, d.still_s, c0});
  // With --duration the pushes go on while they fit before the end rest; else d.pushes.
  const bool fit_to_duration = options.duration_s.has_value();
  const double limit = fit_to_duration ? *options.duration_s - d.end_rest_s : 0.0;
  double cursor = d.still_s;
  double theta_now = 0.0;
  Vec3 pos = Vec3::Zero();
  for (int i = 0; fit_to_duration || i < d.pushes; ++i) {
    const double length = rng.uniform(d.push_min_m, d.push_max_m);
    const double peak = d.max_acc_mps2 * (i == 0 ? 0.9 : rng.uniform(0.6, 1.0));
    const double duration = std::sqrt(kMinJerkPeakAccel * length / peak);
    const double rest = rng.uniform(d.rest_min_s, d.rest_max_s);
    Vec3 dir(-1.0, 0.0, 0.0);  // the first push: south
    if (i > 0) {
      double az = rng.uniform(-kPi, kPi);
      const Vec3 flat(pos.x(), pos.y(), 0.0);
      // Keep the box near where it started: beyond 0.4 m, head back within ±60°.
      if (flat.norm() > 0.4) az = std::atan2(-pos.y(), -pos.x()) + rng.uniform(-1.0, 1.0);
      dir = horizontal(az);
      if (free_axis != 2) {
        double el = rng.uniform(-d.elevation_max_deg, d.elevation_max_deg) * kRadPerDeg;
        if (std::abs(pos.z()) > 0.3) el = -std::copysign(std::abs(el), pos.z());
        dir = std::cos(el) * dir + std::sin(el) * Vec3::UnitZ();
      }
    }
    double turn_end = cursor;
    double turn = 0.0;
    if (i > 0 && d.turn_max_deg > 0.0) {
      turn = rng.sign() * rng.uniform(d.turn_min_deg, d.turn_max_deg) * kRadPerDeg;
      const double lim = d.tilt_limit_deg * kRadPerDeg;
      if (free_axis != 2 && std::abs(theta_now + turn) > lim) turn = -turn;
      if (free_axis != 2 && std::abs(theta_now + turn) > lim) {
        turn = std::copysign(lim, theta_now + turn) - theta_now;
      }
    }
    const double turn_start = cursor + rng.uniform(0.0, 0.2) * duration;
    const double turn_duration = duration * rng.uniform(0.8, 1.2);
    if (turn != 0.0) turn_end = turn_start + turn_duration;
    const double push_end = std::max(cursor + duration, turn_end);
    if (fit_to_duration && push_end > limit) break;
    t.translation.addMove(cursor, duration, length * dir);
    if (turn != 0.0) theta.addStep(turn_start, turn_duration, turn);
    theta_now += turn;
    pos += length * dir;
    addPhase(t, "push-" + std::to_string(i + 1), cursor, push_end);
    cursor = push_end;
    const bool more = fit_to_duration ? cursor + rest < limit : i + 1 < d.pushes;
    if (!more) break;
    addPhase(t, "rest-" + std::to_string(i + 1), cursor, cursor + rest);
    t.holds.push_back({cursor, cursor + rest, c0 * axisAngle(axis, theta_now)});
    cursor += rest;
  }
  const double end = options.duration_s.value_or(cursor + d.end_rest_s);
  if (end > cursor) {
    addPhase(t, "still", cursor, end);
    t.holds.push_back({cursor, end, c0 * axisAngle(axis, theta_now)});
  }
  t.natural_duration_s = std::max(end, cursor);
  t.orientation = [c0, axis, theta](double time) {
    const ScalarState th = theta.at(time);
    Attitude a;
    a.q_sensor_to_earth = c0 * axisAngle(axis, th.value);
    a.omega_sensor_radps = axis * th.rate;
    return a;
  };
  return t;
}

}  // namespace geste::sim
