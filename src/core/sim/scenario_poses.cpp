// static: held poses at known attitudes; disturbed: the same with metal nearby.

#include <algorithm>

#include "core/sim/scenario_builders.h"

namespace geste::sim {

Trajectory buildStaticPoses(const ScenarioOptions& options) {
  const StaticScenario& s = options.static_poses;
  Trajectory t;
  KeyframePath path = layoutPoses(t, s.poses, s.hold_s, s.transition_s);
  // The tremor has its own stream seeded from the scenario seed so that switching it on does
  // not change anything else.
  Rng tremor_rng(options.seed ^ 0x5157A71Cull, RngStream::kScenario);
  t.orientation = withTremor([path](double time) { return path.at(time); },
                             makeAngularTremor(tremor_rng, s.tremor_deg, 8.0, 12.0));
  return t;
}

std::size_t disturbedHoldsNeeded(std::size_t windows) {
  if (windows == 0) return 1;
  const std::size_t i = windows - 1;
  // Window i: even i inside hold 2 + 3(i/2); odd i across the turn after hold 3 + 3((i-1)/2)
  // (1-based), i.e. the pattern "in a hold, across a turn, in a hold" of the default.
  return i % 2 == 0 ? 2 + 3 * (i / 2) : 4 + 3 * ((i - 1) / 2);
}

Trajectory buildDisturbed(const ScenarioOptions& options, const Vec3& field_reference_earth,
                          Rng& rng) {
  const DisturbedScenario& s = options.disturbed;
  Trajectory t;
  KeyframePath path = layoutPoses(t, s.poses, s.hold_s, s.move_s);
  t.orientation = [path](double time) { return path.at(time); };
  const double margin = std::min(1.0, 0.2 * s.hold_s);
  for (std::size_t i = 0; i < s.peak_ratios.size(); ++i) {
    double start = 0.0;
    double end = 0.0;
    if (i % 2 == 0) {
      const HoldTruth& h = t.holds[1 + 3 * (i / 2)];
      start = h.start_s + margin;
      end = h.end_s - margin;
    } else {
      const std::size_t k = 2 + 3 * ((i - 1) / 2);
      start = t.holds[k].end_s - 2.0 * margin;
      end = t.holds[k + 1].start_s + 2.0 * margin;
    }
    t.disturbances.push_back(makeDisturbanceWindow(start, end, s.ramp_s, s.peak_ratios[i],
                                                   field_reference_earth, rng));
  }
  return t;
}

}  // namespace geste::sim
