#pragma once
// Whether a zero-phase Butterworth low-pass fits a series of a given length and rate, and what
// would: the workbench asks it before offering a filter ("this session is too short for a
// 5th-order 0.1 Hz low-pass; the lowest cut-off that fits is 0.31 Hz"), the pipeline to say so
// in plain words when a run cannot filter.
//
// Two limits, of different kinds:
//  - hard, the filter cannot run: the cut-off must be below Nyquist, and the series must be
//    longer than the pad, the samples the odd extension adds at each end (scipy's sosfiltfilt
//    rule, filtfilt.h: 3·(2·sections + 1 − 1 for an odd order) = 18 at order 5). The pad
//    depends on the order only, so the way out is a lower order or a longer series.
//  - soft, the filter runs but barely filters: each end of a zero-phase filtered series
//    carries a start-up transient that lasts about as long as one pass's step response takes
//    to settle (docs/dsp.md). When the series is shorter than two of them, no sample is free of
//    both, and the output is mostly the extension's guess. That time grows as 1 / cut-off, so
//    here the way out is a higher cut-off (min_cutoff_hz) or a longer series.
// Rejected as the soft limit: the impulse response's length to a tolerance, which is longer
// than the step's settling time for the same tolerance and would refuse useful filters; and
// the pad itself, which is 18 samples whatever the cut-off.

#include <cstddef>
#include <string>

#include "core/common/result.h"

namespace geste::dsp {

// The step response of one pass is "settled" once it stays within this of its final value.
inline constexpr double kSettleTolerance = 0.01;

struct LowpassFit {
  std::size_t samples = 0;
  double rate_hz = 0.0;
  double cutoff_hz = 0.0;  // the filter asked about [Hz]
  int order = 0;

  double duration_s = 0.0;   // (samples − 1) / rate: first to last sample [s]
  double nyquist_hz = 0.0;   // rate / 2; the cut-off must be below it [Hz]
  std::size_t pad_samples = 0;  // the extension at each end at this order [samples]
  // The highest order (1..10) whose pad the series is longer than; 0 when even order 1's is not.
  int max_order = 0;
  // One pass's step response enters ±kSettleTolerance of 1 for good after this [s] (at the
  // asked cut-off; 0 when the cut-off is not below Nyquist).
  double settle_s = 0.0;
  // The lowest cut-off at this order whose 2·settle_s is within duration_s [Hz]; 0 when none
  // is below Nyquist (a series of a few samples).
  double min_cutoff_hz = 0.0;

  bool belowNyquist() const { return cutoff_hz < nyquist_hz; }
  bool padFits() const { return samples > pad_samples; }
  // The filter can run (the hard limits).
  bool runs() const { return belowNyquist() && padFits(); }
  // It runs and some samples are clear of both ends' transients (the soft limit).
  bool settles() const { return runs() && 2.0 * settle_s <= duration_s; }
};

// Errors (kUsage): a rate or cut-off that is not finite and > 0, an order outside 1..10.
Result<LowpassFit> fitLowpass(std::size_t samples, double rate_hz, double cutoff_hz,
                              int order);

// What does not fit and what would, in plain words for the user of either door (no option is
// named: "a lower order", "a higher cut-off"); "" when the filter settles. `what` names the
// series: "the session", "a stretch".
std::string describeLowpassFit(const LowpassFit& fit, std::string_view what = "the session");

// The one-pass step response's settling time of the Butterworth low-pass of this order and
// cut-off at this rate [s] (the cut-off below Nyquist; checked by the caller).
double lowpassSettleSeconds(double rate_hz, double cutoff_hz, int order);

}  // namespace geste::dsp
