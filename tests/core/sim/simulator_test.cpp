// The measurement chain: exact inversion through Eq. 3 when every stage is off, ratiometric
// supply, noise figures, quantization, clipping, bandwidth, reproducibility, errors.

#include "core/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/common/math_types.h"
#include "sim_test_support.h"

namespace geste::sim {
namespace {

using testing::channels3;
using testing::idealOptions;
using testing::run;

// The report's Eq. 3 written out here, independently of sensor_model.h.
Vec3 equationThree(const Vec3& v, double vcc, const DiagonalModel& d) {
  Vec3 a;
  for (int k = 0; k < 3; ++k) a[k] = (v[k] - vcc / d.O[k]) / (vcc / d.S[k]);
  return a;
}

TEST(SimulatorChain, IdealChainInvertsExactlyThroughEquationThree) {
  for (Scenario sc : {Scenario::kStatic, Scenario::kCalibration, Scenario::kDynamicZ,
                      Scenario::kArchery, Scenario::kDisturbed, Scenario::kLifting}) {
    ScenarioOptions o = idealOptions(sc);
    o.duration_s = 20.0;
    const SimulatedSession s = run(o);
    ASSERT_EQ(s.truth.series.size(), s.session.rows());
    const DiagonalModel& acc = *s.truth.device.accelerometer.eq3;
    const DiagonalModel& mag = *s.truth.device.magnetometer.eq3;
    double worst_a = 0, worst_h = 0;
    for (std::size_t i = 0; i < s.session.rows(); ++i) {
      const double vcc = s.session.find("vcc")->values[i];
      const Vec3 a = equationThree(channels3(s.session, "ax", "ay", "az", i), vcc, acc);
      const Vec3 h = equationThree(channels3(s.session, "hx", "hy", "hz", i), vcc, mag);
      worst_a = std::max(worst_a, (a - s.truth.series[i].specific_force_sensor_mps2).norm());
      worst_h = std::max(worst_h, (h - s.truth.series[i].field_sensor).norm());
    }
    EXPECT_LT(worst_a, 1e-9) << scenarioName(sc);
    EXPECT_LT(worst_h, 1e-11) << scenarioName(sc);
  }
}

TEST(SimulatorChain, AtRestTheAccelerometerReadsGAndTheFieldIsUnit) {
  ScenarioOptions o = idealOptions(Scenario::kStatic);
  const SimulatedSession s = run(o);
  const DiagonalModel& acc = *s.truth.device.accelerometer.eq3;
  const DiagonalModel& mag = *s.truth.device.magnetometer.eq3;
  int checked = 0;
  for (const HoldTruth& hold : s.truth.holds) {
    for (std::size_t i = 0; i < s.session.rows(); ++i) {
      const double t = s.session.time.at(i);
      if (t < hold.start_s || t > hold.end_s) continue;
      const Vec3 a = equationThree(channels3(s.session, "ax", "ay", "az", i), 5.0, acc);
      const Vec3 h = equationThree(channels3(s.session, "hx", "hy", "hz", i), 5.0, mag);
      EXPECT_NEAR(a.norm(), 9.81, 1e-9);
      EXPECT_NEAR(h.norm(), 1.0, 1e-12);
      // The attitude of the hold maps the reading back onto the references.
      EXPECT_LT((hold.q_sensor_to_earth * a - Vec3(0, 0, 9.81)).norm(), 1e-9);
      EXPECT_LT((hold.q_sensor_to_earth * h - s.truth.field_reference_earth).norm(), 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 7000);
  // Medallion polarity: Ht = (−cos 64°, 0, sin 64°).
  EXPECT_NEAR(s.truth.field_reference_earth.x(), -std::cos(64.0 * kRadPerDeg), 1e-15);
  EXPECT_NEAR(s.truth.field_reference_earth.z(), std::sin(64.0 * kRadPerDeg), 1e-15);
}

TEST(SimulatorChain, FullModelInvertsThroughKAndB) {
  ScenarioOptions o = idealOptions(Scenario::kCalibration);
  o.duration_s = 10.0;
  o.device.full_model = true;
  const SimulatedSession s = run(o);
  const LinearModel& acc = s.truth.device.accelerometer.model;
  ASSERT_FALSE(acc.isDiagonal());
  for (std::size_t i = 0; i < s.session.rows(); i += 7) {
    const Vec3 v = channels3(s.session, "ax", "ay", "az", i);
    const double vcc = s.session.find("vcc")->values[i];
    // A = K (V/Vcc − b), written out.
    const Vec3 a = acc.K * (v / vcc - acc.b);
    EXPECT_LT((a - s.truth.series[i].specific_force_sensor_mps2).norm(), 1e-9);
  }
}

TEST(SimulatorChain, SupplyNoiseCancelsRatiometrically) {
  ScenarioOptions o = idealOptions(Scenario::kStatic);
  o.chain.noise = true;  // only the supply is noisy
  o.chain.accel_noise_V = 0.0;
  o.chain.field_noise_V = 0.0;
  const SimulatedSession s = run(o);
  const DiagonalModel& acc = *s.truth.device.accelerometer.eq3;
  const std::vector<double>& vcc = s.session.find("vcc")->values;
  EXPECT_NEAR(testing::stddev(vcc), 0.2e-3, 0.2e-3 * 0.03);
  for (std::size_t i = 0; i < s.session.rows(); ++i) {
    const Vec3 a = equationThree(channels3(s.session, "ax", "ay", "az", i), vcc[i], acc);
    ASSERT_LT((a - s.truth.series[i].specific_force_sensor_mps2).norm(), 1e-9) << i;
  }
}

ScenarioOptions longStill() {
  ScenarioOptions o;
  o.scenario = Scenario::kStatic;
  o.static_poses.poses = {{10.0, 20.0, 30.0}};
  o.static_poses.hold_s = 100.0;
  o.seed = 99;
  return o;
}

TEST(SimulatorChain, NoiseOfAStillSegmentHasTheReportsSigmas) {
  ScenarioOptions o = longStill();
  o.chain.quantize = false;
  const SimulatedSession s = run(o);
  ASSERT_EQ(s.session.rows(), 20000u);
  const double vcc_sigma = testing::stddev(s.session.find("vcc")->values);
  EXPECT_NEAR(vcc_sigma, 0.2e-3, 0.2e-3 * 0.03);
  EXPECT_NEAR(testing::mean(s.session.find("vcc")->values), 5.0, 1e-5);
  for (const char* name : {"ax", "ay", "az", "hx", "hy", "hz"}) {
    const std::vector<double>& v = s.session.find(name)->values;
    const double own = name[0] == 'a' ? 0.7e-3 : 1.0e-3;
    // The supply's noise rides on top, scaled by the channel's ratio V/Vcc (≈ 0.4-0.7).
    const double ratio = testing::mean(v) / 5.0;
    const double expected = std::hypot(own, ratio * 0.2e-3);
    EXPECT_NEAR(testing::stddev(v), expected, expected * 0.03) << name;
    EXPECT_NEAR(testing::stddev(v), own, own * 0.03) << name;  // "≈ 0.7 mV / 1 mV"
  }
}

TEST(SimulatorChain, QuantizationStepIs20VoltsOver65536) {
  ScenarioOptions o = longStill();
  o.static_poses.hold_s = 10.0;
  const SimulatedSession s = run(o);
  const double lsb = 20.0 / 65536.0;
  EXPECT_EQ(s.truth.chain.lsbV(), lsb);
  for (const Channel& ch : s.session.channels) {
    std::set<double> levels;
    for (double v : ch.values) {
      const double code = v / lsb;
      ASSERT_EQ(code, std::round(code)) << ch.name;
      levels.insert(v);
    }
    // Noise spreads a still channel over several codes, exactly one LSB apart.
    ASSERT_GE(levels.size(), 3u) << ch.name;
    double smallest = 1.0;
    for (auto it = std::next(levels.begin()); it != levels.end(); ++it) {
      smallest = std::min(smallest, *it - *std::prev(it));
    }
    EXPECT_EQ(smallest, lsb) << ch.name;
  }
}

TEST(SimulatorChain, AdcAndSupplyClip) {
  ScenarioOptions o = longStill();
  o.static_poses.hold_s = 1.0;
  o.chain.adc_range_V = 2.0;  // ax (≈ 2.3 V), hy (≈ 3 V) and vcc sit above 2 V
  const SimulatedSession s = run(o);
  const double top = 2.0 - 4.0 / 65536.0;  // the highest code of a ±2 V range
  for (const char* name : {"ax", "hy", "vcc"}) {
    for (double v : s.session.find(name)->values) ASSERT_EQ(v, top) << name;
  }
  // A release shock far beyond ±6 g saturates at the supply rails.
  ScenarioOptions a = idealOptions(Scenario::kArchery);
  a.chain.clip_to_supply = true;
  a.archery.release_peak_acc_mps2 = 200.0;
  const SimulatedSession sa = run(a);
  double hi = 0.0, lo = 5.0;
  for (const char* name : {"ax", "ay", "az"}) {
    for (double v : sa.session.find(name)->values) {
      hi = std::max(hi, v);
      lo = std::min(lo, v);
    }
  }
  EXPECT_EQ(std::max(hi, 5.0 - lo), 5.0);
  EXPECT_LE(hi, 5.0);
  EXPECT_GE(lo, 0.0);
}

// Amplitude of a sine of known frequency by least squares on sin and cos (a lock-in), over
// samples [from, to).
double lockInAmplitude(const std::vector<double>& v, double rate_hz, double f_hz, std::size_t from,
                       std::size_t to) {
  const double m = testing::mean(v, from, to);
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t i = from; i < to; ++i) {
    const double w = 2.0 * kPi * f_hz * static_cast<double>(i) / rate_hz;
    const double s = std::sin(w), c = std::cos(w), y = v[i] - m;
    ss += s * s;
    cc += c * c;
    sc += s * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det;
  const double b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}

TEST(SimulatorChain, BandwidthIsMinusThreeDecibelsNear200Hz) {
  auto gain = [](double f_hz, bool bandwidth) {
    ScenarioOptions o = idealOptions(Scenario::kShaker);
    o.chain.bandwidth = bandwidth;
    o.rate_hz = 2000.0;
    o.shaker.axis = 0;
    o.shaker.frequency_hz = f_hz;
    o.shaker.amplitude_mps2 = 5.0;
    o.shaker.duration_s = 1.0;
    const SimulatedSession s = run(o);
    const double volts_per_mps2 = 5.0 / s.truth.device.accelerometer.eq3->S[0];
    return lockInAmplitude(s.session.find("ax")->values, 2000.0, f_hz, 200, 2000) /
           (5.0 * volts_per_mps2);
  };
  EXPECT_NEAR(gain(200.0, false), 1.0, 1e-9);
  EXPECT_NEAR(gain(20.0, true), 1.0, 0.002);
  EXPECT_NEAR(gain(200.0, true), 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_GT(gain(150.0, true), 1.0 / std::sqrt(2.0));
  EXPECT_LT(gain(250.0, true), 1.0 / std::sqrt(2.0));
  EXPECT_LT(gain(400.0, true), 0.3);
}

TEST(SimulatorChain, SameSeedSameBitsOtherSeedOtherNoise) {
  ScenarioOptions o;
  o.scenario = Scenario::kDynamicZ;
  o.seed = 5;
  const SimulatedSession a = run(o);
  const SimulatedSession b = run(o);
  for (std::size_t c = 0; c < 7; ++c) {
    ASSERT_EQ(a.session.channels[c].values, b.session.channels[c].values);
  }
  o.seed = 6;
  o.device_seed = 5;  // same device, other trajectory and noise
  const SimulatedSession c = run(o);
  EXPECT_NE(a.session.channels[0].values, c.session.channels[0].values);
  EXPECT_EQ(a.truth.device.accelerometer.model.K, c.truth.device.accelerometer.model.K);
  EXPECT_EQ(a.truth.device.magnetometer.model.b, c.truth.device.magnetometer.model.b);
}

TEST(SimulatorChain, NoiseSwitchDoesNotMoveTheTrajectory) {
  ScenarioOptions o;
  o.scenario = Scenario::kCalibration;
  o.duration_s = 10.0;
  const SimulatedSession noisy = run(o);
  o.chain.noise = false;
  const SimulatedSession clean = run(o);
  ASSERT_EQ(noisy.truth.series.size(), clean.truth.series.size());
  for (std::size_t i = 0; i < clean.truth.series.size(); i += 50) {
    EXPECT_EQ(noisy.truth.series[i].specific_force_sensor_mps2,
              clean.truth.series[i].specific_force_sensor_mps2);
  }
}

TEST(SimulatorChain, SessionLayout) {
  ScenarioOptions o;
  o.scenario = Scenario::kLifting;
  o.rate_hz = 100.0;
  o.duration_s = 12.5;
  const SimulatedSession s = run(o);
  EXPECT_EQ(s.session.rows(), 1250u);
  EXPECT_EQ(s.session.time.rateHz().value_or(0.0), 100.0);
  EXPECT_EQ(s.session.format, "simulated");
  EXPECT_TRUE(s.session.hasMedallionChannels());
  ASSERT_EQ(s.session.channels.size(), 7u);
  EXPECT_EQ(s.session.channels[6].name, "vcc");
  EXPECT_EQ(s.session.channels[0].unit, "V");
  EXPECT_EQ(s.truth.internal_rate_hz, 4000.0);
}

TEST(SimulatorChain, CancelAndInvalidOptionsAreErrors) {
  ScenarioOptions o;
  o.progress = [](double f) { return f < 0.5; };
  auto cancelled = simulate(o);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
  ScenarioOptions bad;
  bad.rate_hz = 0.0;
  auto invalid = simulate(bad);
  ASSERT_FALSE(invalid.ok());
  EXPECT_EQ(invalid.error().kind, ErrorKind::kUsage);
  bad = ScenarioOptions{};
  bad.rate_hz = 200.0;
  bad.chain.bandwidth_hz = 3000.0;  // above the internal Nyquist
  EXPECT_FALSE(simulate(bad).ok());
}

}  // namespace
}  // namespace geste::sim
