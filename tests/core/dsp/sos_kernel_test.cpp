#include "core/dsp/sos_kernel.h"

#include <gtest/gtest.h>

#include <random>

#include "core/dsp/butterworth.h"

namespace geste::dsp::detail {
namespace {

// Every instruction-set variant of the kernel, forwards and backwards, gives the bits of the
// scalar biquadStep, for any number of sections (the groups of 1..4 sections in registers).
TEST(SosKernel, EveryInstructionSetGivesTheScalarBits) {
  std::mt19937 prng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int order = 1; order <= 10; ++order) {
    ButterworthSpec spec;
    spec.type = FilterType::kBandPass;
    spec.order = order;
    spec.low_hz = 2.0;
    spec.high_hz = 9.0;
    spec.sample_rate_hz = 100.0;
    Result<Sos> sos = designButterworth(spec);
    ASSERT_TRUE(sos.ok());
    const int channels = 1 + order % kLanes;
    const std::size_t n = 1000 + static_cast<std::size_t>(order) * 37;  // not whole blocks
    std::vector<std::vector<double>> x(channels, std::vector<double>(n));
    for (auto& ch : x) {
      for (double& v : ch) v = normal(prng);
    }
    // Reference: scalar, each channel from its own random initial state.
    std::vector<SosState> start(channels, SosState(sos->size()));
    std::vector<std::vector<double>> expected = x;
    for (int c = 0; c < channels; ++c) {
      for (auto& pair : start[c]) pair = {normal(prng), normal(prng)};
      SosState z = start[c];
      for (std::size_t i = n; i-- > 0;) {  // backwards
        double v = x[c][i];
        for (std::size_t s = 0; s < sos->size(); ++s) {
          v = biquadStep(sos->sections[s], z[s][0], z[s][1], v);
        }
        expected[c][i] = v;
      }
    }
    for (Isa isa : {Isa::kGeneric, Isa::kAvx2, Isa::kAvx512}) {
      if (!isaAvailable(isa)) continue;
      LaneState state(sos->size());
      for (int c = 0; c < channels; ++c) {
        for (std::size_t s = 0; s < sos->size(); ++s) {
          state.at(s, 0, c) = start[c][s][0];
          state.at(s, 1, c) = start[c][s][1];
        }
      }
      std::vector<std::vector<double>> y(channels, std::vector<double>(n));
      std::vector<const double*> src;
      std::vector<double*> dst;
      for (int c = 0; c < channels; ++c) {
        src.push_back(x[c].data() + n - 1);
        dst.push_back(y[c].data() + n - 1);
      }
      runCascadeWith(isa, *sos, state, channels, src.data(), dst.data(), -1, n);
      for (int c = 0; c < channels; ++c) {
        ASSERT_EQ(y[c], expected[c]) << "isa " << static_cast<int>(isa) << " order " << order
                                     << " channel " << c;
      }
    }
  }
}

TEST(SosKernel, ReportsWhichInstructionSetsItCanUse) {
  EXPECT_TRUE(isaAvailable(Isa::kGeneric));
  EXPECT_TRUE(isaAvailable(bestIsa()));
  std::printf("best kernel: %s\n", bestIsa() == Isa::kAvx512 ? "avx512f"
                                   : bestIsa() == Isa::kAvx2 ? "avx2"
                                                             : "generic");
}

}  // namespace
}  // namespace geste::dsp::detail
