#pragma once
// The live quantities a feedback rule can watch, computed sample by sample from the
// calibrated readings by a causal front end (LiveFrontEnd): everything here depends only on
// the samples already seen, so the same rules give the same decisions live (block by block)
// and offline (the whole session at once).
//
// Earth-frame quantities need an attitude, and without a gyroscope the attitude is only
// known while the sensor is still: the front end takes it (TRIAD of the still window's mean
// gravity and field) at every still sample, from a window 0.15 s old, and keeps the last one
// while the sensor moves —
// right for a guided bar or a hand that does not turn much during a draw, wrong for a sensor
// that turns while it moves (docs/feedback.md). Before the first still period those
// quantities are NaN, and a rule on them stays off.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/attitude/references.h"
#include "core/attitude/static_attitude.h"
#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/dsp/sos_filter.h"

namespace geste::feedback {

enum class QuantityId : std::uint8_t {
  kAccX, kAccY, kAccZ,            // calibrated specific force, sensor frame [m/s²]
  kAccNorm,                       // |A| [m/s²]
  kAccDeviation,                  // | |A| − g | [m/s²]: a shock, a jolt, a landing
  kAccEarthX, kAccEarthY, kAccEarthZ,  // motion acceleration, NWU, gravity removed [m/s²]
  kJerk,                          // |dA/dt| of the low-passed acceleration [m/s³]
  kRoll, kPitch, kYaw,            // Z-Y-X attitude of the low-passed G and H [deg]
  kStill,                         // 1 still, 0 moving
  kStillDuration,                 // how long the sensor has been still (0 when moving) [s]
  kVelEarthX, kVelEarthY, kVelEarthZ,  // ∫ earth acceleration, reset to 0 when still [m/s]
  kPhase,                         // the live protocol's phase code (LivePhase)
  kDrawJerkRms,                   // archery: jerk RMS of the end of the last draw [m/s³]
  kRepCount,                      // lifting: concentric phases completed
  kRepMeanVelocity,               // lifting: mean velocity of the last concentric phase [m/s]
  kRepVelocityLoss,               // lifting: (best − last) / best mean velocity [%]
  kChannel,                       // a raw channel of the input, by name (volts or units)
};
inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(QuantityId::kChannel);

// "acc_x_mps2", "acc_norm_mps2", ..., "phase", "channel" (docs/feedback.md lists them).
std::string_view quantityName(QuantityId id);
std::optional<QuantityId> quantityFromName(std::string_view name);
const std::vector<std::string_view>& quantityNames();  // every name but "channel"

// What kPhase means for each live protocol.
enum class LiveProtocol : std::uint8_t { kNone, kArchery, kLifting };
std::string_view liveProtocolName(LiveProtocol p);  // "none" | "archery" | "lifting"
std::optional<LiveProtocol> liveProtocolFromName(std::string_view name);

// Archery: rest 0, raise 1, set 2, draw 3, anchor 4, release 5, follow-through 6.
// Lifting: rest 0, concentric 1, eccentric 2. kNone: always 0.
std::optional<int> phaseCode(LiveProtocol p, std::string_view name);
std::string_view phaseName(LiveProtocol p, int code);  // "" for an unknown code

// The front end's parameters (the rule set's "front_end" object).
struct FrontEndOptions {
  LiveProtocol protocol = LiveProtocol::kNone;
  double still_window_s = 0.25;           // trailing window of the still test [s]
  double still_acc_threshold_mps2 = 0.08;  // std of the acceleration vector [m/s²]
  double still_field_threshold = 0.006;   // std of the field vector [field unit]
  bool still_uses_field = true;           // false: the accelerometer alone (near metal)
  // Still also needs the angle between the window's mean A and mean H within this of the
  // references' dip: a steady acceleration (the peak of a smooth pull) has no variance but
  // tilts A away from H; off when still_uses_field is false [deg].
  double still_dip_tolerance_deg = 3.0;
  // ... and |mean A| within this of g: a steady acceleration along gravity (the middle of a
  // lift) keeps A's direction but not its length [m/s²].
  double still_gravity_tolerance_mps2 = 0.3;
  double jerk_lowpass_hz = 20.0;          // causal Butterworth before d/dt [Hz]
  int lowpass_order = 2;                  // order of the causal low-passes, 1..4
  double angle_lowpass_hz = 5.0;          // causal low-pass of G and H for the angles [Hz]
  // Archery phases: the release shock, a still that counts (anchor, set), the window of the
  // end of the draw that is judged and how long the release phase lasts.
  double release_threshold_mps2 = 20.0;   // [m/s²]
  double still_confirm_s = 0.3;           // [s]
  double smoothness_window_s = 1.0;       // [s]
  double release_phase_s = 0.1;           // [s]
  // Lifting phases: the speed along the guide (earth vertical) that starts a phase, and the
  // peak speed a concentric phase needs to count as a rep.
  double phase_speed_mps = 0.05;          // [m/s]
  double rep_min_peak_mps = 0.15;         // [m/s]

