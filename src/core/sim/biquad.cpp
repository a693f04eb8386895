#include "core/sim/biquad.h"

#include <cassert>
#include <cmath>
#include <complex>

#include "core/common/math_types.h"

namespace geste::sim {

ButterworthLowpass2::ButterworthLowpass2(double cutoff_hz, double sample_rate_hz)
    : sample_rate_hz_(sample_rate_hz) {
  assert(cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz);
  const double k = std::tan(kPi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k2);
  b0_ = k2 * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k2 - 1.0) * norm;
  a2_ = (1.0 - std::sqrt(2.0) * k + k2) * norm;
}

void ButterworthLowpass2::settle(double x) {
  // Transposed direct form II with y = x for ever: z1 = (1 − b0) x, z2 = (b2 − a2) x.
  z1_ = (1.0 - b0_) * x;
  z2_ = (b2_ - a2_) * x;
}

double ButterworthLowpass2::step(double x) {
  const double y = b0_ * x + z1_;
  z1_ = b1_ * x - a1_ * y + z2_;
  z2_ = b2_ * x - a2_ * y;
  return y;
}

double ButterworthLowpass2::gainAt(double frequency_hz) const {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * frequency_hz / sample_rate_hz_);
  const std::complex<double> z2 = z1 * z1;
  return std::abs((b0_ + b1_ * z1 + b2_ * z2) / (1.0 + a1_ * z1 + a2_ * z2));
}

}  // namespace geste::sim
