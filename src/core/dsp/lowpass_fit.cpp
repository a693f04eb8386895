#include "core/dsp/lowpass_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/dsp/butterworth.h"
#include "core/dsp/sos_filter.h"

namespace geste::dsp {
namespace {

// Below this cut-off / rate the settling time is taken from a design at this ratio and scaled
// as 1 / cut-off: the bilinear transform's warping is then below 1e-5, so the digital filter's
// time response is the analog prototype's stretched by 1 / cut-off, and the simulation stays
// short (≈ 15 000 samples at order 10) whatever the cut-off asked.
constexpr double kScaledBelow = 1e-3;

// The largest pole radius of the cascade: the slowest decay of its response.
double slowestPoleRadius(const Sos& sos) {
  double r = 0.0;
  for (const SosSection& s : sos.sections) {
    const double disc = s.a1 * s.a1 - 4.0 * s.a2;
    if (disc < 0.0) {
      r = std::max(r, std::sqrt(s.a2));
    } else {
      const double root = std::sqrt(disc);
      r = std::max({r, std::abs(-s.a1 + root) / 2.0, std::abs(-s.a1 - root) / 2.0});
    }
  }
  return r;
}

Sos lowpass(double rate_hz, double cutoff_hz, int order) {
  ButterworthSpec spec;
  spec.type = FilterType::kLowPass;
  spec.order = order;
  spec.cutoff_hz = cutoff_hz;
  spec.sample_rate_hz = rate_hz;
  auto sos = designButterworth(spec);
  return sos ? *sos : Sos{};
}

// Samples until the step response of `sos` stays within kSettleTolerance of 1: simulated until
// the slowest pole has decayed by 1e-8, far past any tail a Butterworth response can have (its
// step response's modal amplitudes are of order 1).
std::size_t settleSamples(const Sos& sos) {
  const double r = slowestPoleRadius(sos);
  if (!(r > 0.0)) return 0;
  const double horizon = r < 1.0 ? std::ceil(std::log(1e-8) / std::log(r)) + 16.0 : 0.0;
  const auto steps = static_cast<std::size_t>(std::min(horizon, 5e7));
  SosFilter filter(sos);
  std::size_t settled = 0;
  for (std::size_t i = 0; i < steps; ++i) {
    if (std::abs(filter.process(1.0) - 1.0) > kSettleTolerance) settled = i + 1;
  }
  return settled;
}

std::string number(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The smallest number of `digits` significant digits that is ≥ v (a cut-off shown must fit).
double roundUp(double v, int digits) {
  if (!(v > 0.0)) return v;
  const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(v)));
  return std::ceil(v * scale * (1.0 - 1e-12)) / scale;
}

}  // namespace

double lowpassSettleSeconds(double rate_hz, double cutoff_hz, int order) {
  if (cutoff_hz < kScaledBelow * rate_hz) {
    const double reference_hz = kScaledBelow * rate_hz;
    const double at_reference =
        static_cast<double>(settleSamples(lowpass(rate_hz, reference_hz, order))) / rate_hz;
    return at_reference * reference_hz / cutoff_hz;
  }
  return static_cast<double>(settleSamples(lowpass(rate_hz, cutoff_hz, order))) / rate_hz;
}

Result<LowpassFit> fitLowpass(std::size_t samples, double rate_hz, double cutoff_hz,
                              int order) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    return Error::usage("the sample rate must be a finite number > 0 Hz");
  }
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0) {
    return Error::usage("the cut-off must be a finite number > 0 Hz");
  }
  if (order < kMinButterworthOrder || order > kMaxButterworthOrder) {
    return Error::usage("the Butterworth order must be 1..10, found " + std::to_string(order));
  }
  LowpassFit f;
  f.samples = samples;
  f.rate_hz = rate_hz;
  f.cutoff_hz = cutoff_hz;
  f.order = order;
  f.duration_s = samples > 1 ? static_cast<double>(samples - 1) / rate_hz : 0.0;
  f.nyquist_hz = rate_hz / 2.0;
  // The pad depends on the order only (the section count and the odd order's pole at the
  // origin), so any cut-off below Nyquist designs the filter that gives it.
  const double design_hz = f.belowNyquist() ? cutoff_hz : rate_hz / 4.0;
  for (int n = kMinButterworthOrder; n <= kMaxButterworthOrder; ++n) {
    const std::size_t pad = defaultPadLength(lowpass(rate_hz, design_hz, n));
    if (n == order) f.pad_samples = pad;
    if (samples > pad) f.max_order = n;
  }
  if (f.belowNyquist()) f.settle_s = lowpassSettleSeconds(rate_hz, cutoff_hz, order);
  if (f.duration_s > 0.0) {
    // Settling scales as 1 / cut-off: from the constant of the small-cut-off limit, a guess,
    // then raised until the condition holds at the value returned.
    const double reference_hz = kScaledBelow * rate_hz;
    const double constant = lowpassSettleSeconds(rate_hz, reference_hz, order) * reference_hz;
    double guess = 2.0 * constant / f.duration_s;
    for (int i = 0; i < 60 && guess < f.nyquist_hz; ++i) {
      const double settle = lowpassSettleSeconds(rate_hz, guess, order);
      if (2.0 * settle <= f.duration_s) {
        f.min_cutoff_hz = guess;
        break;
      }
      guess *= std::max(1.001, 2.0 * settle / f.duration_s);
    }
  }
  return f;
}

std::string describeLowpassFit(const LowpassFit& f, std::string_view what) {
  const std::string order = "order " + std::to_string(f.order);
  if (!f.belowNyquist()) {
    return "the cut-off " + number(f.cutoff_hz, 6) + " Hz must be below the Nyquist frequency, " +
           number(f.nyquist_hz, 6) + " Hz (half the " + number(f.rate_hz, 6) +
           " Hz sample rate)";
  }
  if (!f.padFits()) {
    std::string text = std::string(what) + " has " + std::to_string(f.samples) + " samples (" +
                       number(f.duration_s) + " s at " + number(f.rate_hz, 6) +
                       " Hz): a zero-phase low-pass of " + order + " needs more than " +
                       std::to_string(f.pad_samples) +
                       ", the samples it adds at each end before filtering; record for longer";
    if (f.max_order > 0) {
      const LowpassFit lower = *fitLowpass(f.samples, f.rate_hz, f.cutoff_hz, f.max_order);
      text += ", or lower the order to " + std::to_string(f.max_order) + " (it needs more than " +
              std::to_string(lower.pad_samples) + ")";
    } else {
      text += " (even order 1 needs more samples)";
    }
    return text;
  }
  if (!f.settles()) {
    std::string text = std::string(what) + " (" + number(f.duration_s) +
                       " s) is too short for a " + number(f.cutoff_hz) + " Hz low-pass of " +
                       order + ": one pass takes " + number(f.settle_s) +
                       " s to settle, so the start-up transients of both ends cover every sample";
    if (f.min_cutoff_hz > 0.0) {
      text += "; the lowest cut-off that fits is " + number(roundUp(f.min_cutoff_hz, 3)) + " Hz";
    }
    return text;
  }
  return "";
}

}  // namespace geste::dsp
