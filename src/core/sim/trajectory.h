#pragma once
// A scenario's ground truth as functions of time: orientation (with angular velocity),
// translation (with velocity and acceleration), magnetic disturbance and labelled phases,
// plus what the scenario knows about itself (holds, free axis, mass, reps). It can be
// evaluated at any time, so tests can integrate or differentiate it on a grid of their own.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sim/disturbance.h"
#include "core/sim/orientation.h"
#include "core/sim/profiles.h"
#include "core/sim/scenario_options.h"

namespace geste::sim {

struct Phase {
  std::string label;  // "still", "push-1", "draw", ... (scenario-specific, docs/simulator.md)
  double start_s = 0.0;
  double end_s = 0.0;
};

// A still interval at a known attitude (static, disturbed, dynamic's first interval, ...).
struct HoldTruth {
  double start_s = 0.0;
  double end_s = 0.0;
  Quat q_sensor_to_earth = Quat::Identity();
};

struct RepTruth {
  double up_start_s = 0.0, up_end_s = 0.0;
  double down_start_s = 0.0, down_end_s = 0.0;
  double peak_up_velocity_mps = 0.0;
  double mean_concentric_power_W = 0.0;  // m·g·h / T_up (kinetic energy is 0 at both ends)
};

// One archery shot's instants, in the session's own clock [s]. The creep at the end of the
// draw is at constant speed (no acceleration), so what a sensor sees end is the pull's:
// pull_end_s; anchor_s is when the creep stops (the phase "anchor" starts).
struct ShotTruth {
  double raise_start_s = 0.0;
  double draw_start_s = 0.0;
  double pull_end_s = 0.0;
  double anchor_s = 0.0;
  double release_s = 0.0;
  double follow_through_end_s = 0.0;
  bool smooth_draw = true;       // no stick-slip jerk in the draw
  int draw_jerks = 0;
  double last_jerk_end_s = 0.0;  // end of the last jerk (pull_end_s when none)
};

// Cyclic: the start signal, the first motion, every cycle.
struct CycleTruth {
  double start_s = 0.0;     // start of the forward stroke [s]
  double duration_s = 0.0;  // to the next cycle's start [s]
};
struct CyclicTruth {
  double start_marker_s = 0.0;
  double movement_onset_s = 0.0;
  double reaction_time_s = 0.0;
  std::vector<CycleTruth> cycles;
};

struct MotionState {
  Attitude attitude;
  TranslationState translation;   // earth frame, motion only (gravity excluded)
  DisturbanceState disturbance;   // earth frame
  int phase_id = -1;              // index into Trajectory::phases, −1 outside every phase
};

struct Trajectory {
  std::function<Attitude(double t_s)> orientation;
  TranslationPath translation;
  std::vector<DisturbanceWindow> disturbances;
  std::vector<Phase> phases;         // in time order, not overlapping
  double natural_duration_s = 0.0;   // the scenario's own length [s]

  std::vector<HoldTruth> holds;
  std::optional<int> free_axis;      // dynamic scenarios: 0 x, 1 y, 2 z (sensor frame)
  std::optional<Quat> initial_attitude;  // dynamic: C0
  std::optional<double> mass_kg;     // lifting
  std::vector<RepTruth> reps;        // lifting
  std::vector<ShotTruth> shots;      // archery, archery-bow
  std::optional<double> clock_lead_s;  // archery-bow: bow time − wrist time
  std::optional<CyclicTruth> cyclic;   // cyclic

  MotionState at(double t_s) const;
  int phaseAt(double t_s) const;
};

// Builds the scenario's trajectory (not its voltages). `field_reference_earth` is the
// undisturbed normalised field, used to size the disturbance windows.
Result<Trajectory> buildTrajectory(const ScenarioOptions& options,
                                   const Vec3& field_reference_earth);

// Adds a phase [start, end) (helper for the scenario builders).
void addPhase(Trajectory& trajectory, std::string label, double start_s, double end_s);

}  // namespace geste::sim
