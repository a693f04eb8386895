#include "core/analysis/spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "core/common/math_types.h"

namespace geste::analysis {

bool WelchOptions::isValid(std::string* why) const {
  if (segment_samples < 2) {
    if (why) *why = "the Welch segment must hold at least 2 samples";
    return false;
  }
  if (overlap_samples && *overlap_samples >= segment_samples) {
    if (why) *why = "the Welch overlap must be shorter than the segment";
    return false;
  }
  return true;
}

Result<PowerSpectrum> welchPsd(std::span<const double> x, double fs, const WelchOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("welch: " + why);
  if (!std::isfinite(fs) || fs <= 0.0) return Error::input("welch: the rate must be > 0 Hz");
  const std::size_t n = x.size();
  if (n < 2) return Error::input("welch: fewer than 2 samples");
  for (double v : x) {
    if (!std::isfinite(v)) return Error::input("welch: the signal holds a non-finite value");
  }
  const std::size_t nperseg = std::min(options.segment_samples, n);
  const std::size_t noverlap = options.overlap_samples.value_or(nperseg / 2);
  if (noverlap >= nperseg) {
    return Error::usage("welch: the overlap must be shorter than the segment (" +
                        std::to_string(nperseg) + " samples for this signal)");
  }
  const std::size_t step = nperseg - noverlap;
  const std::size_t segments = (n - noverlap) / step;

  std::vector<double> window(nperseg);
  double window_power = 0.0;
  for (std::size_t i = 0; i < nperseg; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) /
                                     static_cast<double>(nperseg));
    window_power += window[i] * window[i];
  }
  const double scale = 1.0 / (fs * window_power);
  const std::size_t bins = nperseg / 2 + 1;

  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> segment(nperseg);
  std::vector<std::complex<double>> spectrum;
  PowerSpectrum out;
  out.psd.assign(bins, 0.0);
  for (std::size_t s = 0; s < segments; ++s) {
    const double* start = x.data() + s * step;
    double mean = 0.0;
    if (options.detrend_constant) {
      for (std::size_t i = 0; i < nperseg; ++i) mean += start[i];
      mean /= static_cast<double>(nperseg);
    }
    for (std::size_t i = 0; i < nperseg; ++i) segment[i] = window[i] * (start[i] - mean);
    fft.fwd(spectrum, segment);
    for (std::size_t k = 0; k < bins; ++k) out.psd[k] += std::norm(spectrum[k]) * scale;
  }
  // One-sided: every bin but DC (and Nyquist, which has no mirror, for an even length) twice.
  const std::size_t last_doubled = nperseg % 2 == 0 ? bins - 1 : bins;
  for (std::size_t k = 0; k < bins; ++k) {
    out.psd[k] /= static_cast<double>(segments);
    if (k >= 1 && k < last_doubled) out.psd[k] *= 2.0;
  }
  out.frequency_hz.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    out.frequency_hz[k] = static_cast<double>(k) * fs / static_cast<double>(nperseg);
  }
  out.segment_samples = nperseg;
  out.segments = segments;
  return out;
}

std::vector<double> autocorrelation(std::span<const double> x, std::size_t max_lag) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  max_lag = std::min(max_lag, n - 1);
  std::vector<double> r(max_lag + 1, 0.0);
  const auto [lowest, highest] = std::minmax_element(x.begin(), x.end());
  if (*lowest == *highest) {  // constant (tested exactly: its mean may be an ulp off the value)
    r[0] = 1.0;
    return r;
  }
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::size_t length = 1;
  while (length < 2 * n) length <<= 1;
  // Complex transforms both ways: a power-of-two complex FFT is exact enough and avoids the
  // real-input inverse, whose half-spectrum convention differs between FFT backends.
  std::vector<std::complex<double>> padded(length, 0.0), spectrum, back;
  for (std::size_t i = 0; i < n; ++i) padded[i] = x[i] - mean;
  Eigen::FFT<double> fft;
  fft.fwd(spectrum, padded);
  std::vector<std::complex<double>>().swap(padded);  // two buffers at a time, not three
  for (auto& c : spectrum) c = std::norm(c);
  fft.inv(back, spectrum);
  const double zero_lag = back[0].real();
  for (std::size_t k = 0; k <= max_lag; ++k) r[k] = back[k].real() / zero_lag;
  return r;
}

double parabolicPeakOffset(double y_before, double y_peak, double y_after) {
  const double curvature = y_before - 2.0 * y_peak + y_after;
  if (!(curvature < 0.0)) return 0.0;
  const double offset = 0.5 * (y_before - y_after) / curvature;
  return std::clamp(offset, -0.5, 0.5);
}

}  // namespace geste::analysis
