#include "core/dsp/sos_kernel.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <string_view>

namespace geste::dsp::detail {
namespace {

// Eight doubles: one zmm register with AVX-512, two ymm with AVX2, four xmm with SSE2. GCC and
// clang lower the same source to each, so one kernel serves every variant.
typedef double Vec8 __attribute__((vector_size(64)));  // NOLINT: a GNU vector type

// Samples per block: the intermediate block of a cascade longer than one group
// (kBlock × 64 bytes = 16 KB) stays in L1.
constexpr std::size_t kBlock = 256;
// Sections run together from registers: 4 sections need 8 state + 20 coefficient vectors,
// which fits AVX-512's 32 registers; longer cascades run as successive groups on the block.
constexpr std::size_t kMaxGroup = 4;

// Where the lanes of the channels not in use read (zeros, so they compute zeros: never stale
// memory that could hold NaN or denormals) and write (discarded).
alignas(64) const double kZeroLane[kBlock] = {};
alignas(64) thread_local double t_discardedLane[kBlock];

// The 8 lane pointers of a call: the channels' own, then the zero / discard lanes.
struct Lanes {
  const double* src[kLanes];
  double* dst[kLanes];
};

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

// G sections on n samples. kGather: the input comes straight from the channels (8 scalar
// loads assembled into one vector), else from `block`; kScatter: the output goes straight to
// the channels, else to `block`. Reading and writing the channels inside the filter loop lets
// those loads and stores run in the shadow of the multiply-add latency chain; a separate
// transpose pass before and after (the first version) cost ~40 % more.
template <std::size_t G, bool kGather, bool kScatter>
[[gnu::always_inline]] inline void cascadeGroup(const SosSection* sections, double* state,
                                                const Lanes& lanes, std::ptrdiff_t stride,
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
  const double* s0 = lanes.src[0]; const double* s1 = lanes.src[1];
  const double* s2 = lanes.src[2]; const double* s3 = lanes.src[3];
  const double* s4 = lanes.src[4]; const double* s5 = lanes.src[5];
  const double* s6 = lanes.src[6]; const double* s7 = lanes.src[7];
  double* d0 = lanes.dst[0]; double* d1 = lanes.dst[1];
  double* d2 = lanes.dst[2]; double* d3 = lanes.dst[3];
  double* d4 = lanes.dst[4]; double* d5 = lanes.dst[5];
  double* d6 = lanes.dst[6]; double* d7 = lanes.dst[7];
  for (std::size_t i = 0; i < n; ++i) {
    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(i) * stride;
    Vec8 x;
    if constexpr (kGather) {
      x = Vec8{s0[k], s1[k], s2[k], s3[k], s4[k], s5[k], s6[k], s7[k]};
    } else {
      x = block[i];
    }
#pragma GCC unroll 4
    for (std::size_t g = 0; g < G; ++g) {
      // Same operations as biquadStep (sos_kernel.h), lane by lane.
      const Vec8 y = b0[g] * x + z0[g];
      z0[g] = (b1[g] * x + z1[g]) - a1[g] * y;
      z1[g] = b2[g] * x - a2[g] * y;
      x = y;
    }
    if constexpr (kScatter) {
      d0[k] = x[0]; d1[k] = x[1]; d2[k] = x[2]; d3[k] = x[3];
      d4[k] = x[4]; d5[k] = x[5]; d6[k] = x[6]; d7[k] = x[7];
    } else {
      block[i] = x;
    }
  }
  for (std::size_t g = 0; g < G; ++g) {
    __builtin_memcpy(state + (g * 2 + 0) * kLanes, &z0[g], sizeof(Vec8));
    __builtin_memcpy(state + (g * 2 + 1) * kLanes, &z1[g], sizeof(Vec8));
  }
}

template <bool kGather, bool kScatter>
[[gnu::always_inline]] inline void cascadeGroupOfSize(std::size_t size,
                                                      const SosSection* sections,
                                                      double* state, const Lanes& lanes,
                                                      std::ptrdiff_t stride, Vec8* block,
                                                      std::size_t n) {
  switch (size) {
    case 1: cascadeGroup<1, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    case 2: cascadeGroup<2, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    case 3: cascadeGroup<3, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    default: cascadeGroup<4, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

[[gnu::always_inline]] inline void cascadeGeneric(const Sos& sos, LaneState& state, int channels,
                                                  const double* const* src, double* const* dst,
                                                  std::ptrdiff_t stride, std::size_t count) {
  assert(channels >= 1 && channels <= kLanes);
  const std::size_t n_sections = sos.size();
  const std::size_t n_groups = (n_sections + kMaxGroup - 1) / kMaxGroup;
  alignas(64) Vec8 block[kBlock];
  const std::ptrdiff_t lane_end = stride > 0 ? 0 : static_cast<std::ptrdiff_t>(kBlock) - 1;
  for (std::size_t done = 0; done < count; done += kBlock) {
    const std::size_t n = std::min(kBlock, count - done);
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(done) * stride;
    Lanes lanes;
    for (int c = 0; c < kLanes; ++c) {
      const bool used = c < channels;
      lanes.src[c] = used ? src[c] + offset : kZeroLane + lane_end;
      lanes.dst[c] = used ? dst[c] + offset : t_discardedLane + lane_end;
    }
    const SosSection* sections = sos.sections.data();
    double* group_state = state.lanes.data();
    std::size_t left = n_sections;
    for (std::size_t g = 0; g < n_groups; ++g) {
      const bool gather = g == 0;
      const bool scatter = g + 1 == n_groups;
      // Groups as even as possible (10 sections: 4 + 3 + 3).
      const std::size_t size = (left + (n_groups - g) - 1) / (n_groups - g);
      left -= size;
      if (gather && scatter) {
        cascadeGroupOfSize<true, true>(size, sections, group_state, lanes, stride, block, n);
      } else if (gather) {
        cascadeGroupOfSize<true, false>(size, sections, group_state, lanes, stride, block, n);
      } else if (scatter) {
        cascadeGroupOfSize<false, true>(size, sections, group_state, lanes, stride, block, n);
      } else {
        cascadeGroupOfSize<false, false>(size, sections, group_state, lanes, stride, block, n);
      }
      sections += size;
      group_state += size * 2 * kLanes;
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
    // GESTE_DSP_ISA=generic|avx2 caps the choice, for benchmarks that compare the variants
    // (the results are the same bits whichever runs).
    const char* cap = std::getenv("GESTE_DSP_ISA");
    const std::string_view wanted = cap != nullptr ? cap : "";
    if (wanted != "generic" && wanted != "avx2" && isaAvailable(Isa::kAvx512)) {
      return Isa::kAvx512;
    }
    if (wanted != "generic" && isaAvailable(Isa::kAvx2)) return Isa::kAvx2;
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
