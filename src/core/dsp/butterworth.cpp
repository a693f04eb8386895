#include "core/dsp/butterworth.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/math_types.h"
#include "core/dsp/complex_numpy.h"
#include "core/dsp/zpk.h"
#include "core/common/number_text.h"
#include "core/common/validity.h"

namespace geste::dsp {
namespace {

using detail::Complex;
using detail::numpyDivide;
using detail::numpyMultiply;

std::string hz(double v) { return formatSignificant(v, 6) + " Hz"; }

bool isLowOrHigh(FilterType type) {
  return type == FilterType::kLowPass || type == FilterType::kHighPass;
}

// scipy's buttap: poles −exp(jπm/(2N)), m = −N+1, −N+3, …, N−1, on the left half of the unit
// circle; the middle one (odd N) is exactly −1. The angle is computed as numpy does
// ((πm)·(1/(2N)), its complex division by 2N).
std::vector<Complex> prototypePoles(int order) {
  std::vector<Complex> poles;
  const double inv_2n = 1.0 / (2.0 * order);
  for (int m = -order + 1; m < order; m += 2) {
    const double angle = (kPi * m) * inv_2n;
    poles.push_back(-Complex(std::cos(angle), std::sin(angle)));
  }
  return poles;
}

Complex productOf(const std::vector<Complex>& values) {
  Complex product(1.0, 0.0);
  for (Complex v : values) product = numpyMultiply(product, v);
  return product;
}

std::vector<Complex> negated(std::vector<Complex> values) {
  for (Complex& v : values) v = -v;
  return values;
}

// The band transformations map each prototype root s to the two roots of
// s² − (2·c)·s + wo² = 0 style quadratics: c ± sqrt(c² − wo²).
void appendBandPair(std::vector<Complex>& plus, std::vector<Complex>& minus, Complex c,
                    double wo) {
  const Complex root = std::sqrt(numpyMultiply(c, c) - wo * wo);
  plus.push_back(c + root);
  minus.push_back(c - root);
}

Zpk analogDesign(const ButterworthSpec& spec, double warped_1, double warped_2) {
  Zpk zpk;
  zpk.poles = prototypePoles(spec.order);
  zpk.gain = 1.0;
  const auto degree = static_cast<int>(zpk.poles.size());  // the prototype has no zeros
  switch (spec.type) {
    case FilterType::kLowPass:  // lp2lp_zpk
      for (Complex& p : zpk.poles) p *= warped_1;
      zpk.gain = std::pow(warped_1, degree);
      break;
    case FilterType::kHighPass: {  // lp2hp_zpk
      zpk.gain = numpyDivide(Complex(1.0, 0.0), productOf(negated(zpk.poles))).real();
      for (Complex& p : zpk.poles) p = numpyDivide(Complex(warped_1, 0.0), p);
      zpk.zeros.assign(static_cast<std::size_t>(degree), Complex(0.0, 0.0));
      break;
    }
    case FilterType::kBandPass: {  // lp2bp_zpk
      const double bw = warped_2 - warped_1;
      const double wo = std::sqrt(warped_1 * warped_2);
      std::vector<Complex> plus;
      std::vector<Complex> minus;
      for (Complex p : zpk.poles) appendBandPair(plus, minus, (p * bw) * 0.5, wo);
      plus.insert(plus.end(), minus.begin(), minus.end());
      zpk.poles = std::move(plus);
      zpk.zeros.assign(static_cast<std::size_t>(degree), Complex(0.0, 0.0));
      zpk.gain = std::pow(bw, degree);
      break;
    }
    case FilterType::kBandStop: {  // lp2bs_zpk
      const double bw = warped_2 - warped_1;
      const double wo = std::sqrt(warped_1 * warped_2);
      zpk.gain = numpyDivide(Complex(1.0, 0.0), productOf(negated(zpk.poles))).real();
      std::vector<Complex> plus;
      std::vector<Complex> minus;
      for (Complex p : zpk.poles) {
        appendBandPair(plus, minus, numpyDivide(Complex(bw / 2.0, 0.0), p), wo);
      }
      plus.insert(plus.end(), minus.begin(), minus.end());
      zpk.poles = std::move(plus);
      zpk.zeros.assign(static_cast<std::size_t>(degree), Complex(0.0, wo));
      zpk.zeros.insert(zpk.zeros.end(), static_cast<std::size_t>(degree), Complex(0.0, -wo));
      break;
    }
  }
  return zpk;
}

// bilinear_zpk with fs = 2 (the frequencies were pre-warped for it): s → (4 + s) / (4 − s);
// the zeros at infinity land at z = −1.
Zpk bilinear(const Zpk& analog) {
  constexpr double kFs2 = 4.0;
  Zpk digital;
  std::vector<Complex> z_terms;
  std::vector<Complex> p_terms;
  for (Complex z : analog.zeros) {
    digital.zeros.push_back(numpyDivide(kFs2 + z, kFs2 - z));
    z_terms.push_back(kFs2 - z);
  }
  for (Complex p : analog.poles) {
    digital.poles.push_back(numpyDivide(kFs2 + p, kFs2 - p));
    p_terms.push_back(kFs2 - p);
  }
  digital.zeros.insert(digital.zeros.end(), analog.poles.size() - analog.zeros.size(),
                       Complex(-1.0, 0.0));
  digital.gain = analog.gain * numpyDivide(productOf(z_terms), productOf(p_terms)).real();
  return digital;
}

}  // namespace

std::string_view toString(FilterType type) {
  switch (type) {
    case FilterType::kLowPass: return "lowpass";
    case FilterType::kHighPass: return "highpass";
    case FilterType::kBandPass: return "bandpass";
    case FilterType::kBandStop: return "bandstop";
  }
  return "lowpass";
}

std::optional<FilterType> parseFilterType(std::string_view text) {
  for (FilterType t : {FilterType::kLowPass, FilterType::kHighPass, FilterType::kBandPass,
                       FilterType::kBandStop}) {
    if (text == toString(t)) return t;
  }
  return std::nullopt;
}

bool ButterworthSpec::isValid(std::string* why) const {
  if (order < kMinButterworthOrder || order > kMaxButterworthOrder) {
    return fail(why, "the Butterworth order must be 1 to 10, found " + std::to_string(order));
  }
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0) {
    return fail(why, "the sample rate must be a positive number of Hz, found " +
                         hz(sample_rate_hz) + " (does the file have a time column or {rate_hz}?)");
  }
  const double nyquist_hz = sample_rate_hz / 2.0;
  const std::string nyquist_text = "the Nyquist frequency, " + hz(nyquist_hz) + " (half the " +
                                   hz(sample_rate_hz) + " sample rate)";
  if (isLowOrHigh(type)) {
    if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0) {
      return fail(why, "the cut-off must be above 0 Hz, found " + hz(cutoff_hz));
    }
    if (cutoff_hz >= nyquist_hz) {
      return fail(why, "the cut-off " + hz(cutoff_hz) + " must be below " + nyquist_text);
    }
    return true;
  }
  if (!std::isfinite(low_hz) || !std::isfinite(high_hz) || low_hz <= 0.0) {
    return fail(why, "the band's low edge must be above 0 Hz, found " + hz(low_hz));
  }
  if (high_hz <= low_hz) {
    return fail(why, "the band's low edge must be below its high edge, found " + hz(low_hz) +
                         " to " + hz(high_hz));
  }
  if (high_hz >= nyquist_hz) {
    return fail(why, "the band's high edge " + hz(high_hz) + " must be below " + nyquist_text);
  }
  return true;
}

Result<Sos> designButterworth(const ButterworthSpec& spec) {
  std::string why;
  if (!spec.isValid(&why)) return Error::input(why);
  // Normalised frequencies (scipy's Wn = 2·f/fs, 1 = Nyquist), pre-warped so that the
  // bilinear transform (run at fs = 2) puts the −3 dB points exactly where asked.
  const auto warp = [&](double f_hz) {
    const double wn = 2.0 * f_hz / spec.sample_rate_hz;
    return 2.0 * 2.0 * std::tan(kPi * wn / 2.0);
  };
  const bool band = !isLowOrHigh(spec.type);
  const double warped_1 = warp(band ? spec.low_hz : spec.cutoff_hz);
  const double warped_2 = band ? warp(spec.high_hz) : 0.0;
  return zpkToSos(bilinear(analogDesign(spec, warped_1, warped_2)));
}

}  // namespace geste::dsp
