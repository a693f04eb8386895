#include "core/fusion/low_pass.h"

#include <gtest/gtest.h>

#include "core/dsp/butterworth.h"

namespace geste::fusion {
namespace {

// The closed form equals dsp's scipy-equivalent design at fc = √2 / (2π τ).
TEST(LowPass, CoefficientsAreTheSecondOrderButterworth) {
  for (const auto& [tau, rate] : {std::pair{3.0, 285.714}, std::pair{0.5, 100.0},
                                  std::pair{0.05, 1000.0}, std::pair{9.0, 50.0}}) {
    const LowPassCoefficients c = LowPassCoefficients::design(tau, 1.0 / rate);
    dsp::ButterworthSpec spec;
    spec.order = 2;
    spec.cutoff_hz = std::sqrt(2.0) / (2.0 * M_PI * tau);
    spec.sample_rate_hz = rate;
    auto sos = dsp::designButterworth(spec);
    ASSERT_TRUE(sos.ok());
    ASSERT_EQ(sos->sections.size(), 1u);
    const auto& s = sos->sections[0];
    EXPECT_NEAR(c.b0, s.b0, 1e-15 + 1e-12 * c.b0) << tau;
    EXPECT_NEAR(c.b1, s.b1, 1e-15 + 1e-12 * c.b1) << tau;
    EXPECT_NEAR(c.b2, s.b2, 1e-15 + 1e-12 * c.b2) << tau;
    EXPECT_NEAR(c.a1, s.a1, 1e-13) << tau;
    EXPECT_NEAR(c.a2, s.a2, 1e-13) << tau;
  }
}

// First tau seconds: the running mean; then no jump, and a constant input stays constant.
TEST(LowPass, AveragesThenRunsFromTheMeansSteadyState) {
  const LowPassCoefficients c = LowPassCoefficients::design(0.1, 0.01);  // 10 samples averaged
  LowPassState<1> s;
  double sum = 0.0;
  for (int i = 1; i <= 10; ++i) {
    sum += i;
    const double y = lowPassStep<1>(c, &s, {static_cast<double>(i)})[0];
    EXPECT_DOUBLE_EQ(y, sum / i);
  }
  EXPECT_FALSE(s.averaging);
  // From the mean 5.5, a constant 5.5 input gives 5.5 for ever.
  for (int i = 0; i < 100; ++i) EXPECT_NEAR(lowPassStep<1>(c, &s, {5.5})[0], 5.5, 1e-12);
}

}  // namespace
}  // namespace geste::fusion
