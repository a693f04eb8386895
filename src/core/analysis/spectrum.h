#pragma once
// Spectra for cadence: Welch's averaged periodogram and the autocorrelation, on Eigen's FFT
// module (kissfft backend, header-only: no FFTW licence question, already a dependency).
//
// welchPsd is scipy.signal.welch(x, fs, window='hann', nperseg, noverlap, detrend='constant',
// return_onesided=True, scaling='density', average='mean'): the periodic Hann window, segments
// starting every nperseg − noverlap samples (a tail shorter than a segment is left out, as
// scipy does), each segment's mean removed before windowing, |FFT|² scaled by 1 / (fs · Σw²),
// doubled except at 0 and at Nyquist (even nperseg). tests/data/analysis/welch.json holds
// scipy's answers.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace geste::analysis {

struct WelchOptions {
  std::size_t segment_samples = 256;          // nperseg; cut to the signal's length (as scipy)
  std::optional<std::size_t> overlap_samples;  // noverlap; nullopt = segment / 2 (50 %)
  bool detrend_constant = true;               // false: scipy's detrend=False

  bool isValid(std::string* why) const;  // segment >= 2, overlap < segment
};

struct PowerSpectrum {
  std::vector<double> frequency_hz;  // k · fs / nperseg, k = 0 .. nperseg/2
  std::vector<double> psd;           // one-sided density [unit² / Hz]
  std::size_t segment_samples = 0;   // nperseg actually used
  std::size_t segments = 0;          // averaged
};

// Errors: fewer than 2 samples, non-finite samples, fs not finite and > 0, invalid options.
Result<PowerSpectrum> welchPsd(std::span<const double> x, double sample_rate_hz,
                               const WelchOptions& options = {});

// Normalised autocorrelation of x about its mean, lags 0 .. max_lag:
// r[k] = Σ_i (x_i − m)(x_{i+k} − m) / Σ_i (x_i − m)² (the biased estimator: it tapers as
// 1 − k/n, which favours the fundamental over its multiples). Computed by FFT on a zero-padded
// power-of-two length ≥ 2n (no circular wrap). max_lag is cut to n − 1. A constant signal has
// no correlation structure: r = 1 at lag 0 and 0 elsewhere.
std::vector<double> autocorrelation(std::span<const double> x, std::size_t max_lag);

// The location of the maximum of the parabola through (i−1, y[i−1]), (i, y[i]), (i+1, y[i+1])
// as an offset in (−0.5, 0.5) samples from i (0 when the three points do not curve down).
double parabolicPeakOffset(double y_before, double y_peak, double y_after);

}  // namespace geste::analysis
