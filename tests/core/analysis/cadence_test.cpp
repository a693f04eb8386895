// Cadence: known sines, cycles of known and varying durations, a harmonic-rich cycle (the
// simulator's guided lifts, whose spectrum peaks at a harmonic), the shaker table, and the
// scalar signal choices.

#include "core/analysis/cadence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis_test_support.h"

namespace geste::analysis {
namespace {

TEST(Cadence, NoisySineGivesItsFrequencyAndEveryCycle) {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (double f : {0.7, 1.7, 3.3}) {
    const double fs = 200.0;
    std::vector<double> x(static_cast<std::size_t>(30.0 * fs));
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = 9.81 + std::sin(2 * kPi * f * i / fs + 0.3) + noise(prng);
    }
    auto c = analyzeCadence(x, fs);
    ASSERT_TRUE(c.ok()) << c.error().toString();
    // Welch's resolution is fs / nperseg = 0.05 Hz; the parabola refines it to a few mHz.
    EXPECT_NEAR(c->dominant_frequency_hz, f, 0.01) << f;
    EXPECT_NEAR(c->cycle_frequency_hz, f, 0.002 * f) << f;
    EXPECT_NEAR(c->autocorrelation_period_s, 1.0 / f, 0.01 / f) << f;
    EXPECT_GT(c->autocorrelation_peak, 0.7);
    // 30 s hold 30·f cycles; the first and last are partial.
    EXPECT_NEAR(static_cast<double>(c->cycle_durations_s.size()), std::floor(30.0 * f) - 1.0, 1.0);
    // Each cycle: the noise (σ = 0.3 for an amplitude of 1) left in the band f/4..4f moves a
    // crossing by σ_band / (2π f), so a duration by √2 of that; 5 of those σ.
    const double sigma_band = 0.3 * std::sqrt((4.0 - 0.25) * f / (fs / 2.0));
    const double tolerance = 5.0 * std::sqrt(2.0) * sigma_band / (2 * kPi * f);
    for (double d : c->cycle_durations_s) EXPECT_NEAR(d, 1.0 / f, tolerance) << f;
    EXPECT_NEAR(c->mean_cycle_s, 1.0 / f, 0.002 / f);
    EXPECT_EQ(c->rejected_cycles, 0u);
  }
}

TEST(Cadence, VaryingCycleDurationsAreMeasuredOneByOne) {
  // 25 cycles of random durations 0.9–1.1 s (a rower's strokes): phase rising linearly by 2π
  // within each cycle, so the cycle boundaries are the rising zero crossings of sin(phase).
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> duration(0.9, 1.1);
  std::normal_distribution<double> noise(0.0, 0.1);
  const double fs = 200.0;
  std::vector<double> boundaries = {0.5};
  for (int i = 0; i < 25; ++i) boundaries.push_back(boundaries.back() + duration(prng));
  const double end_s = boundaries.back() + 0.5;
  std::vector<double> x;
  std::size_t cycle = 0;
  for (std::size_t i = 0; static_cast<double>(i) / fs < end_s; ++i) {
    const double t = static_cast<double>(i) / fs;
    while (cycle + 1 < boundaries.size() && t >= boundaries[cycle + 1]) ++cycle;
    double phase = 0.0;
    if (t < boundaries.front()) {
      phase = 2 * kPi * (t - boundaries.front());  // a lead-in at 1 Hz
    } else if (t >= boundaries.back()) {
      phase = 2 * kPi * (t - boundaries.back());
    } else {
      phase = 2 * kPi * (t - boundaries[cycle]) / (boundaries[cycle + 1] - boundaries[cycle]);
    }
    x.push_back(std::sin(phase) + noise(prng));
  }
  auto c = analyzeCadence(x, fs);
  ASSERT_TRUE(c.ok()) << c.error().toString();
  ASSERT_EQ(c->cycle_durations_s.size(), 25u);
  for (std::size_t i = 0; i < 25; ++i) {
    // Within 25 ms (2.5 % of a period): the band-pass blends cycles whose lengths jump by up
    // to 20 % from one to the next (measured worst: 19 ms; one octave each side: 50 ms).
    EXPECT_NEAR(c->cycle_durations_s[i], boundaries[i + 1] - boundaries[i], 0.025) << i;
    EXPECT_NEAR(c->cycle_starts_s[i], boundaries[i], 0.025) << i;
  }
  EXPECT_NEAR(c->mean_cycle_s, (boundaries.back() - boundaries.front()) / 25.0, 0.002);
  EXPECT_NEAR(c->autocorrelation_period_s, c->mean_cycle_s, 0.05);
  EXPECT_GT(c->std_cycle_s, 0.03);  // the spread is seen, not averaged away
}

TEST(Cadence, GuidedLiftsGiveTheRepetitionNotAHarmonic) {
  // The lifting scenario: reps of 3 s (1.5 s up, 1.5 s down) separated by 2 s pauses, so a
  // cycle of 5 s. The acceleration of a minimum-jerk move has most of its energy near
  // 1/1.5 Hz, far above 0.2 Hz: Welch's strongest line is a harmonic, the autocorrelation
  // finds the repetition.
  sim::ScenarioOptions options = testing::scenario(sim::Scenario::kLifting, 5);
  options.lifting.reps = 8;
  auto s = testing::simulateCalibrated(options);
  ASSERT_TRUE(s);
  const auto x = cadenceSignal(s->series.acc_sensor_mps2, CadenceSignal::kPrincipalAxis);
  auto c = analyzeCadence(x, s->sim.truth.rate_hz);
  ASSERT_TRUE(c.ok()) << c.error().toString();
  EXPECT_GT(c->dominant_frequency_hz, 0.3);
  EXPECT_NEAR(c->autocorrelation_period_s, 5.0, 0.05);
  EXPECT_NEAR(c->cycle_frequency_hz, 0.2, 0.002);
  ASSERT_GE(c->cycle_durations_s.size(), 6u);
  for (double d : c->cycle_durations_s) EXPECT_NEAR(d, 5.0, 0.05);
}

TEST(Cadence, ShakerTableFrequency) {
  sim::ScenarioOptions options = testing::scenario(sim::Scenario::kShaker, 2);
  options.shaker.frequency_hz = 4.0;
  options.shaker.amplitude_mps2 = 0.5;
  options.shaker.duration_s = 10.0;
  auto s = testing::simulateCalibrated(options);
  ASSERT_TRUE(s);
  for (CadenceSignal signal : {CadenceSignal::kPrincipalAxis, CadenceSignal::kZ, CadenceSignal::kNorm}) {
    auto c = analyzeCadence(cadenceSignal(s->series.acc_sensor_mps2, signal), 200.0);
    ASSERT_TRUE(c.ok()) << cadenceSignalName(signal);
    EXPECT_NEAR(c->dominant_frequency_hz, 4.0, 0.02) << cadenceSignalName(signal);
    EXPECT_NEAR(c->cycle_frequency_hz, 4.0, 0.01) << cadenceSignalName(signal);
    EXPECT_NEAR(static_cast<double>(c->cycle_durations_s.size()), 38.0, 2.0);
  }
}

TEST(Cadence, LongPausesAreNotCycles) {
  // 1 Hz strokes, a 4 s rest in the middle: the interval across the rest is not a cycle.
  const double fs = 100.0;
  std::vector<double> x;
  for (std::size_t i = 0; i < 2400; ++i) {
    const double t = static_cast<double>(i) / fs;
    x.push_back(t >= 10.0 && t < 14.0 ? 0.0 : std::sin(2 * kPi * t));
  }
  auto c = analyzeCadence(x, fs);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->cycle_frequency_hz, 1.0, 0.01);
  EXPECT_EQ(c->rejected_cycles, 1u);
  for (double d : c->cycle_durations_s) EXPECT_NEAR(d, 1.0, 0.03);
  CadenceOptions keep_all;
  keep_all.max_cycle_deviation = 0.0;
  auto all = analyzeCadence(x, fs, keep_all);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->rejected_cycles, 0u);
  EXPECT_EQ(all->cycle_durations_s.size(), c->cycle_durations_s.size() + 1);
}

