#pragma once
// Butterworth filtering of a whole session: what `geste filter` and the workbench's filter
// action do. The time base is untouched; the channels are filtered together (zero-phase by
// default, as the report's figures; causal on request, to see what a live display would show).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"
#include "core/model/session.h"

namespace geste::dsp {

struct SessionFilterOptions {
  FilterType type = FilterType::kLowPass;
  int order = 5;            // Butterworth order, 1..10 (docs/cli.md's default 5)
  double cutoff_hz = 2.0;   // low-pass / high-pass cut-off [Hz] (the report's 2 Hz)
  double low_hz = 0.0;      // band-pass / band-stop edges [Hz]
  double high_hz = 0.0;
  // true: zero-phase forward-backward (filtfilt, squared magnitude, no delay). false: causal,
  // started at the steady state of the first sample (sosfilt_zi · x[0]) so a signal sitting at
  // 2.5 V does not ring at the start, as a live filter primed on its first sample would.
  bool zero_phase = true;
  FiltfiltOptions filtfilt;          // padding of the zero-phase filter (scipy's defaults)
  std::vector<std::string> channels;  // channel names to filter; empty = every channel
  ProgressCallback progress;          // fraction done; false cancels (no partial session)

  // The Butterworth spec these options give at `sample_rate_hz`.
  ButterworthSpec spec(double sample_rate_hz) const;
};

// `session` with the chosen channels filtered, a ("filter", description) metadata entry
// added. Fails (ErrorKind::kInput, naming the file) when the session has no constant sample
// rate, when the spec is invalid at its rate (cut-off at or above Nyquist, ≤ 0, order outside
// 1..10), when a named channel does not exist, or when the session is too short for the
// zero-phase pad; ErrorKind::kCancelled when `progress` says stop.
Result<Session> filterSession(const Session& session, const SessionFilterOptions& options);

// "butterworth lowpass order 5, 2 Hz, zero-phase" — for metadata and messages.
std::string describeFilter(const SessionFilterOptions& options);

// A band "LO,HI" in Hz, as `geste filter --bandpass 1,20` writes it: two finite positive
// numbers with LO < HI (spaces around them allowed). ErrorKind::kUsage otherwise, saying what
// was expected and what was found.
Result<std::pair<double, double>> parseBandHz(std::string_view text);

}  // namespace geste::dsp
