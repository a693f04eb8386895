// archery: the medallion on the drawing wrist (docs/method.md §8, report §VI). Rest, raise to the set
// position, draw (the main pull, then a creep at draw_end_speed_mps: the coach wants the last
// centimetres smooth at 1-2 mm/s), anchor (the creep stops, tiny tremor only), release (a
// short minimum-jerk jolt backwards: its acceleration lobe lasts release_shock_s and peaks at
// release_peak_acc_mps2), follow-through, rest. draw_jerks > 0 makes the creep stick and
// slip (the draw that is not smooth, which the coach wants to hear about before the release).
// archery-bow: the same shot seen by a second medallion on the bow, on its own clock.

#include <algorithm>
#include <cmath>

#include "core/sim/scenario_builders.h"

namespace geste::sim {
namespace {

// The shot's instants, shared by the wrist and the bow so both sessions show the same shot.
struct ShotTimeline {
  double rest_end, raise_end, set_end, pull_end, anchor, release, release_end, follow_end, end;
  double shock_T;  // the release jolt: acceleration lobe + deceleration lobe [s]
  double stop_s;   // the creep's stop at the start of the anchor [s]
};

ShotTimeline timeline(const ScenarioOptions& options, double shift_s) {
  const ArcheryScenario& a = options.archery;
  ShotTimeline s{};
  s.rest_end = shift_s + a.rest_s;
  s.raise_end = s.rest_end + a.raise_s;
  s.set_end = s.raise_end + a.set_s;
  s.pull_end = s.set_end + a.draw_s;
  s.anchor = s.pull_end + a.creep_s;
  s.release = s.anchor + a.anchor_s;
  s.shock_T = 2.0 * a.release_shock_s;
  s.stop_s = std::min(0.5, 0.5 * a.anchor_s);
  s.release_end = s.release + std::max(0.1, s.shock_T);
  s.follow_end = std::max(s.release_end, s.release + a.follow_through_s);
  s.end = options.duration_s.value_or(s.follow_end + a.end_rest_s);
  return s;
}

void addShotPhases(Trajectory& t, const ShotTimeline& s, double start_s) {
  addPhase(t, "rest", start_s, s.rest_end);
  addPhase(t, "raise", s.rest_end, s.raise_end);
  addPhase(t, "set", s.raise_end, s.set_end);
  addPhase(t, "draw", s.set_end, s.anchor);
  addPhase(t, "anchor", s.anchor, s.release);
  addPhase(t, "release", s.release, s.release_end);
  addPhase(t, "follow-through", s.release_end, s.follow_end);
  if (s.end > s.follow_end) addPhase(t, "rest", s.follow_end, s.end);
  t.natural_duration_s = std::max(s.end, s.follow_end);
}

ShotTruth shotTruth(const ArcheryScenario& a, const ShotTimeline& s) {
  ShotTruth shot;
  shot.raise_start_s = s.rest_end;
  shot.draw_start_s = s.set_end;
  shot.pull_end_s = s.pull_end;
  shot.anchor_s = s.anchor;
  shot.release_s = s.release;
  shot.follow_through_end_s = s.follow_end;
  shot.draw_jerks = a.draw_jerks;
  shot.smooth_draw = a.draw_jerks == 0 || a.draw_jerk_m == 0.0;
  shot.last_jerk_end_s = s.pull_end;
  return shot;
}

}  // namespace

Trajectory buildArchery(const ScenarioOptions& options, Rng& rng) {
  const ArcheryScenario& a = options.archery;
  Trajectory t;
  const ShotTimeline s = timeline(options, 0.0);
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
  t.holds.push_back({0.0, s.rest_end, rest_q});
  path.holdUntil(s.rest_end);

  t.translation.addMove(s.rest_end, a.raise_s, 0.3 * ahead + 0.5 * up);
  path.turnTo(set_q, a.raise_s);
  path.holdUntil(s.set_end);

  // The creep is a velocity ramp 0 → v_end under the main pull, kept through the creep and
  // ramped back to 0 at the start of the anchor; the main pull covers what is left of the
  // draw length.
  const double v_end = a.draw_end_speed_mps;
  const double main_m = a.draw_length_m - v_end * (0.5 * a.draw_s + a.creep_s + 0.5 * s.stop_s);
  t.translation.addMove(s.set_end, a.draw_s, -main_m * ahead);
  t.translation.addVelocityRamp(s.set_end, a.draw_s, -v_end * ahead);
  path.turnTo(draw_end_q, a.draw_s);
  ShotTruth shot = shotTruth(a, s);
  // Stick-slip: the string drags the hand forward and the archer pulls it back, evenly
  // spaced over the creep.
  for (int j = 0; j < a.draw_jerks && a.draw_jerk_m > 0.0; ++j) {
    const double centre = s.pull_end + (j + 0.5) * a.creep_s / a.draw_jerks;
    const double t0 = centre - 0.5 * a.draw_jerk_s;
    t.translation.addMove(t0, 0.5 * a.draw_jerk_s, a.draw_jerk_m * ahead);
    t.translation.addMove(centre, 0.5 * a.draw_jerk_s, -a.draw_jerk_m * ahead);
    shot.last_jerk_end_s = centre + 0.5 * a.draw_jerk_s;
  }

  t.translation.addVelocityRamp(s.anchor, s.stop_s, v_end * ahead);
  path.holdUntil(s.release);

  const double shock_m = a.release_peak_acc_mps2 * s.shock_T * s.shock_T / kMinJerkPeakAccel;
  t.translation.addMove(s.release, s.shock_T, -shock_m * ahead);
  const Vec3 follow_dir = (-0.9 * ahead - 0.3 * up).normalized();
  t.translation.addMove(s.release, a.follow_through_s, a.follow_through_m * follow_dir);
  path.turnTo(follow_q, 0.75 * a.follow_through_s);

  addShotPhases(t, s, 0.0);
  if (s.end > s.follow_end) t.holds.push_back({s.follow_end, s.end, path.endAttitude()});
  t.shots.push_back(shot);
  t.orientation = withTremor([path](double time) { return path.at(time); },
                             makeAngularTremor(rng, a.tremor_deg, 6.0, 10.0));
  addTranslationalTremor(t.translation, rng, a.tremor_acc_mps2, 6.0, 10.0);
  return t;
}

// The bow's riser: raised with the bow arm, still while the string is drawn (the bow arm
// pushes a few millimetres forward), a forward jump at the release (the limbs unload) and the
// bow tipping forward in the sling during the follow-through.
Trajectory buildArcheryBow(const ScenarioOptions& options, Rng& rng) {
  const ArcheryScenario& a = options.archery;
  Trajectory t;
  const double lead = a.bow_clock_lead_s;
  const ShotTimeline s = timeline(options, lead);
  const double az = a.target_azimuth_deg;
  const double az_rad = az * kRadPerDeg;
  const Vec3 ahead(std::cos(az_rad), std::sin(az_rad), 0.0);
  const Vec3 up = Vec3::UnitZ();

  const Quat rest_q = quatFromPose({0.0, 55.0, az});     // bow held low, tip forward
  const Quat set_q = quatFromPose({0.0, 0.0, az});       // vertical, at the target
  const Quat follow_q = quatFromPose({0.0, 35.0, az + 4.0});  // tipped forward in the sling

  KeyframePath path(rest_q);
  t.holds.push_back({0.0, s.rest_end, rest_q});
  path.holdUntil(s.rest_end);
  t.translation.addMove(s.rest_end, a.raise_s, 0.4 * ahead + 0.55 * up);
  path.turnTo(set_q, a.raise_s);
  path.holdUntil(s.set_end);
  t.translation.addMove(s.set_end, a.draw_s, 0.005 * ahead);  // the bow arm extends
  path.holdUntil(s.release);
  const double shock_T = 2.0 * a.release_shock_s;
  const double shock_m = a.bow_release_peak_acc_mps2 * shock_T * shock_T / kMinJerkPeakAccel;
  t.translation.addMove(s.release, shock_T, shock_m * ahead);
  t.translation.addMove(s.release, a.follow_through_s, 0.08 * (ahead - 0.5 * up).normalized());
  path.turnTo(follow_q, 0.75 * a.follow_through_s);

  addShotPhases(t, s, 0.0);
  if (s.end > s.follow_end) t.holds.push_back({s.follow_end, s.end, path.endAttitude()});
  ShotTruth shot = shotTruth(a, s);
  shot.last_jerk_end_s = s.pull_end;  // the bow does not feel the hand's jerks
  t.shots.push_back(shot);
  t.clock_lead_s = lead;
  t.orientation = withTremor([path](double time) { return path.at(time); },
                             makeAngularTremor(rng, a.bow_tremor_deg, 6.0, 10.0));
  addTranslationalTremor(t.translation, rng, a.bow_tremor_acc_mps2, 6.0, 10.0);
  return t;
}

}  // namespace geste::sim
