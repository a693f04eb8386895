#include "core/pipeline/series_ops.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "core/attitude/rotation.h"
#include "core/dsp/butterworth.h"
#include "core/dsp/filtfilt.h"
#include "core/dsp/lowpass_fit.h"
#include "core/dsp/session_filter.h"
#include "core/dsp/sos_filter.h"

namespace geste::pipeline {

double AngleUnwrapper::next(double original) {
  // numpy's algorithm, step for step, so the Python oracle of the speed bench and the tests
  // agree to the last bit: dd = mod(d + 180, 360) − 180 (numpy's mod: fmod, then + 360 for a
  // negative remainder), −180 turned into +180 when the step was positive, no correction for
  // steps under 180°, the corrections summed in order.
  if (!started_) {
    started_ = true;
    correction_deg_ = 0.0;
    previous_deg_ = original;
    return original;  // as is (original + 0.0 would turn −0.0 into +0.0)
  }
  const double d = original - previous_deg_;
  // numpy computes dd for every step and uses it only for |d| >= 180: the fmod is skipped
  // for the other steps (most of them), which changes no bit.
  if (!(std::abs(d) < 180.0)) {
    double m = std::fmod(d + 180.0, 360.0);
    if (m != 0.0 && m < 0.0) m += 360.0;
    double dd = m - 180.0;
    if (dd == -180.0 && d > 0.0) dd = 180.0;
    correction_deg_ += dd - d;
  }
  previous_deg_ = original;
  return original + correction_deg_;
}

void unwrapDeg(std::span<double> a) {
  AngleUnwrapper unwrapper;
  for (double& v : a) v = unwrapper.next(v);
}

double wrapDegValue(double v) {
  // attitude::wrapDeg180's value, bit for bit, without its std::remainder (a fifth of the
  // static mode's own time on a tumbling 20-minute session, whose unwrapped angles run to
  // thousands of degrees). v − 360·k is exact while ulp(v) ≤ 8 (|v| < 2^55): 360·k is a
  // multiple of 8 and the difference is a multiple of ulp(v) no larger than |v|; the two
  // corrections make it the one value in (−180, 180] that wrapDeg180 returns; a zero keeps
  // v's sign, as std::remainder's does.
  constexpr double kExactBelow = 0x1p50;
  if (v > -180.0 && v <= 180.0) return v;  // already wrapped (wrapDeg180 returns it as is)
  if (!(std::abs(v) < kExactBelow)) return attitude::wrapDeg180(v);  // huge or NaN
  double r = v - 360.0 * std::nearbyint(v / 360.0);
  if (r > 180.0) r -= 360.0;
  if (r <= -180.0) r += 360.0;
  return r == 0.0 ? std::copysign(0.0, v) : r;
}

void wrapDeg(std::span<double> a) {
  for (double& v : a) v = wrapDegValue(v);
}

std::size_t fillGaps(std::span<double> v, bool circular) {
  const std::size_t n = v.size();
  std::size_t filled = 0;
  std::size_t previous = n;  // last finite index, n = none yet
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) continue;
    const std::size_t gap_begin = previous == n ? 0 : previous + 1;
    if (previous == n) {
      for (std::size_t k = 0; k < i; ++k) v[k] = v[i];
    } else if (i > gap_begin) {
      const double a = v[previous];
      const double span = circular ? attitude::wrapDeg180(v[i] - a) : v[i] - a;
      const double steps = static_cast<double>(i - previous);
      for (std::size_t k = gap_begin; k < i; ++k) {
        const double x = a + span * static_cast<double>(k - previous) / steps;
        v[k] = circular ? attitude::wrapDeg180(x) : x;
      }
    }
    filled += i - gap_begin;
    previous = i;
  }
  if (previous == n) return n;
  for (std::size_t k = previous + 1; k < n; ++k) v[k] = v[previous];
  filled += n - 1 - previous;
  return filled;
}

Status lowpassChannels(std::span<const std::span<double>> channels, double rate_hz,
                       double cutoff_hz, int order, bool zero_phase, std::string_view what,
                       const ProgressCallback& progress) {
  dsp::ButterworthSpec spec;
  spec.type = dsp::FilterType::kLowPass;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  auto prefixed = [what](Error e) {
    e.message = std::string(what) + ": " + e.message;
    return e;
  };
  auto sos = dsp::designButterworth(spec);
  if (!sos) return prefixed(sos.error());
  if (zero_phase && !channels.empty()) {
    // Said before filtfilt refuses it, with the order that would fit.
    auto fit = dsp::fitLowpass(channels[0].size(), rate_hz, cutoff_hz, order);
    if (fit && !fit->padFits()) return prefixed(Error::input(dsp::describeLowpassFit(*fit)));
  }
  if (zero_phase) {
    std::vector<std::span<const double>> inputs(channels.begin(), channels.end());
    Status s = dsp::filtfiltChannels(*sos, inputs, channels, {}, progress);
    if (!s) return s.error().kind == ErrorKind::kCancelled ? s.error() : prefixed(s.error());
    return {};
  }
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!reportProgress(progress, static_cast<double>(c) / channels.size())) {
      return Error::cancelled();
    }
    if (channels[c].empty()) continue;
    dsp::SosFilter filter(*sos);
    filter.resetToSteadyState(channels[c].front());
    filter.process(channels[c]);
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return {};
}

std::optional<std::string> lowpassTransientWarning(std::size_t samples, double rate_hz,
                                                   double cutoff_hz, int order, bool zero_phase,
                                                   std::string_view what) {
  if (!zero_phase) return std::nullopt;
  auto fit = dsp::fitLowpass(samples, rate_hz, cutoff_hz, order);
  if (!fit || !fit->runs() || fit->settles()) return std::nullopt;
  return std::string(what) + ": " + dsp::describeLowpassFit(*fit);
}

std::vector<double> oddExtensionAboutFit(std::span<const double> x, std::size_t length,
                                         std::size_t fit_window, bool at_start) {
  const std::size_t n = x.size();
  assert(length < n && fit_window >= 1 && fit_window <= n);
  // The line through the window, about its centre (well conditioned for any window), read at
  // the end sample: a + b·(end − centre).
  const std::size_t first = at_start ? 0 : n - fit_window;
  const double centre = 0.5 * static_cast<double>(fit_window - 1);
  double mean = 0.0;
  for (std::size_t i = 0; i < fit_window; ++i) mean += x[first + i];
  mean /= static_cast<double>(fit_window);
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < fit_window; ++i) {
    const double u = static_cast<double>(i) - centre;
    sxy += u * (x[first + i] - mean);
    sxx += u * u;
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  const double end_value = mean + slope * (at_start ? -centre : centre);
  std::vector<double> out(length);
  for (std::size_t k = 1; k <= length; ++k) {
    if (at_start) {
      out[length - k] = 2.0 * end_value - x[k];
    } else {
      out[k - 1] = 2.0 * end_value - x[n - 1 - k];
    }
  }
  return out;
}

std::string describeLowpass(double cutoff_hz, int order, bool zero_phase) {
  dsp::SessionFilterOptions options;
  options.type = dsp::FilterType::kLowPass;
  options.cutoff_hz = cutoff_hz;
  options.order = order;
  options.zero_phase = zero_phase;
  return dsp::describeFilter(options);
}

}  // namespace geste::pipeline
