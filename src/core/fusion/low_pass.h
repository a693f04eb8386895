#pragma once
// The second-order Butterworth low-pass the VQF filter runs on vectors, with its start-up rule:
// for the first tau seconds the output is the running mean of the inputs (so the filter does not
// lean on one first sample), then the state is set to the steady state of that mean and the
// filter runs as a direct-form-II-transposed section. Parameters (LowPassCoefficients) and state
// (LowPassState) are kept apart so a filter can be saved and restored mid-stream.
//
// The coefficients are the bilinear transform with pre-warping of the analog Butterworth
// prototype at fc = √2 / (2π·tau): the same section as dsp::designButterworth(order 2, fc) (a
// test checks it to 1e-15), written out here because the filter is built once per time constant
// and a Result-returning design call is not wanted in an update step. tau is the time constant
// of the non-oscillating part of the step response, which is what VQF's parameters name.

#include <array>
#include <cmath>
#include <cstddef>

namespace geste::fusion {

struct LowPassCoefficients {
  double tau_s = 0.0;    // time constant [s]; the averaging phase lasts this long
  double ts_s = 0.0;     // sample interval [s]
  double b0 = 0.0, b1 = 0.0, b2 = 0.0;  // numerator
  double a1 = 0.0, a2 = 0.0;            // denominator (a0 = 1)

  // tau_s > 0 and ts_s > 0 (asserted by the callers' isValid).
  static LowPassCoefficients design(double tau_s, double ts_s) {
    LowPassCoefficients c;
    c.tau_s = tau_s;
    c.ts_s = ts_s;
    const double fc_hz = std::sqrt(2.0) / (2.0 * M_PI * tau_s);
    const double k = std::tan(M_PI * fc_hz * ts_s);
    const double d = k * k + std::sqrt(2.0) * k + 1.0;
    c.b0 = k * k / d;
    c.b1 = 2.0 * c.b0;
    c.b2 = c.b0;
    c.a1 = 2.0 * (k * k - 1.0) / d;
    c.a2 = (1.0 - std::sqrt(2.0) * k + k * k) / d;
    return c;
  }
};

template <std::size_t N>
struct LowPassState {
  bool averaging = true;       // still in the first tau seconds
  double count = 0.0;          // samples averaged so far
  std::array<double, N> sum{};  // their sum (averaging phase)
  std::array<double, N> z1{};   // section state (running phase)
  std::array<double, N> z2{};

  bool operator==(const LowPassState&) const = default;
};

// One step on an N-vector: returns the filtered value.
template <std::size_t N>
inline std::array<double, N> lowPassStep(const LowPassCoefficients& c, LowPassState<N>* s,
                                         const std::array<double, N>& x) {
  std::array<double, N> y;
  if (s->averaging) {
    s->count += 1.0;
    const double inv = 1.0 / s->count;
    for (std::size_t i = 0; i < N; ++i) {
      s->sum[i] += x[i];
      y[i] = s->sum[i] * inv;
    }
    if (s->count * c.ts_s >= c.tau_s) {
      // Steady state for a constant input y: the outputs equal y from here on.
      for (std::size_t i = 0; i < N; ++i) {
        s->z1[i] = y[i] * (1.0 - c.b0);
        s->z2[i] = y[i] * (c.b2 - c.a2);
      }
      s->averaging = false;
    }
    return y;
  }
  for (std::size_t i = 0; i < N; ++i) {
    y[i] = c.b0 * x[i] + s->z1[i];
    s->z1[i] = c.b1 * x[i] - c.a1 * y[i] + s->z2[i];
    s->z2[i] = c.b2 * x[i] - c.a2 * y[i];
  }
  return y;
}

}  // namespace geste::fusion
