#include "core/sim/trajectory.h"

#include <algorithm>

#include "core/sim/rng.h"
#include "core/sim/scenario_builders.h"

namespace geste::sim {

MotionState Trajectory::at(double t_s) const {
  MotionState s;
  if (orientation) s.attitude = orientation(t_s);
  s.translation = translation.at(t_s);
  s.disturbance = evaluateDisturbances(disturbances, t_s);
  s.phase_id = phaseAt(t_s);
  return s;
}

int Trajectory::phaseAt(double t_s) const {
  auto it = std::upper_bound(phases.begin(), phases.end(), t_s,
                             [](double t, const Phase& p) { return t < p.start_s; });
  if (it == phases.begin()) return -1;
  --it;
  // The last phase also owns its end instant (the session's last sample).
  const bool last = (it + 1) == phases.end();
  if (t_s < it->end_s || (last && t_s <= it->end_s)) {
    return static_cast<int>(it - phases.begin());
  }
  return -1;
}

void addPhase(Trajectory& trajectory, std::string label, double start_s, double end_s) {
  trajectory.phases.push_back({std::move(label), start_s, end_s});
}

Result<Trajectory> buildTrajectory(const ScenarioOptions& options,
                                   const Vec3& field_reference_earth) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  Rng rng(options.seed, RngStream::kScenario);
  Trajectory t;
  switch (options.scenario) {
    case Scenario::kCalibration: t = buildCalibrationTumble(options, rng); break;
    case Scenario::kStatic: t = buildStaticPoses(options); break;
    case Scenario::kDynamicX: t = buildDynamic(options, 0, rng); break;
    case Scenario::kDynamicY: t = buildDynamic(options, 1, rng); break;
    case Scenario::kDynamicZ: t = buildDynamic(options, 2, rng); break;
    case Scenario::kArchery: t = buildArchery(options, rng); break;
    case Scenario::kLifting: t = buildLifting(options); break;
    case Scenario::kDisturbed:
      t = buildDisturbed(options, field_reference_earth, rng);
      break;
    case Scenario::kShaker: t = buildShaker(options); break;
    case Scenario::kArcheryBow: t = buildArcheryBow(options, rng); break;
    case Scenario::kHolds: t = buildHolds(options, rng); break;
    case Scenario::kCyclic: t = buildCyclic(options); break;
  }
  // Extra windows are drawn after the scenario's own draws, so adding one does not move the
  // scenario's trajectory.
  for (const ExtraDisturbance& e : options.extra_disturbances) {
    t.disturbances.push_back(
        makeDisturbanceWindow(e.start_s, e.end_s, e.ramp_s, e.peak_ratio, field_reference_earth,
                              rng));
  }
  return t;
}

}  // namespace geste::sim
