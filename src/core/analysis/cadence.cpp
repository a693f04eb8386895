#include "core/analysis/cadence.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/analysis/spectrum.h"
#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"

namespace geste::analysis {
namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Rising zero crossings of y with hysteresis h, in samples (fractional).
std::vector<double> risingCrossings(const std::vector<double>& y, double h) {
  std::vector<double> out;
  bool armed = false;          // the signal went below −h since the last counted crossing
  double crossing = -1.0;      // the latest rising zero crossing while armed
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < -h) {
      armed = true;
      crossing = -1.0;
    }
    if (!armed || i == 0) continue;
    if (y[i - 1] < 0.0 && y[i] >= 0.0) {
      crossing = static_cast<double>(i - 1) + y[i - 1] / (y[i - 1] - y[i]);
    }
    if (y[i] > h && crossing >= 0.0) {
      out.push_back(crossing);
      armed = false;
      crossing = -1.0;
    }
  }
  return out;
}

}  // namespace

std::string_view cadenceSignalName(CadenceSignal signal) {
  switch (signal) {
    case CadenceSignal::kPrincipalAxis: return "principal-axis";
    case CadenceSignal::kNorm: return "norm";
    case CadenceSignal::kX: return "x";
    case CadenceSignal::kY: return "y";
    case CadenceSignal::kZ: return "z";
  }
  return "principal-axis";
}

Result<CadenceSignal> parseCadenceSignal(std::string_view name) {
  for (CadenceSignal s : {CadenceSignal::kPrincipalAxis, CadenceSignal::kNorm, CadenceSignal::kX,
                          CadenceSignal::kY, CadenceSignal::kZ}) {
    if (name == cadenceSignalName(s)) return s;
  }
  return Error::usage("unknown cadence signal '" + std::string(name) +
                      "'; expected principal-axis, norm, x, y or z");
}

std::vector<double> cadenceSignal(std::span<const Vec3> series, CadenceSignal signal) {
  std::vector<double> out(series.size());
  switch (signal) {
    case CadenceSignal::kNorm:
      for (std::size_t i = 0; i < series.size(); ++i) out[i] = series[i].norm();
      return out;
    case CadenceSignal::kX:
    case CadenceSignal::kY:
    case CadenceSignal::kZ: {
      const int k = signal == CadenceSignal::kX ? 0 : signal == CadenceSignal::kY ? 1 : 2;
      for (std::size_t i = 0; i < series.size(); ++i) out[i] = series[i][k];
      return out;
    }
    case CadenceSignal::kPrincipalAxis: break;
  }
  if (series.empty()) return out;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : series) mean += v;
  mean /= static_cast<double>(series.size());
  Mat3 covariance = Mat3::Zero();
  for (const Vec3& v : series) covariance += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Vec3 axis = solver.eigenvectors().col(2);  // eigenvalues ascend: the largest is last
  // A deterministic sign: the axis's largest component positive.
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  if (axis[largest] < 0.0) axis = -axis;
  for (std::size_t i = 0; i < series.size(); ++i) out[i] = series[i].dot(axis);
  return out;
}

bool CadenceOptions::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!positiveFinite(min_frequency_hz) || !positiveFinite(max_frequency_hz) ||
      min_frequency_hz >= max_frequency_hz) {
    return fail("the cadence band needs 0 < min_frequency_hz < max_frequency_hz");
  }
  if (!positiveFinite(welch_segment_s)) return fail("welch_segment_s must be > 0 s");
  if (!positiveFinite(band_octaves) || band_octaves > 4.0) {
    return fail("band_octaves must be in (0, 4]");
  }
  if (!(hysteresis >= 0.0 && hysteresis < 1.0)) return fail("hysteresis must be in [0, 1)");
  if (!(max_cycle_deviation >= 0.0) || !std::isfinite(max_cycle_deviation)) {
    return fail("max_cycle_deviation must be a finite number >= 0 (0 keeps every cycle)");
  }
  return true;
}

