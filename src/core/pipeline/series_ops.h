#pragma once
// Operations on whole curves that the pipeline applies between its steps: angle unwrapping
// and wrapping, gap filling, and the Butterworth low-pass of several curves at once. Public so
// the workbench can apply the same to a curve it holds (and the tests can reach them).

#include <optional>
#include <span>
#include <string>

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

// Replaces the NaNs by linear interpolation between the nearest finite neighbours; before the
// first and after the last finite value, by that value. `circular`: the values are angles in
// degrees and the interpolation takes the short way round (179° to −179° through 180°), the
// result wrapped to (−180, 180]. Returns how many values were filled; 0 finite values → all
// stay NaN and the count is the size.
std::size_t fillGaps(std::span<double> values, bool circular);

// Butterworth low-pass of `channels` (each the same length, in place) at `rate_hz`:
// zero-phase forward-backward (dsp::filtfiltChannels: scipy's sosfiltfilt) or causal, primed
// on each channel's first sample so a constant signal passes unchanged. Errors name `what`
// ("--lowpass: ..."): a cut-off at or above Nyquist, a series too short for the filter's pad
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

// "butterworth lowpass order 5, 2 Hz, zero-phase" (the same words as dsp::describeFilter).
std::string describeLowpass(double cutoff_hz, int order, bool zero_phase);

}  // namespace geste::pipeline
