// lifting: guided bar reps (docs/method.md §8, weight training): vertical translation only at a fixed
// attitude, minimum-jerk up and down, still pauses. shaker: a vibration table, for the
// bandwidth and noise tests.

#include <algorithm>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

Trajectory buildLifting(const ScenarioOptions& options) {
  const LiftingScenario& l = options.lifting;
  Trajectory t;
  const Quat q = quatFromPose(l.bar_attitude);
  t.mass_kg = l.mass_kg;
  double cursor = 0.0;
  addPhase(t, "still", 0.0, l.still_s);
  t.holds.push_back({0.0, l.still_s, q});
  cursor = l.still_s;
  for (int r = 0; r < l.reps; ++r) {
    const std::string n = std::to_string(r + 1);
    RepTruth rep;
    const double slowdown =
        l.reps > 1 ? 1.0 - 0.01 * l.velocity_loss_pct * r / (l.reps - 1.0) : 1.0;
    const double up_s = l.up_s / slowdown;
    rep.up_start_s = cursor;
    rep.up_end_s = cursor + up_s;
    rep.down_start_s = rep.up_end_s;
    rep.down_end_s = rep.down_start_s + l.down_s;
    rep.peak_up_velocity_mps = l.lift_m * 1.875 / up_s;  // s'(1/2) = 30/16
    rep.mean_concentric_power_W = l.mass_kg * options.gravity_mps2 * l.lift_m / up_s;
    t.translation.addMove(rep.up_start_s, up_s, Vec3(0, 0, l.lift_m));
    t.translation.addMove(rep.down_start_s, l.down_s, Vec3(0, 0, -l.lift_m));
    addPhase(t, "up-" + n, rep.up_start_s, rep.up_end_s);
    addPhase(t, "down-" + n, rep.down_start_s, rep.down_end_s);
    cursor = rep.down_end_s;
    t.reps.push_back(rep);
    if (r + 1 < l.reps) {
      addPhase(t, "pause-" + n, cursor, cursor + l.pause_s);
      t.holds.push_back({cursor, cursor + l.pause_s, q});
      cursor += l.pause_s;
    }
  }
  const double end = options.duration_s.value_or(cursor + l.pause_s);
  if (end > cursor) {
    addPhase(t, "still", cursor, end);
    t.holds.push_back({cursor, end, q});
  }
  t.natural_duration_s = std::max(end, cursor);
  t.orientation = [q](double) { return Attitude{q, Vec3::Zero()}; };
  return t;
}

Trajectory buildShaker(const ScenarioOptions& options) {
  const ShakerScenario& s = options.shaker;
  Trajectory t;
  t.translation.addAccelOscillation(Vec3::Unit(s.axis) * s.amplitude_mps2, s.frequency_hz, 0.0);
  const double end = options.duration_s.value_or(s.duration_s);
  addPhase(t, "shake", 0.0, end);
  t.natural_duration_s = end;
  t.orientation = [](double) { return Attitude{}; };
  return t;
}

}  // namespace geste::sim
