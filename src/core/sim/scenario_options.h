#pragma once
// What to simulate: one options struct per scenario (every field with its unit and default;
// docs/simulator.md explains each), the measurement chain and the device, gathered in
// ScenarioOptions. Defaults reproduce the report's setup: 200 Hz, g = 9.81 m/s², inclination
// 64° (Paris), medallion polarity (−B), 5 V supply, the report's noise figures.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/progress.h"
#include "core/sim/device.h"
#include "core/sim/disturbance.h"

namespace geste::sim {

enum class Scenario {
  kCalibration,  // slow hand tumble over the sphere with tremor
  kStatic,       // held poses at known attitudes
  kDynamicX,     // one free rotation axis (sensor x), pushed around
  kDynamicY,     // ... sensor y
  kDynamicZ,     // ... sensor z, flat on a table
  kArchery,      // drawing wrist: raise, draw, anchor, release shock, follow-through
  kLifting,      // guided bar reps, vertical only, known mass
  kDisturbed,    // holds and slow moves with metal nearby (field norm up to 2×)
  kShaker,       // vibration table: a sinusoidal acceleration along one axis
  kArcheryBow,   // the archery shot seen by a second medallion on the bow (its own clock)
  kHolds,        // gymnastics: held positions of various lengths joined by quick moves
  kCyclic,       // a start signal, a reaction time, then strokes at a changing cadence
};

std::string_view scenarioName(Scenario scenario);  // "calibration", "dynamic-z", ...
std::optional<Scenario> scenarioFromName(std::string_view name);
const std::vector<std::string_view>& scenarioNames();  // in the order of the enum

// The measurement chain, stage by stage; each stage can be switched off (tests need the
// noise-free, unquantized, full-bandwidth variants).
struct ChainOptions {
  double vcc_nominal_V = 5.0;        // supply from the card [V]
  bool bandwidth = true;             // sensor bandwidth (2nd-order Butterworth low-pass)
  double bandwidth_hz = 200.0;       // its −3 dB frequency [Hz]
  double internal_min_rate_hz = 4000.0;  // oversampled internal rate, at least this [Hz]
  bool clip_to_supply = true;        // sensor outputs saturate at 0 and Vcc
  bool noise = true;                 // white Gaussian noise on the logged channels
  double accel_noise_V = 0.7e-3;     // σ, accelerometer channels [V]
  double field_noise_V = 1.0e-3;     // σ, magnetometer channels [V]
  double vcc_noise_V = 0.2e-3;       // σ of the supply, per sample [V]
  bool quantize = true;              // ADC: round to the nearest code, clip at the range
  double adc_range_V = 10.0;         // input range ± [V] (NI USB-6259)
  int adc_bits = 16;                 // resolution [bits]

