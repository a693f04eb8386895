#include "core/dsp/sos_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dsp/butterworth.h"
#include "dsp_test_support.h"

namespace geste::dsp {
namespace {

using testing::doubles;
using testing::loadGolden;
using testing::maxAbsDiff;
using testing::rangeOf;
using testing::sosFromJson;

using testing::design;

std::vector<double> noise(std::mt19937& prng, std::size_t n, double offset) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = offset + normal(prng);
  return v;
}

SosState stateFromJson(const nlohmann::json& rows) {
  SosState s;
  for (const auto& r : rows) s.push_back({r[0].get<double>(), r[1].get<double>()});
  return s;
}

void expectStateNear(const SosState& got, const SosState& expected, double tol) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t s = 0; s < got.size(); ++s) {
    EXPECT_NEAR(got[s][0], expected[s][0], tol) << "section " << s;
    EXPECT_NEAR(got[s][1], expected[s][1], tol) << "section " << s;
  }
}

TEST(SosFilter, MatchesScipySosfiltWithSteadyStartAndFinalState) {
  const auto golden = loadGolden("sosfiltfilt.json");
  ASSERT_EQ(golden["sosfilt"].size(), 3u);
  for (const auto& c : golden["sosfilt"]) {
    SosFilter filter(sosFromJson(c["sos"]));
    ASSERT_TRUE(filter.setState(stateFromJson(c["zi"])).ok());
    const std::vector<double> x = doubles(c["x"]);
    std::vector<double> y(x.size());
    filter.process(x, y);
    const double tol = 1e-9 * rangeOf(x);
    EXPECT_LE(maxAbsDiff(y, doubles(c["y_zi"])), tol) << c["type"];
    expectStateNear(filter.state(), stateFromJson(c["zf_zi"]), tol);
  }
}

TEST(SosFilter, MatchesScipySosfiltFromZeroState) {
  const auto golden = loadGolden("sosfiltfilt.json");
  for (const auto& c : golden["sosfilt"]) {
    SosFilter filter(sosFromJson(c["sos"]));  // starts at zero, like scipy without zi
    const std::vector<double> x = doubles(c["x"]);
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = filter.process(x[i]);
    const double tol = 1e-9 * rangeOf(x);
    EXPECT_LE(maxAbsDiff(y, doubles(c["y_zero"])), tol) << c["type"];
    expectStateNear(filter.state(), stateFromJson(c["zf_zero"]), tol);
  }
}

TEST(SosFilter, SavedAndRestoredStateContinuesBitForBit) {
  std::mt19937 prng(42);
  std::uniform_int_distribution<std::size_t> cut_at(0, 3000);
  for (int trial = 0; trial < 40; ++trial) {
    const Sos sos = design(trial % 2 == 0 ? FilterType::kLowPass : FilterType::kBandPass,
                           1 + trial % 10, 3.0, 20.0, 200.0);
    const std::vector<double> x = noise(prng, 3000, 2.5);
    SosFilter whole(sos);
    std::vector<double> expected(x.size());
    whole.process(x, expected);

    // Stop anywhere, keep only the state, rebuild a filter from scratch and go on.
    const std::size_t cut = cut_at(prng);
    SosFilter first(sos);
    std::vector<double> got(x.size());
    first.process(std::span(x).first(cut), std::span(got).first(cut));
    const SosState saved = first.state();
    SosFilter second(sos);
    ASSERT_TRUE(second.setState(saved).ok());
    second.process(std::span(x).subspan(cut), std::span(got).subspan(cut));
    ASSERT_EQ(got, expected) << "cut at " << cut;
    EXPECT_EQ(second.state(), whole.state());
  }
}

TEST(SosFilter, SampleBySampleEqualsBlocksBitForBit) {
  std::mt19937 prng(42);
  const Sos sos = design(FilterType::kBandStop, 4, 8.0, 12.0, 100.0);
  const std::vector<double> x = noise(prng, 5000, -1.0);
  SosFilter one(sos);
  SosFilter block(sos);
  std::vector<double> y_one(x.size());
  std::vector<double> y_block(x);
  for (std::size_t i = 0; i < x.size(); ++i) y_one[i] = one.process(x[i]);
  block.process(y_block);  // in place
  EXPECT_EQ(y_one, y_block);
  EXPECT_EQ(one.state(), block.state());
}

TEST(SosFilter, SetStateRefusesAWrongShapeOrNonFiniteValuesAndKeepsTheOldState) {
  SosFilter filter(design(FilterType::kLowPass, 5, 2.0, 0.0, 100.0));
  filter.process(1.0);
  const SosState before = filter.state();
  Status wrong_size = filter.setState(SosState(2, {0.0, 0.0}));
  ASSERT_FALSE(wrong_size.ok());
  EXPECT_NE(wrong_size.error().message.find("2 sections, the filter 3"), std::string::npos);
  SosState bad = before;
  bad[1][0] = std::nan("");
  EXPECT_FALSE(filter.setState(bad).ok());
  EXPECT_EQ(filter.state(), before);
}

TEST(SosFilter, SteadyStateStartShowsNoTransientOnAConstant) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> level(-5.0, 5.0);
  for (int order = 1; order <= 10; ++order) {
    for (FilterType type : {FilterType::kLowPass, FilterType::kHighPass, FilterType::kBandStop}) {
      const Sos sos = design(type, order, 5.0, 15.0, 100.0);
      const double dc_gain = std::abs(frequencyResponse(sos, 0.0, 100.0));
      const double v = level(prng);
      SosFilter filter(sos);
      filter.resetToSteadyState(v);
      for (int i = 0; i < 200; ++i) {
        ASSERT_NEAR(filter.process(v), dc_gain * v, 1e-9) << toString(type) << " " << order;
      }
    }
  }
}

TEST(SosFilter, ImpulseResponseDecaysAndStepSettlesToTheDcGain) {
  std::mt19937 prng(42);
  std::uniform_int_distribution<int> order(1, 10);
  std::uniform_real_distribution<double> cutoff(0.5, 45.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Sos sos = design(FilterType::kLowPass, order(prng), cutoff(prng), 0.0, 100.0);
    SosFilter impulse(sos);
    double energy_late = 0.0;
    double y = impulse.process(1.0);
    for (int i = 1; i < 20000; ++i) {
      y = impulse.process(0.0);
      if (i > 15000) energy_late += y * y;
    }
    EXPECT_LT(energy_late, 1e-20);
    SosFilter step(sos);
    double last = 0.0;
    for (int i = 0; i < 20000; ++i) last = step.process(1.0);
    EXPECT_NEAR(last, 1.0, 1e-9);
  }
}

TEST(SosFilter, ResetReturnsToZeroStateAndAnEmptyFilterPassesThrough) {
  SosFilter filter(design(FilterType::kHighPass, 2, 1.0, 0.0, 50.0));
  const double first = filter.process(3.0);
  filter.process(-2.0);
  filter.reset();
  EXPECT_EQ(filter.process(3.0), first);
  SosFilter identity;
  EXPECT_EQ(identity.process(1.25), 1.25);
  std::vector<double> v{1.0, 2.0, 3.0};
  identity.process(v);
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.0, 3.0}));
}

}  // namespace
}  // namespace geste::dsp
