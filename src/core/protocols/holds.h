#pragma once
// Holds (gymnastics: rings, beam, floor strength elements): the static periods of a session
// with their duration and the attitude held, and the minimum-hold rule — a strength element
// counts when it is held at least min_hold_s (2 s in the FIG code of points).
// A hold is a still period (analysis::detectStaticPeriods: neither translating nor turning,
// tremor allowed); its attitude is TRIAD of the period's mean gravity and field; its
// steadiness is the standard deviation of the acceleration vector over it (the tremor).

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/protocols/protocol_session.h"

namespace geste::protocols {

struct HoldsOptions {
  double min_hold_s = 2.0;  // the rule: a hold counts from this long [s]
  // Place each edge where the move really starts (or ends): a still detector sees a smooth
  // move only once it has turned a fraction of a degree, ≈ 40 ms after it began (both edges:
  // a hold looks 80 ms too long). The angle θ away from the hold's mean gravity and field
  // is followed from where it leaves the hold's noise (its mean + 4σ) up to 8 times that; a
  // limb starting from rest with a continuous acceleration turns as c·(t − t0)³, so ∛θ is a
  // line in t whose zero, by least squares, is t0. Kept only within 0.15 s of the first
  // crossing and at most 0.12 s inside the detected period (never outside it). (Timing θ at three levels and extrapolating
  // the geometric progression, free of the exponent, was tried: its spread was ±0.1 s.)
  bool refine_edges = true;
  bool isValid(std::string* why) const;
};

struct Hold {
  int number = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  double duration_s = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;  // NaN when the pair gives none
  bool meets_minimum = false;   // duration_s ≥ min_hold_s
  double steadiness_mps2 = 0.0;  // std of the acceleration vector over the hold [m/s²]
};

struct HoldsResult {
  std::vector<Hold> holds;
  double min_hold_s = 0.0;
  int counted = 0;             // holds meeting the minimum
  double total_hold_s = 0.0;   // sum of all hold durations [s]
  double longest_hold_s = 0.0;
  std::vector<std::string> warnings;
};

Result<HoldsResult> analyzeHolds(const ProtocolSession& session, const HoldsOptions& options = {});

}  // namespace geste::protocols
