#pragma once
// Archery (the report's first field study): the medallion on the drawing wrist, optionally a
// second one on the bow. Per shot: the phases raise, set, draw, anchor (holding), release
// (the shock) and follow-through, and the smoothness of the last part of the draw — the coach
// wants the last centimetres drawn slowly and evenly (1–2 mm/s), without stick-slip jerks.
//
// Definitions (docs/protocols.md has the reasons for every threshold):
// - release: the first sample whose | |A| − |G0| | exceeds release_threshold_mps2 (≈ 2 g:
//   nothing in a draw comes near it, a release jolt is 3–10 g), moved back to the last sample
//   within 50 ms before it where the deviation was still below release_onset_mps2; samples
//   within min_shot_interval_s of a release belong to the same shot.
// - anchor: the start of the still period in which the hand waits for the release (the last
//   one starting before it and lasting until at most max_anchor_gap_s before it). A creep at
//   constant speed has no acceleration, so what the sensor sees as the anchor is the end of
//   the last accelerated motion of the draw; holding_s = release − anchor.
// - draw start: the end of the still period before the anchor that a motion of at least
//   min_phase_motion_s follows (the set position); raise start: the same before the set
//   (arms down); follow-through: from
//   the release to the start of the next still period.
// - smoothness: the RMS of the jerk (the time derivative of the acceleration vector, low-
//   passed at jerk_lowpass_hz zero-phase) over the last smoothness_window_s of the draw, in
//   m/s³: the lower, the smoother; acc_rms is the RMS of the acceleration's deviation from
//   its mean over the same window. A draw is smooth when jerk_rms ≤ max_smooth_jerk_rms_mps3.

#include <optional>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/protocols/protocol_session.h"

namespace geste::protocols {

struct ArcheryOptions {
  double release_threshold_mps2 = 20.0;   // | |A| − |G0| | that marks a release [m/s²]
  double release_onset_mps2 = 2.0;        // the release starts where it was still below [m/s²]
  double min_shot_interval_s = 3.0;       // two releases closer than this are one shot [s]
  double max_anchor_gap_s = 0.3;          // the holding's still period ends this close to the
                                          // release at most [s]
  // The raise and the draw are motions of at least this long; a still period before a
  // shorter motion (a stick-slip jerk, a fidget) is inside the phase, not its start [s].
  double min_phase_motion_s = 0.8;
  double smoothness_window_s = 1.0;       // the last part of the draw that is judged [s]
  double jerk_lowpass_hz = 20.0;          // low-pass of the acceleration before d/dt [Hz]
  double max_smooth_jerk_rms_mps3 = 15.0;  // smooth draws stay below [m/s³]

  bool isValid(std::string* why) const;
};

struct ArcheryShot {
  int number = 0;
  double raise_start_s = 0.0;      // NaN when the session starts raised
  double draw_start_s = 0.0;       // end of the set position's still period
  double anchor_s = 0.0;           // start of the holding
  double release_s = 0.0;
  double holding_s = 0.0;          // release − anchor
  double draw_s = 0.0;             // anchor − draw start
  double follow_through_end_s = 0.0;  // NaN when the session ends before the next still
  double follow_through_s = 0.0;
  double release_peak_mps2 = 0.0;  // largest | |A| − |G0| | of the shock
  double smoothness = 0.0;         // = jerk_rms_mps3 (the contract's key)
  double jerk_rms_mps3 = 0.0;
  double acc_rms_mps2 = 0.0;
  bool smooth = true;
  // With a bow sensor (analyzeArcheryPair): the RMS of the hand − bow differential
  // acceleration (earth frame) over the judged window and over the holding [m/s²]; NaN
  // without it.
  double differential_draw_rms_mps2 = 0.0;
  double differential_holding_rms_mps2 = 0.0;
};

struct ArcheryResult {
  std::vector<ArcheryShot> shots;
  double gravity_mps2 = 0.0;     // |G0| used for the release test [m/s²]
  // Curves for plots, one per sample: | |A| − |G0| | [m/s²] and |jerk| [m/s³].
  std::vector<double> acc_deviation_mps2, jerk_mps3;
  std::vector<std::string> warnings;
};

Result<ArcheryResult> analyzeArchery(const ProtocolSession& wrist,
                                     const ArcheryOptions& options = {});

// Two sensors: the drawing wrist and the bow, each on its own clock.
struct ArcheryPairResult {
  ArcheryResult wrist;            // the shots, with the differential columns filled
  ArcheryResult bow;              // the bow's own releases
  // bow time − wrist time for the same instant, from the release shocks [s] (the mean over
  // the shots matched; cross-correlation of | |A| − |G0| | refined between samples).
  double clock_offset_s = 0.0;
  std::vector<double> offset_per_shot_s;
  // The differential acceleration hand − bow in the earth frame (each sensor's attitude from
  // its holding's still period), on the wrist's samples; NaN outside the bow's recording.
  std::vector<Vec3> differential_earth_mps2;
  std::vector<std::string> warnings;
};

// Errors: no release in either session, or no shot in both within 1 s of each other once the
// clocks are aligned.
Result<ArcheryPairResult> analyzeArcheryPair(const ProtocolSession& wrist,
                                             const ProtocolSession& bow,
                                             const ArcheryOptions& options = {});

}  // namespace geste::protocols
