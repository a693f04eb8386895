#pragma once
// Complex arithmetic with numpy's rounding, for the filter design only. libstdc++'s complex
// division (__divdc3, with logb/scalbn scaling) can differ from numpy's Smith division in the
// last bit; the design mirrors scipy step by step, so it divides the way numpy does.

#include <cmath>
#include <complex>

namespace geste::dsp::detail {

using Complex = std::complex<double>;

// numpy's complex division (Smith's algorithm, loops.c.src).
inline Complex numpyDivide(Complex a, Complex b) {
  const double br = b.real();
  const double bi = b.imag();
  if (std::fabs(br) >= std::fabs(bi)) {
    const double rat = bi / br;
    const double scl = 1.0 / (br + bi * rat);
    return {(a.real() + a.imag() * rat) * scl, (a.imag() - a.real() * rat) * scl};
  }
  const double rat = br / bi;
  const double scl = 1.0 / (bi + br * rat);
  return {(a.real() * rat + a.imag()) * scl, (a.imag() * rat - a.real()) * scl};
}

// numpy's complex product (no NaN recovery needed: the design never meets NaN or Inf).
inline Complex numpyMultiply(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

}  // namespace geste::dsp::detail
