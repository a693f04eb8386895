// archery: the medallion on the drawing wrist (docs/method.md §8, report §VI). Rest, raise to the set
// position, draw (the main pull, then a creep at draw_end_speed_mps: the coach wants the last
// centimetres smooth at 1-2 mm/s), anchor (the creep stops, tiny tremor only), release (a
// short minimum-jerk jolt backwards: its acceleration lobe lasts release_shock_s and peaks at
// release_peak_acc_mps2), follow-through, rest.

#include <algorithm>
#include <cmath>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

Trajectory buildArchery(const ScenarioOptions& options, Rng& rng) {
  const ArcheryScenario& a = options.archery;
  Trajectory t;
  const double az = a.target_azimuth_deg;
  const double az_rad = az * kRadPerDeg;
  const Vec3 ahead(std::cos(az_rad), std::sin(az_rad), 0.0);  // towards the target (NWU)
  const Vec3 up = Vec3::UnitZ();

  // Wrist attitudes (Euler Z-Y-X, deg): hanging, wrist vertical at the string, end of the
  // draw, after the release.
  const Quat rest_q = quatFromPose({-10.0, -70.0, az});
  const Quat set_q = quatFromPose({-85.0, 0.0, az});
  const Quat draw_end_q = quatFromPose({-88.0, 2.0, az + 3.0});
  const Quat follow_q = quatFromPose({-70.0, -15.0, az + 12.0});

  KeyframePath path(rest_q);
  double cursor = 0.0;
  addPhase(t, "rest", cursor, a.rest_s);
  t.holds.push_back({0.0, a.rest_s, rest_q});
  cursor = a.rest_s;
  path.holdUntil(cursor);

  t.translation.addMove(cursor, a.raise_s, 0.3 * ahead + 0.5 * up);
  path.turnTo(set_q, a.raise_s);
  addPhase(t, "raise", cursor, cursor + a.raise_s);
  cursor += a.raise_s;

  addPhase(t, "set", cursor, cursor + a.set_s);
  cursor += a.set_s;
  path.holdUntil(cursor);

  // The creep is a velocity ramp 0 → v_end under the main pull, kept through the creep and
  // ramped back to 0 at the start of the anchor; the main pull covers what is left of the
  // draw length.
  const double v_end = a.draw_end_speed_mps;
  const double stop_s = std::min(0.5, 0.5 * a.anchor_s);
  const double main_m = a.draw_length_m - v_end * (0.5 * a.draw_s + a.creep_s + 0.5 * stop_s);
  t.translation.addMove(cursor, a.draw_s, -main_m * ahead);
  t.translation.addVelocityRamp(cursor, a.draw_s, -v_end * ahead);
  path.turnTo(draw_end_q, a.draw_s);
  addPhase(t, "draw", cursor, cursor + a.draw_s + a.creep_s);
  cursor += a.draw_s + a.creep_s;

  t.translation.addVelocityRamp(cursor, stop_s, v_end * ahead);
  addPhase(t, "anchor", cursor, cursor + a.anchor_s);
  cursor += a.anchor_s;
  path.holdUntil(cursor);

  const double release_t = cursor;
  const double shock_T = 2.0 * a.release_shock_s;  // acceleration lobe + deceleration lobe
  const double shock_m = a.release_peak_acc_mps2 * shock_T * shock_T / kMinJerkPeakAccel;
  t.translation.addMove(release_t, shock_T, -shock_m * ahead);
  const Vec3 follow_dir = (-0.9 * ahead - 0.3 * up).normalized();
  t.translation.addMove(release_t, a.follow_through_s, a.follow_through_m * follow_dir);
  path.turnTo(follow_q, 0.75 * a.follow_through_s);
  const double release_end = release_t + std::max(0.1, shock_T);
  addPhase(t, "release", release_t, release_end);
  const double follow_end = std::max(release_end, release_t + a.follow_through_s);
  addPhase(t, "follow-through", release_end, follow_end);
  cursor = follow_end;

  const double end = options.duration_s.value_or(cursor + a.end_rest_s);
  if (end > cursor) {
    addPhase(t, "rest", cursor, end);
    t.holds.push_back({cursor, end, path.endAttitude()});
  }
  t.natural_duration_s = std::max(end, cursor);
  t.orientation = withTremor([path](double time) { return path.at(time); },
                             makeAngularTremor(rng, a.tremor_deg, 6.0, 10.0));
  addTranslationalTremor(t.translation, rng, a.tremor_acc_mps2, 6.0, 10.0);
  return t;
}

}  // namespace geste::sim
