#pragma once
// The scenario builders behind buildTrajectory (internal to the sim module): one function
// per scenario, each in its own scenario_<name>.cpp, and the helpers they share.

#include <vector>

#include "core/sim/rng.h"
#include "core/sim/trajectory.h"

namespace geste::sim {

Trajectory buildCalibrationTumble(const ScenarioOptions& options, Rng& rng);
Trajectory buildStaticPoses(const ScenarioOptions& options);
Trajectory buildDisturbed(const ScenarioOptions& options, const Vec3& field_reference_earth,
                          Rng& rng);
Trajectory buildDynamic(const ScenarioOptions& options, int free_axis, Rng& rng);
Trajectory buildArchery(const ScenarioOptions& options, Rng& rng);
Trajectory buildArcheryBow(const ScenarioOptions& options, Rng& rng);
Trajectory buildHolds(const ScenarioOptions& options, Rng& rng);
Trajectory buildCyclic(const ScenarioOptions& options);
Trajectory buildLifting(const ScenarioOptions& options);
Trajectory buildShaker(const ScenarioOptions& options);

Quat quatFromPose(const Pose& pose);

// Physiological tremor: per axis, two sines of random frequency in [f_lo, f_hi] and random
// phase whose amplitudes add up to at most `amplitude`. Angular tremor is a body-frame
// factor Rx·Ry·Rz appended to the orientation; translational tremor is added to the path.
std::vector<AxisAngleRate> tremorFactors(const std::vector<AxisFactor>& tremor, double t_s);
std::vector<AxisFactor> makeAngularTremor(Rng& rng, double amplitude_deg, double f_lo_hz,
                                          double f_hi_hz);
void addTranslationalTremor(TranslationPath& path, Rng& rng, double amplitude_mps2,
                            double f_lo_hz, double f_hi_hz);

// An orientation function: `base` followed by the angular tremor (if any).
std::function<Attitude(double)> withTremor(std::function<Attitude(double)> base,
                                           std::vector<AxisFactor> tremor);

// A window of the given peak ratio in a random direction (drawn from rng) that is far enough
// from the reference field (|cos| ≤ 0.7) to change the dip angle, not only the norm.
DisturbanceWindow makeDisturbanceWindow(double start_s, double end_s, double ramp_s,
                                        double peak_ratio, const Vec3& field_reference_earth,
                                        Rng& rng);

// Holds at `poses` joined by turns; fills holds and phases ("hold-N", "turn-N").
KeyframePath layoutPoses(Trajectory& trajectory, const std::vector<Pose>& poses, double hold_s,
                         double turn_s);

}  // namespace geste::sim
