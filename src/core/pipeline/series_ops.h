#pragma once
// Operations on whole curves that the pipeline applies between its steps: angle unwrapping
// and wrapping, gap filling, and the Butterworth low-pass of several curves at once. Public so
// the workbench can apply the same to a curve it holds (and the tests can reach them).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/pipeline/processing_options.h"

namespace geste::pipeline {

// numpy.unwrap(x, period=360) in place: each step larger than 180° in magnitude is brought
// back by a multiple of 360° (a step of exactly ±180° is kept, as numpy keeps it). NaNs
// must have been filled first.
void unwrapDeg(std::span<double> angles_deg);
// Every value to (−180, 180] (attitude::wrapDeg180).
void wrapDeg(std::span<double> angles_deg);

// unwrapDeg one value at a time, for series that arrive in pieces (the live pipeline): the
// values it returns are unwrapDeg's over the whole series, bit for bit (unwrapDeg is a loop
// over it). Its state is the running correction and the previous original value.
class AngleUnwrapper {
 public:
  double next(double angle_deg);
  void reset() { started_ = false; }

 private:
  bool started_ = false;
  double correction_deg_ = 0.0;
  double previous_deg_ = 0.0;  // the original (not unwrapped) previous value
};

// wrapDeg of one value.
double wrapDegValue(double angle_deg);

// Replaces the NaNs by linear interpolation between the nearest finite neighbours; before the
// first and after the last finite value, by that value. `circular`: the values are angles in
// degrees and the interpolation takes the short way round (179° to −179° through 180°), the
// result wrapped to (−180, 180]. Returns how many values were filled; 0 finite values → all
// stay NaN and the count is the size.
std::size_t fillGaps(std::span<double> values, bool circular);

// Butterworth low-pass of `channels` (each the same length, in place) at `rate_hz`:
// zero-phase forward-backward (dsp::filtfiltChannels: scipy's sosfiltfilt) or causal, primed
// on each channel's first sample so a constant signal passes unchanged. Errors name `what`
// ("{lowpass_hz}: ...", option_text.h): a cut-off at or above Nyquist, a series too short for the filter's pad
// (in dsp::describeLowpassFit's words: how many samples it needs, which order would fit).
Status lowpassChannels(std::span<const std::span<double>> channels, double rate_hz,
                       double cutoff_hz, int order, bool zero_phase, std::string_view what,
                       const ProgressCallback& progress = {});

// A warning when a zero-phase low-pass runs on a session too short to be clear of its start-up
// transients anywhere (dsp::LowpassFit::settles() false, its words, prefixed with `what`);
// nullopt when it is, for a causal filter, and when the filter cannot run at all (that is an
// error of lowpassChannels).
std::optional<std::string> lowpassTransientWarning(std::size_t samples, double rate_hz,
                                                   double cutoff_hz, int order, bool zero_phase,
                                                   std::string_view what);

// The end of a series next to a gap (static_process.cpp's reliable stretches): `length`
// samples continuing `x` past its start (at_start) or its end, the odd reflection of x about
// the end point of a least-squares line through its first or last `fit_window` samples:
// e_k = 2·x̂ − x[k] (start) or 2·x̂ − x[n − 1 − k] (end), k = 1..length, written in time order
// (the start's e_length first). Value and slope run on across the end as with scipy's odd pad,
// but about a fitted point rather than the last sample, so that one sample's noise does not
// become the level of the whole extension. `length` < x.size(); fit_window in 1..x.size()
// (1: x̂ is the end sample itself, scipy's odd extension).
std::vector<double> oddExtensionAboutFit(std::span<const double> x, std::size_t length,
                                         std::size_t fit_window, bool at_start);

// "butterworth lowpass order 5, 2 Hz, zero-phase" (the same words as dsp::describeFilter).
std::string describeLowpass(double cutoff_hz, int order, bool zero_phase);

}  // namespace geste::pipeline