  bool isValid(std::string* why) const;
};

// What the front end needs to know about the stream, fixed for its whole life.
struct StreamSetup {
  double sample_rate_hz = 200.0;  // nominal rate [Hz]: the filters and windows are sized by it
  attitude::AttitudeReferences references = attitude::AttitudeReferences::reportDefaults();
  std::vector<std::string> channel_names;  // the raw channels a block carries, in order
  bool isValid(std::string* why) const;
};

// The quantities of one sample (kChannel values are looked up by the rule's channel index).
struct QuantityValues {
  std::array<double, kQuantityCount> values{};
  double operator[](QuantityId id) const { return values[static_cast<std::size_t>(id)]; }
  double& operator[](QuantityId id) { return values[static_cast<std::size_t>(id)]; }
};

// The causal front end. State (filters, windows, attitude, phase machine) is its own; a copy
// continues exactly where the original was.
class LiveFrontEnd {
 public:
  static Result<LiveFrontEnd> create(const FrontEndOptions& options, const StreamSetup& setup);

  // One sample: time [s], calibrated readings (sensor frame).
  void step(double time_s, const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit);
  const QuantityValues& values() const { return values_; }
  const FrontEndOptions& options() const { return options_; }
  void reset();

 private:
  LiveFrontEnd() = default;
  void stepStill(const Vec3& acc, const Vec3& field);
  void stepArcheryPhase(double time_s);
  void stepLiftingPhase();

  FrontEndOptions options_;
  StreamSetup setup_;
  std::optional<attitude::StaticSolver> solver_;
  double gravity_mps2_ = 9.81;
  double reference_dip_deg_ = 26.0;
  QuantityValues values_;

  // Causal low-passes, one per axis: the jerk's (acc) and the angles' (acc, field).
  std::array<dsp::SosFilter, 3> jerk_lp_, angle_acc_lp_, angle_field_lp_;
  bool filters_primed_ = false;
  Vec3 last_filtered_acc_ = Vec3::Zero();
  double last_time_s_ = 0.0;
  std::size_t samples_ = 0;

  // Still test: ring buffers of the trailing window and their running sums.
  std::size_t window_ = 1;
  std::vector<Vec3> acc_ring_, field_ring_;
  std::size_t ring_pos_ = 0, ring_fill_ = 0;
  Vec3 acc_sum_ = Vec3::Zero(), acc_sq_ = Vec3::Zero();
  Vec3 field_sum_ = Vec3::Zero(), field_sq_ = Vec3::Zero();
  bool still_ = false;
  double still_since_s_ = 0.0;
  std::size_t still_since_sample_ = 0;

  // Earth frame. The reference comes from the still window of reference_lag_ samples ago:
  // the last still windows before a motion is noticed already hold its first tenth of a
  // second, which would bias |G0| by a few hundredths of m/s² (3 cm/s of drift per second).
  struct Reference {
    Mat3 sensor_to_earth;
    double gravity_mps2;
  };
  std::vector<Reference> reference_ring_;
  std::size_t reference_pos_ = 0, reference_fill_ = 0;
  bool have_attitude_ = false;
  Mat3 sensor_to_earth_ = Mat3::Identity();
  double reference_gravity_mps2_ = 0.0;
  Vec3 last_acc_earth_ = Vec3::Zero();
  Vec3 velocity_ = Vec3::Zero();

  // Archery: jerk² history for the end of the draw; phase timers.
  std::vector<double> jerk2_ring_;
  std::size_t jerk2_pos_ = 0;
  int phase_ = 0;
  double phase_since_s_ = 0.0;

  // Lifting: the current concentric phase's sums, the best mean velocity so far.
  double conc_sum_v_ = 0.0, conc_peak_v_ = 0.0;
  std::size_t conc_count_ = 0;
  double best_rep_velocity_ = 0.0;
};

}  // namespace geste::feedback
