#include "core/dsp/sos_kernel.h"

#include <algorithm>
#include <cassert>

namespace geste::dsp::detail {
namespace {

// Eight doubles: one zmm register with AVX-512, two ymm with AVX2, four xmm with SSE2. GCC and
// clang lower the same source to each, so one kernel serves every variant.
typedef double Vec8 __attribute__((vector_size(64)));  // NOLINT: a GNU vector type

// Samples per block: the transposed block (kBlock × 64 bytes = 16 KB) stays in L1.
constexpr std::size_t kBlock = 256;
// Sections run together from registers: 4 sections need 8 state + 20 coefficient vectors,
// which fits AVX-512's 32 registers; longer cascades run as successive groups on the block.
constexpr std::size_t kMaxGroup = 4;

// GCC 12 reports the register arrays of cascadeGroup<2> in the AVX-512 variant as "maybe
// uninitialized" although every element is set first (a false positive of its SRA pass).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// By reference: returning a 64-byte vector by value would change the ABI between variants.
[[gnu::always_inline]] inline void broadcast(Vec8& out, double v) {
  out = Vec8{v, v, v, v, v, v, v, v};
}

template <std::size_t G>
[[gnu::always_inline]] inline void cascadeGroup(const SosSection* sections, double* state,
                                                Vec8* block, std::size_t n) {
  Vec8 b0[G]{}, b1[G]{}, b2[G]{}, a1[G]{}, a2[G]{}, z0[G]{}, z1[G]{};
  for (std::size_t g = 0; g < G; ++g) {
    broadcast(b0[g], sections[g].b0);
    broadcast(b1[g], sections[g].b1);
    broadcast(b2[g], sections[g].b2);
    broadcast(a1[g], sections[g].a1);
    broadcast(a2[g], sections[g].a2);
    __builtin_memcpy(&z0[g], state + (g * 2 + 0) * kLanes, sizeof(Vec8));
    __builtin_memcpy(&z1[g], state + (g * 2 + 1) * kLanes, sizeof(Vec8));
  }
  for (std::size_t i = 0; i < n; ++i) {
    Vec8 x = block[i];
#pragma GCC unroll 4
    for (std::size_t g = 0; g < G; ++g) {
      // Same operations as biquadStep (sos_kernel.h), lane by lane.
      const Vec8 y = b0[g] * x + z0[g];
      z0[g] = (b1[g] * x + z1[g]) - a1[g] * y;
      z1[g] = b2[g] * x - a2[g] * y;
      x = y;
    }
    block[i] = x;
  }
  for (std::size_t g = 0; g < G; ++g) {
    __builtin_memcpy(state + (g * 2 + 0) * kLanes, &z0[g], sizeof(Vec8));
    __builtin_memcpy(state + (g * 2 + 1) * kLanes, &z1[g], sizeof(Vec8));
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

[[gnu::always_inline]] inline void cascadeGeneric(const Sos& sos, LaneState& state, int channels,
                                                  const double* const* src, double* const* dst,
                                                  std::ptrdiff_t stride, std::size_t count) {
  assert(channels >= 1 && channels <= kLanes);
  const auto n_channels = static_cast<std::size_t>(channels);
  const std::size_t n_sections = sos.size();
  const std::size_t n_groups = (n_sections + kMaxGroup - 1) / kMaxGroup;
  alignas(64) Vec8 block[kBlock];
  // Unused lanes compute on zeros (never on stale memory that could hold NaN or denormals).
  const std::size_t used = std::min(count, kBlock);
  for (std::size_t i = 0; i < used; ++i) broadcast(block[i], 0.0);
  for (std::size_t done = 0; done < count; done += kBlock) {
    const std::size_t n = std::min(kBlock, count - done);
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(done) * stride;
    for (std::size_t c = 0; c < n_channels; ++c) {
      const double* s = src[c] + offset;
      for (std::size_t i = 0; i < n; ++i) block[i][c] = s[static_cast<std::ptrdiff_t>(i) * stride];
    }
    // Groups of sections as even as possible (10 sections: 4 + 3 + 3).
    std::size_t first = 0;
    for (std::size_t g = 0; g < n_groups; ++g) {
      const std::size_t size = (n_sections - first) / (n_groups - g) +
                               ((n_sections - first) % (n_groups - g) != 0 ? 1 : 0);
      const SosSection* sections = sos.sections.data() + first;
      double* group_state = state.lanes.data() + first * 2 * kLanes;
      switch (size) {
        case 1: cascadeGroup<1>(sections, group_state, block, n); break;
        case 2: cascadeGroup<2>(sections, group_state, block, n); break;
        case 3: cascadeGroup<3>(sections, group_state, block, n); break;
        default: cascadeGroup<4>(sections, group_state, block, n); break;
      }
      first += size;
    }
    for (std::size_t c = 0; c < n_channels; ++c) {
      double* d = dst[c] + offset;
      for (std::size_t i = 0; i < n; ++i) d[static_cast<std::ptrdiff_t>(i) * stride] = block[i][c];
    }
  }
}

void runGeneric(const Sos& sos, LaneState& state, int channels, const double* const* src,
                double* const* dst, std::ptrdiff_t stride, std::size_t count) {
  cascadeGeneric(sos, state, channels, src, dst, stride, count);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GESTE_DSP_X86_VARIANTS 1
__attribute__((target("avx2"))) void runAvx2(const Sos& sos, LaneState& state, int channels,
                                             const double* const* src, double* const* dst,
                                             std::ptrdiff_t stride, std::size_t count) {
  cascadeGeneric(sos, state, channels, src, dst, stride, count);
}

__attribute__((target("avx512f"))) void runAvx512(const Sos& sos, LaneState& state,
                                                  int channels, const double* const* src,
                                                  double* const* dst, std::ptrdiff_t stride,
                                                  std::size_t count) {
  cascadeGeneric(sos, state, channels, src, dst, stride, count);
}
#endif

}  // namespace

bool isaAvailable(Isa isa) {
  switch (isa) {
    case Isa::kGeneric: return true;
#ifdef GESTE_DSP_X86_VARIANTS
    case Isa::kAvx2: return __builtin_cpu_supports("avx2");
    case Isa::kAvx512: return __builtin_cpu_supports("avx512f");
#else
    case Isa::kAvx2:
    case Isa::kAvx512: return false;
#endif
  }
  return false;
}

Isa bestIsa() {
  static const Isa best = [] {
    if (isaAvailable(Isa::kAvx512)) return Isa::kAvx512;
    if (isaAvailable(Isa::kAvx2)) return Isa::kAvx2;
    return Isa::kGeneric;
  }();
  return best;
}

void runCascadeWith(Isa isa, const Sos& sos, LaneState& state, int channels,
                    const double* const* src, double* const* dst, std::ptrdiff_t stride,
                    std::size_t count) {
  assert(isaAvailable(isa));
  assert(state.lanes.size() == sos.size() * 2 * kLanes);
  switch (isa) {
#ifdef GESTE_DSP_X86_VARIANTS
    case Isa::kAvx512: runAvx512(sos, state, channels, src, dst, stride, count); return;
    case Isa::kAvx2: runAvx2(sos, state, channels, src, dst, stride, count); return;
#endif
    default: runGeneric(sos, state, channels, src, dst, stride, count); return;
  }
}

void runCascade(const Sos& sos, LaneState& state, int channels, const double* const* src,
                double* const* dst, std::ptrdiff_t stride, std::size_t count) {
  runCascadeWith(bestIsa(), sos, state, channels, src, dst, stride, count);
}

}  // namespace geste::dsp::detail
