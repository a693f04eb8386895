// holds: a gymnast's held positions (rings: hang, L-sit, support, inverted hang, ...) of
// various lengths, joined by quick moves, with the body's tremor while holding — the holds
// protocol's minimum-hold rule needs some shorter than 2 s. cyclic: a start signal, a
// reaction time, then strokes back and forth whose period changes linearly (a rower or a
// cyclist settling into a rhythm).

#include <algorithm>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

Trajectory buildHolds(const ScenarioOptions& options, Rng& rng) {
  const HoldsScenario& h = options.holds;
  Trajectory t;
  KeyframePath path(quatFromPose(h.poses.front()));
  double cursor = 0.0;
  for (std::size_t i = 0; i < h.poses.size(); ++i) {
    const std::string n = std::to_string(i + 1);
    t.holds.push_back({cursor, cursor + h.hold_s[i], path.endAttitude()});
    addPhase(t, "hold-" + n, cursor, cursor + h.hold_s[i]);
    cursor += h.hold_s[i];
    path.holdUntil(cursor);
    if (i + 1 < h.poses.size()) {
      path.turnTo(quatFromPose(h.poses[i + 1]), h.move_s);
      addPhase(t, "move-" + n, cursor, cursor + h.move_s);
      cursor += h.move_s;
    }
  }
  t.natural_duration_s = cursor;
  t.orientation = withTremor([path](double time) { return path.at(time); },
                             makeAngularTremor(rng, h.tremor_deg, 8.0, 12.0));
  addTranslationalTremor(t.translation, rng, h.tremor_acc_mps2, 8.0, 12.0);
  return t;
}

Trajectory buildCyclic(const ScenarioOptions& options) {
  const CyclicScenario& c = options.cyclic;
  Trajectory t;
  CyclicTruth truth;
  truth.start_marker_s = c.start_marker_s;
  truth.movement_onset_s = c.start_marker_s + c.reaction_s;
  truth.reaction_time_s = c.reaction_s;
  addPhase(t, "still", 0.0, truth.movement_onset_s);
  t.holds.push_back({0.0, truth.movement_onset_s, Quat::Identity()});
  const Vec3 axis = Vec3::UnitX();
  double cursor = truth.movement_onset_s;
  for (int k = 0; k < c.cycles; ++k) {
    const double w = c.cycles > 1 ? static_cast<double>(k) / (c.cycles - 1) : 0.0;
    const double period = c.first_period_s + w * (c.last_period_s - c.first_period_s);
    const double drive = c.drive_fraction * period;
    t.translation.addMove(cursor, drive, c.stroke_m * axis);
    t.translation.addMove(cursor + drive, period - drive, -c.stroke_m * axis);
    addPhase(t, "cycle-" + std::to_string(k + 1), cursor, cursor + period);
    truth.cycles.push_back({cursor, period});
    cursor += period;
  }
  const double end = options.duration_s.value_or(cursor + c.end_rest_s);
  if (end > cursor) {
    addPhase(t, "still", cursor, end);
    t.holds.push_back({cursor, end, Quat::Identity()});
  }
  t.natural_duration_s = std::max(end, cursor);
  t.orientation = [](double) { return Attitude{}; };
  t.cyclic = truth;
  return t;
}

}  // namespace geste::sim
