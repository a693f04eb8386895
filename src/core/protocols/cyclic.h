#pragma once
// Cyclic sports (rowing, cycling, running, swimming strokes — the report's conclusion):
// the cadence, the duration of every cycle and the cadence over time, and the reaction time
// to a start signal. The motion is the part of the session between the first still period's
// end and the last one's start (or the whole session); its cadence comes from
// analysis::analyzeCadence (Welch, autocorrelation, band-passed crossings) on the principal
// axis of the acceleration. The reaction time is the onset (analysis::detectOnset: 3σ of the
// 0.5 s before the signal, held 20 ms) of |A − Ā|, Ā the mean acceleration vector over the
// baseline — a vector deviation, because a horizontal start changes |A| only to second order.

#include <optional>
#include <string>
#include <vector>

#include "core/analysis/cadence.h"
#include "core/analysis/onset.h"
#include "core/common/result.h"
#include "core/protocols/protocol_session.h"

namespace geste::protocols {

struct CyclicOptions {
  analysis::CadenceOptions cadence;
  analysis::CadenceSignal signal = analysis::CadenceSignal::kPrincipalAxis;
  std::optional<double> start_marker_s;  // the start signal [s, session time]
  analysis::OnsetOptions onset;
  bool isValid(std::string* why) const;
};

struct Cycle {
  int number = 0;
  double start_s = 0.0;      // session time [s]
  double duration_s = 0.0;
  double cadence_hz = 0.0;   // 1 / duration
};

struct Reaction {
  double marker_s = 0.0;
  std::optional<double> onset_s;          // nullopt: no motion found after the signal
  std::optional<double> reaction_time_s;
  double baseline_sigma_mps2 = 0.0;
};

struct CyclicResult {
  double cadence_hz = 0.0;             // 1 / mean counted cycle
  double dominant_frequency_hz = 0.0;  // Welch's peak
  double mean_cycle_s = 0.0;
  double std_cycle_s = 0.0;
  std::size_t rejected_cycles = 0;
  std::vector<Cycle> cycles;           // counted cycles, in order
  double motion_start_s = 0.0;         // the analysed stretch [s]
  double motion_end_s = 0.0;
  std::optional<Reaction> reaction;    // with a start marker
  std::vector<std::string> warnings;
};

// Errors: invalid options; no repeating cycle (analysis::analyzeCadence's error, which says
// why); a marker outside the session.
Result<CyclicResult> analyzeCyclic(const ProtocolSession& session,
                                   const CyclicOptions& options = {});

}  // namespace geste::protocols
