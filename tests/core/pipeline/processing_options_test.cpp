// ProcessingOptions::isValid says why a run cannot be made; process() refuses such options
// as usage errors before reading anything; progress is monotone, ends at 1, and every step
// honours a cancel.

#include <gtest/gtest.h>

#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

std::string why(const ProcessingOptions& o) {
  std::string reason;
  EXPECT_FALSE(o.isValid(&reason));
  return reason;
}

TEST(ProcessingOptions, DefaultsAreInterfacesMd) {
  ProcessingOptions o;
  EXPECT_EQ(o.method, attitude::StaticMethod::kTriad);
  EXPECT_EQ(o.filter.order, 5);
  EXPECT_TRUE(o.filter.zero_phase);
  EXPECT_EQ(o.filter.lowpass_hz, 0.0);
  EXPECT_FALSE(o.earth.site.has_value());
  EXPECT_EQ(o.dynamic.min_static_s, 0.5);
  EXPECT_EQ(o.profile.name, "medallion");
  // The medallion's voltages need a calibration; a generic sensor does not.
  EXPECT_NE(why(o).find("calibration"), std::string::npos);
  o.calibration = Calibration{};
  EXPECT_TRUE(o.isValid(nullptr));
  EXPECT_TRUE(testing::genericOptions().isValid(nullptr));
}

TEST(ProcessingOptions, EachBadFieldIsNamed) {
  auto base = [] { return testing::genericOptions(); };
  ProcessingOptions o = base();
  o.north = earth::NorthReference::kTrue;
  EXPECT_NE(why(o).find("{site LAT,LON[,ALT_M[,DATE]]}"), std::string::npos);
  o = base();
  o.filter.order = 11;
  EXPECT_NE(why(o).find("order"), std::string::npos);
  o = base();
  o.filter.lowpass_hz = -1.0;
  EXPECT_NE(why(o).find("low-pass"), std::string::npos);
  o = base();
  o.filter.prefilter_hz = std::nan("");
  EXPECT_NE(why(o).find("prefilter"), std::string::npos);
  o = base();
  o.mass_kg = 0.0;
  EXPECT_NE(why(o).find("mass"), std::string::npos);
  o = base();
  o.dynamic.min_field_projection = 1.5;
  EXPECT_NE(why(o).find("dynamic mode"), std::string::npos);
  o = base();
  o.dynamic.static_until_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(why(o).find("static interval"), std::string::npos);
  o = base();
  o.earth.gravity_mps2 = -9.81;
  EXPECT_FALSE(o.isValid(nullptr));
  o = base();
  o.static_periods.window_s = 0.0;
  EXPECT_NE(why(o).find("still periods"), std::string::npos);
  o = base();
  o.confidence.moving_threshold_mps2 = -1.0;
  EXPECT_FALSE(o.isValid(nullptr));
}

TEST(ProcessingOptions, InvalidOptionsAreAUsageErrorBeforeAnyWork) {
  const sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kStatic, 6, 2007);
  ProcessingOptions o;  // medallion without calibration
  bool called = false;
  o.progress = [&](double) { return called = true; };
  auto r = process(s.session, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  EXPECT_FALSE(called);
}

TEST(ProcessingOptions, MissingChannelsAndEntriesAreInputErrors) {
  sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kStatic, 6, 2007);
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  o.calibration->magnetometer.reset();
  auto r = process(s.session, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  EXPECT_NE(r.error().message.find("magnetometer"), std::string::npos);
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  std::erase_if(s.session.channels, [](const Channel& c) { return c.name == "hz"; });
  r = process(s.session, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("missing channels hz"), std::string::npos);
  s.session.channels.clear();
  s.session.time = TimeBase::uniform(200.0, 0.0, 2);
  r = process(s.session, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("at least 3"), std::string::npos);
}

class ProgressAndCancel : public ::testing::TestWithParam<Mode> {};

TEST_P(ProgressAndCancel, ProgressIsMonotoneAndEveryStepCancels) {
  const bool dynamic = GetParam() == Mode::kDynamic;
  const sim::SimulatedSession s = testing::simulateScenario(
      dynamic ? sim::Scenario::kDynamicZ : sim::Scenario::kStatic, 7, 2007);
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  o.mode = GetParam();
  o.filter.lowpass_hz = 2.0;
  o.filter.prefilter_hz = 20.0;
  std::vector<double> seen;
  o.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  auto r = process(s.session, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_GE(seen.size(), 6u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i], seen[i - 1]) << i;
    EXPECT_LE(seen[i], 1.0);
  }
  // Cancel at each call in turn: every one is honoured, nothing is returned.
  for (std::size_t stop = 0; stop < seen.size(); ++stop) {
    std::size_t calls = 0;
    o.progress = [&](double) { return calls++ != stop; };
    auto cancelled = process(s.session, o);
    ASSERT_FALSE(cancelled.ok()) << "cancel at call " << stop;
    EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled) << cancelled.error().toString();
    EXPECT_EQ(calls, stop + 1) << "the run went on after the cancel at call " << stop;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, ProgressAndCancel,
                         ::testing::Values(Mode::kStatic, Mode::kDynamic),
                         [](const auto& param_info) {
                           return std::string(modeName(param_info.param));
                         });

}  // namespace
}  // namespace geste::pipeline
