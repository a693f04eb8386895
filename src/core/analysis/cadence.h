#pragma once
// Cadence of a cyclic motion (rowing, running, repetitions at a bar): its dominant frequency,
// its cycle period and the duration of every cycle.
//
// Three views of the same signal, because each alone fails somewhere:
// - Welch's spectrum: the strongest component in [min_frequency_hz, max_frequency_hz], refined
//   by a parabola through the peak's bins. Robust to noise, but its resolution is fs / nperseg
//   and for a non-sinusoidal cycle (a lift and a pause) the strongest line may be a harmonic.
// - The autocorrelation: the lag of its highest peak in the same band is the cycle period,
//   fundamental included (parabolic refinement between lags).
// - Cycles one by one: the signal band-passed around the fundamental (zero-phase Butterworth,
//   order 2, band_octaves each side: f/4 .. 4f by default), then rising crossings of zero
//   with hysteresis (the signal must go below −h before a crossing counts, h = hysteresis ×
//   the band-passed amplitude √2·RMS), interpolated linearly between samples. Cycle i runs
//   from crossing i to i + 1.
// The cadence is 1 / the mean counted cycle; the Welch peak is reported as the dominant
// frequency. Per-cycle durations are exact to the noise on a steady rhythm; when consecutive
// cycles differ abruptly (±10 %), the band-pass blends them and a duration can be off by
// ≈ 2 % of the period (measured: 19 ms for 0.9–1.1 s strokes).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste::analysis {

// Which scalar of a 3-axis series carries the cycle.
enum class CadenceSignal {
  kPrincipalAxis,  // the projection on the direction of largest variance (any axis of motion)
  kNorm,           // |a| (doubles the frequency of a motion across gravity: |g + a| ≈ g + a²/2g)
  kX,
  kY,
  kZ,
};
std::string_view cadenceSignalName(CadenceSignal signal);  // "principal-axis", "norm", "x", ...
Result<CadenceSignal> parseCadenceSignal(std::string_view name);

// The scalar series `signal` picks from `series` (mean not removed).
std::vector<double> cadenceSignal(std::span<const Vec3> series, CadenceSignal signal);

struct CadenceOptions {
  double min_frequency_hz = 0.1;   // slowest cadence searched [Hz]
  double max_frequency_hz = 10.0;  // fastest [Hz] (cut to 0.45 · the rate)
  // Welch segment length [s]; cut to the signal. At least 4 of the slowest cycles' worth
  // resolves it; the default suits cadences from 0.2 Hz.
  double welch_segment_s = 20.0;
  double hysteresis = 0.3;         // fraction of the band-passed amplitude (see above) [-]
  // Half-width of the band-pass around the cadence f [octaves]: f / 2^b .. f · 2^b. Narrow
  // rejects more noise but blends neighbouring cycles of different lengths (its impulse
  // response is longer), shifting their crossings.
  double band_octaves = 2.0;
  // Cycles longer or shorter than this factor of the period are not counted as cycles (a
  // pause, a stumble); 0 keeps them all [-].
  double max_cycle_deviation = 0.5;

  bool isValid(std::string* why) const;
};

struct CadenceResult {
  double dominant_frequency_hz = 0.0;  // Welch's peak in the band [Hz]
  // The cadence [Hz]: 1 / mean_cycle_s when a cycle was counted, else 1 / the
  // autocorrelation's period. (The mean of the cycles is the finer estimate: one
  // autocorrelation peak is blurred by the noise of its neighbours and by the estimator's
  // 1 − k/n taper, which pulls it towards shorter lags by ~1/(n ω²) samples.)
  double cycle_frequency_hz = 0.0;
  double autocorrelation_period_s = 0.0;  // the lag of the autocorrelation's peak [s]
  double autocorrelation_peak = 0.0;   // r at that lag, in (−1, 1]: how periodic [-]
  std::vector<double> cycle_starts_s;  // rising crossings, seconds from the first sample
  std::vector<double> cycle_durations_s;  // durations of the counted cycles [s]
  std::size_t rejected_cycles = 0;     // intervals left out by max_cycle_deviation
  double mean_cycle_s = 0.0;           // over cycle_durations_s (0 when none) [s]
  double std_cycle_s = 0.0;            // sample standard deviation (0 with < 2 cycles) [s]
  std::size_t welch_segment_samples = 0;
};

// `x` sampled uniformly at sample_rate_hz. Periods are searched up to half the signal's length
// (a cycle must show twice). Errors: invalid options, a rate that is not > 0, a signal too
// short for two of the fastest cycles or not finite, a constant signal, no spectral peak in the band, no autocorrelation peak (nothing repeats).
Result<CadenceResult> analyzeCadence(std::span<const double> x, double sample_rate_hz,
                                     const CadenceOptions& options = {});

}  // namespace geste::analysis
