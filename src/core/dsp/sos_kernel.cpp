#include "core/dsp/sos_kernel.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <string_view>

namespace geste::dsp::detail {
namespace {

// Native vectors of doubles: 2 lanes (SSE2, the generic variant), 4 (AVX2), 8 (AVX-512). The
// kernel always runs kLanes = 8 channel lanes, as 8 / width native vectors side by side: a
// 64-byte GNU vector on AVX2 or SSE2 is lowered through the stack (measured 6× slower).
typedef double Vec2 __attribute__((vector_size(16)));  // NOLINT: GNU vector types
typedef double Vec4 __attribute__((vector_size(32)));  // NOLINT
typedef double Vec8 __attribute__((vector_size(64)));  // NOLINT

template <typename V>
constexpr std::size_t kWidth = sizeof(V) / sizeof(double);

// Samples per block: the intermediate block of a cascade longer than one group
// (kBlock × 8 lanes × 8 bytes = 16 KB) stays in L1.
constexpr std::size_t kBlock = 256;
// Sections run together from registers; longer cascades run as successive groups on the
// block. AVX-512 (32 registers) holds 4 sections' 8 state and 20 coefficient vectors; with
// narrower vectors the coefficients are read from L1 as memory operands, which is free.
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

// GCC 12 reports the register arrays of cascadeGroup as "maybe uninitialized" although every
// element is set first (a false positive of its SRA pass).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// By reference: returning a vector by value would change the ABI between variants.
template <typename V>
[[gnu::always_inline]] inline void broadcast(V& out, double v) {
  if constexpr (kWidth<V> == 8) {
    out = V{v, v, v, v, v, v, v, v};
  } else if constexpr (kWidth<V> == 4) {
    out = V{v, v, v, v};
  } else {
    out = V{v, v};
  }
}

// Lanes first .. first + width − 1 at offset k, assembled from scalar loads. Built as a tree
// of halves: written as one 8-element initializer, GCC emits a serial chain of masked
// broadcasts for it (measured 35 % slower on the whole filter).
template <typename V>
[[gnu::always_inline]] inline void gather(V& out, const double* const* s, std::ptrdiff_t k) {
  if constexpr (kWidth<V> == 8) {
    const Vec2 a{s[0][k], s[1][k]};
    const Vec2 b{s[2][k], s[3][k]};
    const Vec2 c{s[4][k], s[5][k]};
    const Vec2 d{s[6][k], s[7][k]};
    const Vec4 ab = __builtin_shufflevector(a, b, 0, 1, 2, 3);
    const Vec4 cd = __builtin_shufflevector(c, d, 0, 1, 2, 3);
    out = __builtin_shufflevector(ab, cd, 0, 1, 2, 3, 4, 5, 6, 7);
  } else if constexpr (kWidth<V> == 4) {
    const Vec2 a{s[0][k], s[1][k]};
    const Vec2 b{s[2][k], s[3][k]};
    out = __builtin_shufflevector(a, b, 0, 1, 2, 3);
  } else {
    out = V{s[0][k], s[1][k]};
  }
}

template <typename V>
[[gnu::always_inline]] inline void scatter(const V& x, double* const* d, std::ptrdiff_t k) {
  for (std::size_t j = 0; j < kWidth<V>; ++j) d[j][k] = x[j];
}

// G sections on n samples, for the 8 lanes held in R = 8 / width vectors of type V.
// kGather: the input comes straight from the channels, else from `block`; kScatter: the output
// goes straight to the channels, else to `block`. Reading and writing the channels inside the
// filter loop lets those loads and stores run in the shadow of the multiply-add latency chain;
// a separate transpose pass before and after (the first version) cost ~40 % more.
template <typename V, std::size_t G, bool kGather, bool kScatter>
[[gnu::always_inline]] inline void cascadeGroup(const SosSection* sections, double* state,
                                                const Lanes& lanes, std::ptrdiff_t stride,
                                                double* block, std::size_t n) {
  constexpr std::size_t W = kWidth<V>;
  constexpr std::size_t R = kLanes / W;
  V b0[G]{}, b1[G]{}, b2[G]{}, a1[G]{}, a2[G]{}, z0[G][R]{}, z1[G][R]{};
  for (std::size_t g = 0; g < G; ++g) {
    broadcast(b0[g], sections[g].b0);
    broadcast(b1[g], sections[g].b1);
    broadcast(b2[g], sections[g].b2);
    broadcast(a1[g], sections[g].a1);
    broadcast(a2[g], sections[g].a2);
    for (std::size_t r = 0; r < R; ++r) {
      __builtin_memcpy(&z0[g][r], state + (g * 2 + 0) * kLanes + r * W, sizeof(V));
      __builtin_memcpy(&z1[g][r], state + (g * 2 + 1) * kLanes + r * W, sizeof(V));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(i) * stride;
    V x[R];
#pragma GCC unroll 4
    for (std::size_t r = 0; r < R; ++r) {
      if constexpr (kGather) {
        gather(x[r], lanes.src + r * W, k);
      } else {
        __builtin_memcpy(&x[r], block + i * kLanes + r * W, sizeof(V));
      }
    }
#pragma GCC unroll 4
    for (std::size_t g = 0; g < G; ++g) {
#pragma GCC unroll 4
      for (std::size_t r = 0; r < R; ++r) {
        // Same operations as biquadStep (sos_kernel.h), lane by lane.
        const V y = b0[g] * x[r] + z0[g][r];
        z0[g][r] = (b1[g] * x[r] + z1[g][r]) - a1[g] * y;
        z1[g][r] = b2[g] * x[r] - a2[g] * y;
        x[r] = y;
      }
    }
#pragma GCC unroll 4
    for (std::size_t r = 0; r < R; ++r) {
      if constexpr (kScatter) {
        scatter(x[r], lanes.dst + r * W, k);
      } else {
        __builtin_memcpy(block + i * kLanes + r * W, &x[r], sizeof(V));
      }
    }
  }
  for (std::size_t g = 0; g < G; ++g) {
    for (std::size_t r = 0; r < R; ++r) {
      __builtin_memcpy(state + (g * 2 + 0) * kLanes + r * W, &z0[g][r], sizeof(V));
      __builtin_memcpy(state + (g * 2 + 1) * kLanes + r * W, &z1[g][r], sizeof(V));
    }
  }
}

template <typename V, bool kGather, bool kScatter>
[[gnu::always_inline]] inline void cascadeGroupOfSize(std::size_t size,
                                                      const SosSection* sections,
                                                      double* state, const Lanes& lanes,
                                                      std::ptrdiff_t stride, double* block,
                                                      std::size_t n) {
  switch (size) {
    case 1: cascadeGroup<V, 1, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    case 2: cascadeGroup<V, 2, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    case 3: cascadeGroup<V, 3, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
    default: cascadeGroup<V, 4, kGather, kScatter>(sections, state, lanes, stride, block, n); break;
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

template <typename V>
[[gnu::always_inline]] inline void cascadeGeneric(const Sos& sos, LaneState& state, int channels,
                                                  const double* const* src, double* const* dst,
                                                  std::ptrdiff_t stride, std::size_t count) {
  assert(channels >= 1 && channels <= kLanes);
  const std::size_t n_sections = sos.size();
  const std::size_t n_groups = (n_sections + kMaxGroup - 1) / kMaxGroup;
  alignas(64) double block[kBlock * kLanes];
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
      const bool gather_input = g == 0;
      const bool scatter_output = g + 1 == n_groups;
      // Groups as even as possible (10 sections: 4 + 3 + 3).
      const std::size_t size = (left + (n_groups - g) - 1) / (n_groups - g);
      left -= size;
      if (gather_input && scatter_output) {
        cascadeGroupOfSize<V, true, true>(size, sections, group_state, lanes, stride, block, n);
      } else if (gather_input) {
        cascadeGroupOfSize<V, true, false>(size, sections, group_state, lanes, stride, block, n);
      } else if (scatter_output) {
        cascadeGroupOfSize<V, false, true>(size, sections, group_state, lanes, stride, block, n);
      } else {
        cascadeGroupOfSize<V, false, false>(size, sections, group_state, lanes, stride, block,
                                            n);
      }
      sections += size;
      group_state += size * 2 * kLanes;
    }
  }
}

void runGeneric(const Sos& sos, LaneState& state, int channels, const double* const* src,
                double* const* dst, std::ptrdiff_t stride, std::size_t count) {
  cascadeGeneric<Vec2>(sos, state, channels, src, dst, stride, count);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GESTE_DSP_X86_VARIANTS 1
__attribute__((target("avx2"))) void runAvx2(const Sos& sos, LaneState& state, int channels,
                                             const double* const* src, double* const* dst,
                                             std::ptrdiff_t stride, std::size_t count) {
  cascadeGeneric<Vec4>(sos, state, channels, src, dst, stride, count);
}

__attribute__((target("avx512f"))) void runAvx512(const Sos& sos, LaneState& state,
                                                  int channels, const double* const* src,
                                                  double* const* dst, std::ptrdiff_t stride,
                                                  std::size_t count) {
  cascadeGeneric<Vec8>(sos, state, channels, src, dst, stride, count);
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