TEST(Cadence, SignalChoices) {
  // Motion along u = (1, 2, 2)/3 on top of gravity along z.
  const Vec3 u = Vec3(1, 2, 2) / 3.0;
  std::vector<Vec3> series;
  for (int i = 0; i < 500; ++i) {
    series.push_back(Vec3(0, 0, 9.81) + 0.7 * std::sin(0.05 * i) * u);
  }
  const auto principal = cadenceSignal(series, CadenceSignal::kPrincipalAxis);
  const auto x = cadenceSignal(series, CadenceSignal::kX);
  const auto norm = cadenceSignal(series, CadenceSignal::kNorm);
  for (int i = 0; i < 500; ++i) {
    // The axis is ±u (its largest component made positive: +u) and the projection keeps the
    // constant part u·g.
    EXPECT_NEAR(principal[i], series[i].dot(u), 1e-9);
    EXPECT_DOUBLE_EQ(x[i], series[i].x());
    EXPECT_DOUBLE_EQ(norm[i], series[i].norm());
  }
  EXPECT_EQ(parseCadenceSignal("principal-axis").value(), CadenceSignal::kPrincipalAxis);
  EXPECT_EQ(parseCadenceSignal("z").value(), CadenceSignal::kZ);
  EXPECT_EQ(parseCadenceSignal("w").error().kind, ErrorKind::kUsage);
  EXPECT_TRUE(cadenceSignal({}, CadenceSignal::kPrincipalAxis).empty());
}

TEST(Cadence, RefusesWhatHasNoCadence) {
  const std::vector<double> constant(4000, 1.0);
  EXPECT_FALSE(analyzeCadence(constant, 100.0).ok());
  std::vector<double> short_signal(30);
  for (std::size_t i = 0; i < 30; ++i) short_signal[i] = std::sin(0.3 * i);
  EXPECT_FALSE(analyzeCadence(short_signal, 100.0).ok());
  std::vector<double> x(4000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * i);
  CadenceOptions bad;
  bad.min_frequency_hz = 5.0;
  bad.max_frequency_hz = 2.0;
  EXPECT_EQ(analyzeCadence(x, 100.0, bad).error().kind, ErrorKind::kUsage);
  CadenceOptions above;
  above.min_frequency_hz = 60.0;
  above.max_frequency_hz = 80.0;
  EXPECT_FALSE(analyzeCadence(x, 100.0, above).ok());  // above Nyquist at 100 Hz
  EXPECT_FALSE(analyzeCadence(x, -1.0).ok());
}

}  // namespace
}  // namespace geste::analysis