  double lsbV() const;               // 2 · range / 2^bits [V]
  bool isValid(std::string* why) const;
};

// Euler Z-Y-X attitude of a pose [deg].
struct Pose {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
};

struct CalibrationScenario {
  double duration_s = 75.0;      // whole session when --duration is not given [s]
  double still_s = 2.0;          // hand-held still time at the start and at the end [s]
  int pauses = 6;                // brief pauses inside the tumble
  double pause_s = 1.0;          // length of each pause [s]
  double spiral_turns = 16.0;    // turns of the equal-area spiral from pole to pole (arms 2/16
                                 // apart in cos θ: 7.2° at the equator, so gravity and the
                                 // field pass within ~5° and ~7° of every ±axis, what the
                                 // extremum method needs for 1 % / 0.3 %; the hemisphere keeps
                                 // the spacing with fewer turns)
  double wander_deg = 1.5;       // amplitude of the random wander on the spiral angles [deg]
                                 // (6° opened gaps of up to 12° between the arms)
  bool hemisphere = false;       // never upside down: gravity stays in z_sensor ≥ 0
  double tremor_deg = 0.3;       // angular tremor per axis, 8-12 Hz [deg]
  double tremor_acc_mps2 = 0.03; // translational tremor per axis, 8-12 Hz [m/s²]
};

struct StaticScenario {
  std::vector<Pose> poses = {{0, 0, 0},      {0, 0, 120},    {45, 0, -60},  {0, 60, 30},
                             {-120, 20, 150}, {170, -30, -135}, {30, -75, 0}, {-60, 45, -170}};
  double hold_s = 5.0;        // each hold [s]
  double transition_s = 2.0;  // smooth turn between holds [s]
  double tremor_deg = 0.0;    // angular tremor during the whole session (0 = on a jig) [deg]
};

struct DynamicScenario {
  double still_s = 3.0;          // still at the start (the static interval) [s]
  int pushes = 8;                // pushes when --duration is not given
  double push_min_m = 0.3;       // push length range [m]
  double push_max_m = 0.6;
  double max_acc_mps2 = 2.5;     // peak acceleration of the strongest push [m/s²]
  double rest_min_s = 1.0;       // stop between pushes [s]
  double rest_max_s = 2.0;
  double turn_min_deg = 20.0;    // rotation about the free axis per push (after the first) [deg]
  double turn_max_deg = 90.0;
  double tilt_limit_deg = 80.0;  // x/y free: |θ| stays below this (z free: no limit) [deg]
  double elevation_max_deg = 30.0;  // x/y free: pushes may climb or dip this much [deg]
  double end_rest_s = 2.0;       // still at the end [s]
  // C0, the attitude during the still start; unset = per axis: z → flat (identity),
  // x → yaw 30° (x horizontal, 30° west of north), y → yaw −45° (y horizontal).
  std::optional<Pose> initial_attitude;
};

struct ArcheryScenario {
  double target_azimuth_deg = 0.0;  // shooting direction, NWU yaw (0 north, 90 west) [deg]
  double rest_s = 2.0;              // arms down, still [s]
  double raise_s = 2.5;             // raise to the set position [s]
  double set_s = 1.0;               // hold before the draw [s]
  double draw_length_m = 0.6;       // hand travel of the draw [m]
  double draw_s = 2.0;              // the main pull [s]
  double draw_end_speed_mps = 0.0015;  // creep at the end of the draw [m/s]
  double creep_s = 1.5;             // the slow end of the draw [s]
  double anchor_s = 3.0;            // hold at the anchor, tiny motion [s]
  double release_peak_acc_mps2 = 50.0;  // release shock peak (≈ 5 g) [m/s²]
  double release_shock_s = 0.02;    // length of its acceleration lobe [s]
  double follow_through_m = 0.12;   // hand travel after the release [m]
  double follow_through_s = 0.8;    // [s]
  double end_rest_s = 2.0;          // still after the follow-through [s]
  double tremor_acc_mps2 = 0.003;   // hand tremor per axis, 6-10 Hz [m/s²]
  double tremor_deg = 0.05;         // wrist angular tremor per axis [deg]
  // A draw that is not smooth: this many stick-slip jerks during the creep, each a slip of
  // draw_jerk_m towards the target and back over draw_jerk_s (0 = the smooth draw).
  int draw_jerks = 0;
  double draw_jerk_m = 0.004;       // [m]
  double draw_jerk_s = 0.08;        // [s]
  // archery-bow: the second medallion on the bow's riser. Its recording started this long
  // before the wrist's, so an instant at wrist time t is at bow time t + bow_clock_lead_s;
  // the release shock is what aligns the two [s].
  double bow_clock_lead_s = 0.37;
  double bow_release_peak_acc_mps2 = 30.0;  // the bow's forward jump at the release [m/s²]
  double bow_tremor_acc_mps2 = 0.01;        // bow arm sway per axis, 6-10 Hz [m/s²]
  double bow_tremor_deg = 0.1;              // [deg]
};

struct LiftingScenario {
  double mass_kg = 40.0;    // bar + plates [kg]
  int reps = 5;
  double lift_m = 0.5;      // bar travel [m]
  double up_s = 1.5;        // concentric phase [s]
  double down_s = 1.5;      // eccentric phase [s]
  double pause_s = 2.0;     // still between reps (bar racked or held) [s]
  double still_s = 3.0;     // still at the start [s]
  Pose bar_attitude{0.0, 0.0, 35.0};  // fixed attitude of the sensor on the bar
  // Fatigue across the set: the last rep's concentric velocity is this much below the
  // first's, linearly in between (the concentric phase lasts up_s / (1 − loss·k/(reps − 1))
  // for rep k from 0); 0 = identical reps [%].
  double velocity_loss_pct = 0.0;
};

struct HoldsScenario {
  // The positions held (a ring routine: hang, L-sit, support, inverted hang, ...) and how
  // long each is held; some are shorter than the 2 s a strength element needs [deg, s].
  std::vector<Pose> poses = {{0, 0, 0},   {0, 60, 0},   {0, 0, 90},  {180, 0, 90},
                             {0, -45, 90}, {90, 0, 90}, {0, 0, 0}};
  std::vector<double> hold_s = {3.0, 2.5, 1.5, 4.0, 2.2, 1.0, 3.0};
  double move_s = 0.8;             // quick moves between holds (minimum jerk) [s]
  double tremor_deg = 0.1;         // the body's angular tremor while holding, 8-12 Hz [deg]
  double tremor_acc_mps2 = 0.01;   // [m/s²]
};

// Strokes (rowing, pedalling, running arm swing) after a start signal. The sensor moves back
// and forth along the earth's north axis (stroke_m each way, minimum jerk), the periods going
// linearly from first_period_s to last_period_s.
struct CyclicScenario {
  double start_marker_s = 3.0;     // the start signal [s]; still before it
  double reaction_s = 0.25;        // first motion after the signal [s]
  int cycles = 20;
  double first_period_s = 1.2;     // [s]
  double last_period_s = 0.9;      // [s]
  double stroke_m = 0.4;           // [m]
  double drive_fraction = 0.45;    // share of a cycle spent on the forward stroke [-]
  double end_rest_s = 2.0;         // still after the last cycle [s]
};

struct DisturbedScenario {
  std::vector<Pose> poses = {{0, 0, 0}, {0, 0, 90}, {30, 20, 180}, {-20, 40, -90}, {0, -30, 45}};
  double hold_s = 6.0;    // [s]
  double move_s = 3.0;    // slow turn between holds [s]
  // Peak |H| / |H_ref| of the three windows: inside hold 2, across the turn from hold 3 to 4,
  // inside hold 5 (docs/simulator.md).
  std::vector<double> peak_ratios = {1.5, 2.0, 2.0};
  double ramp_s = 1.0;    // ramp in and out of each window [s]
};

struct ShakerScenario {
  int axis = 2;                 // sensor axis 0 x, 1 y, 2 z (the sensor is flat)
  double frequency_hz = 50.0;
  double amplitude_mps2 = 1.0;  // acceleration amplitude [m/s²]
  double duration_s = 2.0;      // [s]
};

// An extra disturbance window on any scenario; its direction is drawn from the scenario seed.
struct ExtraDisturbance {
  double start_s = 0.0;
  double end_s = 0.0;
  double peak_ratio = 2.0;
  double ramp_s = 1.0;
};

struct ScenarioOptions {
  Scenario scenario = Scenario::kStatic;
  std::uint64_t seed = 1;                   // trajectory layout and noise
  std::optional<std::uint64_t> device_seed;  // calibration truth; unset = seed
  double rate_hz = 200.0;                   // output sample rate [Hz]
  std::optional<double> duration_s;         // unset = the scenario's own length [s]
  double gravity_mps2 = kSeedGravity_mps2;  // |G| [m/s²]
  double inclination_deg = kSeedInclination_deg;  // magnetic dip [deg]
  ChainOptions chain;
  DeviceOptions device;
  CalibrationScenario calibration;
  StaticScenario static_poses;
  DynamicScenario dynamic;
  ArcheryScenario archery;
  LiftingScenario lifting;
  DisturbedScenario disturbed;
  ShakerScenario shaker;
  HoldsScenario holds;
  CyclicScenario cyclic;
  std::vector<ExtraDisturbance> extra_disturbances;
  bool record_truth_samples = true;  // keep the per-sample truth (memory: ~250 B per sample)
  ProgressCallback progress;         // fraction of samples made; false cancels

  std::uint64_t deviceSeed() const { return device_seed.value_or(seed); }
  bool isValid(std::string* why) const;
};

// Poses the disturbed scenario needs for `windows` windows (the placement rule of
// DisturbedScenario::peak_ratios: in hold 2, across turn 3→4, in hold 5, across 6→7, ...).
std::size_t disturbedHoldsNeeded(std::size_t windows);

// Most output samples a run may make (keeps a mistyped --duration from eating the memory).
inline constexpr double kMaxOutputSamples = 50e6;

}  // namespace geste::sim
