#pragma once
// The medallion's analog bandwidth (200 Hz, docs/method.md §1) as a 2nd-order Butterworth low-pass,
// run on the simulator's oversampled internal signal before it is sampled at the output rate.
// A single biquad is enough to give the outputs a realistic roll-off and group delay
// (√2 / (2π fc) ≈ 1.1 ms at 200 Hz); the datasheets do not state the order. Bilinear transform
// with the cut-off prewarped, so the gain is exactly −3 dB at fc whatever the internal rate.
// Kept here, small and private to the simulator, rather than taken from dsp/: the simulator is
// the reference the dsp code is tested against, so it must not share that code.

namespace geste::sim {

class ButterworthLowpass2 {
 public:
  ButterworthLowpass2(double cutoff_hz, double sample_rate_hz);
  // Puts the filter in the steady state of a constant input x (no start-up transient).
  void settle(double x);
  double step(double x);
  // |H(f)| of the digital filter, for tests and documentation.
  double gainAt(double frequency_hz) const;

 private:
  double b0_, b1_, b2_, a1_, a2_;
  double z1_ = 0.0, z2_ = 0.0;
  double sample_rate_hz_;
};

}  // namespace geste::sim