Result<CadenceResult> analyzeCadence(std::span<const double> x, double fs,
                                     const CadenceOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage("cadence: " + why);
  if (!positiveFinite(fs)) return Error::input("cadence: the rate must be > 0 Hz");
  const double max_hz = std::min(options.max_frequency_hz, 0.45 * fs);
  if (max_hz <= options.min_frequency_hz) {
    return Error::input("cadence: the band is above this rate's Nyquist frequency");
  }
  const std::size_t n = x.size();
  const std::size_t min_lag = static_cast<std::size_t>(std::ceil(fs / max_hz));
  // A period must fit twice in the signal to show in the autocorrelation.
  const std::size_t max_lag = std::min(static_cast<std::size_t>(std::floor(fs / options.min_frequency_hz)),
                                       n / 2);
  if (max_lag < min_lag + 2) {
    return Error::input("cadence: the signal (" + std::to_string(n) +
                        " samples) is too short to show two cycles in the band");
  }
  const auto [lowest, highest] = std::minmax_element(x.begin(), x.end());
  if (!std::isfinite(*lowest) || !std::isfinite(*highest)) {
    return Error::input("cadence: the signal holds a non-finite value");
  }
  if (*lowest == *highest) return Error::input("cadence: the signal is constant");

  CadenceResult out;
  WelchOptions welch;
  welch.segment_samples =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(options.welch_segment_s * fs)));
  auto psd = welchPsd(x, fs, welch);
  if (!psd) return psd.error();
  out.welch_segment_samples = psd->segment_samples;
  std::size_t peak = 0;
  for (std::size_t k = 1; k + 1 < psd->psd.size(); ++k) {
    const double f = psd->frequency_hz[k];
    if (f < options.min_frequency_hz || f > max_hz) continue;
    if (peak == 0 || psd->psd[k] > psd->psd[peak]) peak = k;
  }
  if (peak == 0 || !(psd->psd[peak] > 0.0)) {
    return Error::processing("cadence: no spectral peak between " +
                             std::to_string(options.min_frequency_hz) + " and " +
                             std::to_string(max_hz) + " Hz (a longer recording or a wider band?)");
  }
  const double bin_hz = fs / static_cast<double>(psd->segment_samples);
  out.dominant_frequency_hz =
      (static_cast<double>(peak) +
       parabolicPeakOffset(psd->psd[peak - 1], psd->psd[peak], psd->psd[peak + 1])) *
      bin_hz;

  // The period: the highest local maximum of the autocorrelation inside the band's lags.
  const std::vector<double> r = autocorrelation(x, max_lag + 1);
  std::size_t best = 0;
  for (std::size_t k = std::max<std::size_t>(min_lag, 1); k <= max_lag && k + 1 < r.size(); ++k) {
    if (r[k] >= r[k - 1] && r[k] > r[k + 1] && (best == 0 || r[k] > r[best])) best = k;
  }
  if (best == 0) {
    return Error::processing("cadence: nothing repeats — the autocorrelation has no peak between " +
                             std::to_string(static_cast<double>(min_lag) / fs) + " and " +
                             std::to_string(static_cast<double>(max_lag) / fs) + " s");
  }
  out.autocorrelation_period_s =
      (static_cast<double>(best) + parabolicPeakOffset(r[best - 1], r[best], r[best + 1])) / fs;
  out.autocorrelation_peak = r[best];
  const double period_s = out.autocorrelation_period_s;
  out.cycle_frequency_hz = 1.0 / period_s;

  // Cycles one by one, on the signal band-passed around the cadence.
  dsp::ButterworthSpec band;
  band.type = dsp::FilterType::kBandPass;
  band.order = 2;
  const double widen = std::exp2(options.band_octaves);
  band.low_hz = out.cycle_frequency_hz / widen;
  band.high_hz = std::min(out.cycle_frequency_hz * widen, 0.45 * fs);
  band.sample_rate_hz = fs;
  auto sos = dsp::designButterworth(band);
  if (!sos) return sos.error();
  auto filtered = dsp::filtfilt(*sos, x);
  if (!filtered) return filtered.error();
  double sum_sq = 0.0;
  for (double v : *filtered) sum_sq += v * v;
  const double amplitude = std::sqrt(2.0 * sum_sq / static_cast<double>(n));
  const std::vector<double> crossings = risingCrossings(*filtered, options.hysteresis * amplitude);
  for (double c : crossings) out.cycle_starts_s.push_back(c / fs);
  for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
    const double duration = (crossings[i + 1] - crossings[i]) / fs;
    if (options.max_cycle_deviation > 0.0 &&
        std::abs(duration - period_s) > options.max_cycle_deviation * period_s) {
      ++out.rejected_cycles;
      continue;
    }
    out.cycle_durations_s.push_back(duration);
  }
  const std::size_t cycles = out.cycle_durations_s.size();
  if (cycles > 0) {
    double sum = 0.0;
    for (double d : out.cycle_durations_s) sum += d;
    out.mean_cycle_s = sum / static_cast<double>(cycles);
    out.cycle_frequency_hz = 1.0 / out.mean_cycle_s;
  }
  if (cycles > 1) {
    double ss = 0.0;
    for (double d : out.cycle_durations_s) ss += (d - out.mean_cycle_s) * (d - out.mean_cycle_s);
    out.std_cycle_s = std::sqrt(ss / static_cast<double>(cycles - 1));
  }
  return out;
}

}  // namespace geste::analysis
