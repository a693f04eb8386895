// The time rules of the LVM reader on numbers alone: printed precision, the uniformity test,
// and segments whose time restarts or pauses.

#include "core/io/lvm_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace geste::io::lvm {
namespace {

TEST(LvmTime, PrintedQuantum) {
  EXPECT_DOUBLE_EQ(printedQuantum("0.001000", '.'), 1e-6);
  EXPECT_DOUBLE_EQ(printedQuantum("1.953125E-5", '.'), 1e-11);
  EXPECT_DOUBLE_EQ(printedQuantum("-3,5", ','), 0.1);
  EXPECT_DOUBLE_EQ(printedQuantum("3", '.'), 1.0);
  EXPECT_DOUBLE_EQ(printedQuantum("2e3", '.'), 1000.0);
  EXPECT_TRUE(std::isfinite(printedQuantum("1e99999999999", '.')));
}

// Times of a 25.6 kHz acquisition printed with six decimals, as LabVIEW writes an X column:
// each off by up to 0.5e-6 s, and the end-to-end fit off by as much again at the far end, so
// they are uniform within one printed quantum (1e-6 s); the header's exact step wins.
TEST(LvmTime, RoundedTimesAreUniformWithinOnePrintedQuantum) {
  const double step = 1.0 / 25600.0;
  std::vector<double> times;
  for (int i = 0; i < 5000; ++i) times.push_back(std::round(i * step * 1e6) / 1e6);
  const double quantum = printedQuantum("0.000039", '.');
  const auto fitted = uniformStep(times, quantum, std::nullopt);
  ASSERT_TRUE(fitted.has_value());
  EXPECT_NEAR(*fitted, step, 1e-10);
  EXPECT_EQ(*uniformStep(times, quantum, step), step);
  // Half a quantum is too tight for the fit, and a fifth too tight even for the exact step:
  // the test is not vacuous.
  EXPECT_FALSE(uniformStep(times, 0.5 * quantum, std::nullopt).has_value());
  EXPECT_FALSE(uniformStep(times, 0.2 * quantum, step).has_value());
}

TEST(LvmTime, JitteredTimesAreNotUniform) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> jitter(-0.3e-3, 0.3e-3);
  std::vector<double> times;
  for (int i = 0; i < 200; ++i) times.push_back(i * 0.01 + (i > 0 ? jitter(prng) : 0.0));
  EXPECT_FALSE(uniformStep(times, 0.5e-6, 0.01).has_value());
  EXPECT_EQ(*uniformStep({2.0}, 0.0, 0.25), 0.25);
  EXPECT_FALSE(uniformStep({2.0}, 0.0, std::nullopt).has_value());
}

TEST(LvmTime, ImpliedTimeOverSegments) {
  std::vector<std::string> warnings;
  const std::vector<SegmentSpan> spans = {{0, 3, 13}, {3, 2, 30}};
  // Contiguous: one uniform base, no warning.
  TimeBase t = impliedTime(spans, {{0.0, 0.5}, {1.5, 0.5}}, warnings);
  EXPECT_TRUE(t.isUniform());
  EXPECT_EQ(t.size(), 5u);
  EXPECT_TRUE(warnings.empty());
  // Restart at 0: shifted to 1.5, uniform, one warning naming segment 2 and its line.
  t = impliedTime(spans, {{0.0, 0.5}, {0.0, 0.5}}, warnings);
  EXPECT_TRUE(t.isUniform());
  EXPECT_DOUBLE_EQ(t.at(3), 1.5);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("segment 2 (line 30)"), std::string::npos) << warnings[0];
  // A pause: kept as given, explicit times.
  warnings.clear();
  t = impliedTime(spans, {{0.0, 0.5}, {10.0, 0.5}}, warnings);
  EXPECT_FALSE(t.isUniform());
  EXPECT_EQ(t.explicitTimesS(), (std::vector<double>{0.0, 0.5, 1.0, 10.0, 10.5}));
  EXPECT_TRUE(warnings.empty());
  // Another step in segment 2: explicit, still increasing.
  t = impliedTime(spans, {{0.0, 0.5}, {1.5, 0.25}}, warnings);
  EXPECT_EQ(t.explicitTimesS(), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 1.75}));
}

TEST(LvmTime, ColumnTimeShiftsARestartingSegment) {
  std::vector<std::string> warnings;
  const std::vector<SegmentSpan> spans = {{0, 3, 13}, {3, 3, 40}};
  auto t = columnTime({0.0, 0.1, 0.2, 0.0, 0.1, 0.2}, 0.05, spans, 0.1, warnings);
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE(t->isUniform());
  EXPECT_DOUBLE_EQ(t->at(5), 0.5);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("line 40"), std::string::npos);
}

TEST(LvmTime, ColumnTimeCannotContinueASingleRowRestartWithoutAStep) {
  std::vector<std::string> warnings;
  auto t = columnTime({5.0, 1.0}, 0.0, {{0, 1, 13}, {1, 1, 20}}, std::nullopt, warnings);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().line, 20u);
  auto with_step = columnTime({5.0, 1.0}, 0.0, {{0, 1, 13}, {1, 1, 20}}, 0.5, warnings);
  ASSERT_TRUE(with_step.ok());
  EXPECT_DOUBLE_EQ(with_step->at(1), 5.5);
}

}  // namespace
}  // namespace geste::io::lvm
