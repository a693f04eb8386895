#pragma once
// The medallion simulator (docs/simulator.md): a scenario's trajectory → specific force and
// field in the sensor frame → ratiometric voltages through the device's Eq. 3 / linear model
// → 200 Hz analog bandwidth (oversampled internally) → supply, rails, noise → 16-bit ADC.
// Returns the Session of voltages a reader would give, plus the ground truth.
//
// Reproducible bit for bit for the same options on the same platform (rng.h says why the
// random transforms are our own).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/result.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"
#include "core/sim/device.h"
#include "core/sim/scenario_options.h"
#include "core/sim/trajectory.h"

namespace geste::sim {

// The truth at one output sample (time t = n / rate).
struct TruthSample {
  double time_s = 0.0;
  Quat q_sensor_to_earth = Quat::Identity();
  Vec3 euler_deg = Vec3::Zero();              // roll, pitch, yaw (Z-Y-X), (−180, 180]
  Vec3 omega_sensor_radps = Vec3::Zero();     // angular velocity, sensor frame
  Vec3 acc_earth_mps2 = Vec3::Zero();         // motion only (gravity removed), NWU
  Vec3 vel_earth_mps = Vec3::Zero();
  Vec3 pos_earth_m = Vec3::Zero();
  Vec3 specific_force_sensor_mps2 = Vec3::Zero();  // Cᵀ (a + Gt): what the accelerometer feels
  Vec3 field_sensor = Vec3::Zero();           // Cᵀ (Ht + ΔH), normalised units
  Vec3 disturbance_earth = Vec3::Zero();      // ΔH, NWU
  bool disturbed = false;                     // inside a disturbance window
  int phase_id = -1;                          // index into Truth::phases
};

struct Truth {
  Scenario scenario = Scenario::kStatic;
  std::uint64_t seed = 0;
  std::uint64_t device_seed = 0;
  double rate_hz = 0.0;
  double internal_rate_hz = 0.0;   // where the bandwidth filter runs
  std::size_t samples = 0;
  double duration_s = 0.0;         // samples / rate
  double gravity_mps2 = 0.0;
  double inclination_deg = 0.0;
  FieldPolarity polarity = FieldPolarity::kMinusB;
  Vec3 field_reference_earth = Vec3::Zero();  // Ht, normalised, with the medallion polarity
  DeviceTruth device;
  ChainOptions chain;
  std::vector<Phase> phases;
  std::vector<HoldTruth> holds;
  std::vector<DisturbanceWindow> disturbances;
  std::optional<int> free_axis;
  std::optional<Quat> initial_attitude;
  std::optional<double> mass_kg;
  std::vector<RepTruth> reps;
  std::vector<ShotTruth> shots;
  std::optional<double> clock_lead_s;
  std::optional<CyclicTruth> cyclic;
  std::vector<TruthSample> series;  // empty when ScenarioOptions::record_truth_samples is off
};

struct SimulatedSession {
  Session session;  // ax ay az hx hy hz vcc [V], uniform time base, format "simulated"
  Truth truth;
  std::shared_ptr<const Trajectory> trajectory;  // evaluate the truth at any time
  ScenarioOptions options;                       // what made it (progress callback cleared)
};

// Runs the simulator. Errors: kUsage for invalid options (the message says which),
// kCancelled when the progress callback asks to stop.
Result<SimulatedSession> simulate(const ScenarioOptions& options);

// The true specific force and field seen in the sensor frame for a motion state.
Vec3 specificForceSensor(const MotionState& state, double gravity_mps2);
Vec3 fieldSensor(const MotionState& state, const Vec3& field_reference_earth);

}  // namespace geste::sim
