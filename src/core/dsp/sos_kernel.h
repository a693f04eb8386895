#pragma once
// The inner loop of every SOS filter in Geste (causal and zero-phase): a cascade of biquads in
// transposed direct form II run on up to 8 channels in lock-step, one channel per SIMD lane.
// Internal to the dsp module (public users go through SosFilter and filtfilt).
//
// Why lanes across channels: a biquad is a recurrence, so one channel cannot be vectorised
// along time, and its speed is bound by the latency of the multiply-add chain (~9 cycles per
// sample and section). Six channels filtered together fill one 512-bit (or two 256-bit)
// registers for the price of one; the sections of a cascade overlap in the pipeline.
// Rejected: a block-parallel (look-ahead) reformulation, which changes the rounding and is not
// what scipy computes.
//
// Arithmetic: y = b0·x + z0; z0 = (b1·x + z1) − a1·y; z1 = b2·x − a2·y, with no fused
// multiply-add (the module is built with -ffp-contract=off), so every instruction-set variant
// (and the per-sample SosFilter::process) gives bit-identical results on every machine.

#include <cstddef>
#include <vector>

#include "core/dsp/sos.h"

namespace geste::dsp::detail {

inline constexpr int kLanes = 8;

// Delays of up to kLanes channels: lanes[(s * 2 + k) * kLanes + c] is SosState[s][k] of
// channel c.
struct LaneState {
  std::vector<double> lanes;

  explicit LaneState(std::size_t n_sections) : lanes(n_sections * 2 * kLanes, 0.0) {}
  double& at(std::size_t section, int k, int channel) {
    return lanes[(section * 2 + static_cast<std::size_t>(k)) * kLanes +
                 static_cast<std::size_t>(channel)];
  }
};

enum class Isa { kGeneric, kAvx2, kAvx512 };

bool isaAvailable(Isa isa);
Isa bestIsa();  // chosen once, at first use

// Runs `count` samples through the cascade for `channels` (1..kLanes) channels: channel c
// reads src[c][i * stride] and writes dst[c][i * stride], i = 0 .. count − 1 (stride +1 runs
// forwards, −1 backwards from the pointer given). src[c] may equal dst[c] (in place).
void runCascade(const Sos& sos, LaneState& state, int channels, const double* const* src,
                double* const* dst, std::ptrdiff_t stride, std::size_t count);

// The same with a given instruction set (tests compare the variants bit for bit).
void runCascadeWith(Isa isa, const Sos& sos, LaneState& state, int channels,
                    const double* const* src, double* const* dst, std::ptrdiff_t stride,
                    std::size_t count);

// One sample through one section, the scalar twin of the kernel (same operations).
inline double biquadStep(const SosSection& c, double& z0, double& z1, double x) {
  const double y = c.b0 * x + z0;
  z0 = (c.b1 * x + z1) - c.a1 * y;
  z1 = c.b2 * x - c.a2 * y;
  return y;
}

}  // namespace geste::dsp::detail
