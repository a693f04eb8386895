// The kinematic chain with drift control: analytic cases (constant acceleration, a bias removed
// by the zero-velocity ramp, work = kinetic energy), and the report's guided lift on the
// simulator's `lifting` scenario with the report's noise, over several seeds.

#include "core/analysis/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "analysis_test_support.h"
#include "core/attitude/static_attitude.h"

namespace geste::analysis {
namespace {

constexpr double kRate = 200.0;

TEST(Kinematics, ConstantAccelerationGivesTheTextbookMotion) {
  // a = (0.5, 0, −1.2), v0 = (0.1, 0.2, 0), x0 = (1, 0, 0): v = v0 + a t, x = x0 + v0 t + a t²/2.
  // The trapezoid is exact on a line and so on both integrals; Simpson too.
  const Vec3 a(0.5, 0.0, -1.2), v0(0.1, 0.2, 0.0), x0(1.0, 0.0, 0.0);
  const std::vector<Vec3> acc(401, a);
  for (IntegrationRule rule : {IntegrationRule::kTrapezoid, IntegrationRule::kSimpson}) {
    KinematicsOptions options;
    options.rule = rule;
    options.initial_velocity_mps = v0;
    options.initial_position_m = x0;
    auto k = integrateKinematics(acc, kRate, {}, options);
    ASSERT_TRUE(k.ok());
    for (std::size_t i = 0; i < acc.size(); i += 37) {
      const double t = static_cast<double>(i) / kRate;
      EXPECT_LT((k->velocity_mps[i] - (v0 + a * t)).norm(), 1e-12);
      EXPECT_LT((k->position_m[i] - (x0 + v0 * t + 0.5 * a * t * t)).norm(), 1e-12);
    }
    EXPECT_TRUE(k->segments.empty());
    EXPECT_TRUE(k->force_N.empty());
  }
}

TEST(Kinematics, WorkEqualsKineticEnergy) {
  // From rest under a constant force: P = m a² t, W = ½ m a² t² = ½ m v² at every sample.
  const Vec3 a(0.0, 0.3, 0.4);  // |a| = 0.5
  const std::vector<Vec3> acc(201, a);
  KinematicsOptions options;
  options.mass_kg = 40.0;
  auto k = integrateKinematics(acc, kRate, {}, options);
  ASSERT_TRUE(k.ok());
  for (std::size_t i = 0; i < acc.size(); i += 20) {
    EXPECT_LT((k->force_N[i] - 40.0 * a).norm(), 1e-12);
    EXPECT_NEAR(k->work_J[i], 0.5 * 40.0 * k->velocity_mps[i].squaredNorm(), 1e-10);
    EXPECT_NEAR(k->power_W[i], k->force_N[i].dot(k->velocity_mps[i]), 1e-12);
  }
  // With gravity in the force (a bar held against it): F = m (a + Gt).
  options.force_includes_gravity = true;
  k = integrateKinematics(acc, kRate, {}, options);
  ASSERT_TRUE(k.ok());
  EXPECT_LT((k->force_N[0] - 40.0 * Vec3(0.0, 0.3, 0.4 + kSeedGravity_mps2)).norm(), 1e-12);
}

// A push between two still periods: a = A sin(2π (t − t0) / T) on [t0, t0 + T], plus a bias.
struct Push {
  std::vector<Vec3> acc, true_velocity;
  std::vector<SampleRange> still;
};

Push makePush(const Vec3& bias) {
  Push p;
  const std::size_t n = 1000;  // 5 s: still 0–1.5 s, push 1.5–3.5 s, still 3.5–5 s
  const double t0 = 1.5, T = 2.0;
  const Vec3 amplitude(0.6, -0.3, 0.2);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / kRate;
    const bool moving = t > t0 && t < t0 + T;
    const double phase = 2.0 * kPi * (t - t0) / T;
    p.acc.push_back((moving ? Vec3(amplitude * std::sin(phase)) : Vec3::Zero()) + bias);
    p.true_velocity.push_back(moving ? Vec3(amplitude * (T / (2 * kPi)) * (1 - std::cos(phase)))
                                     : Vec3::Zero());
  }
  p.still = {{0, 300}, {700, 1000}};
  return p;
}

TEST(Kinematics, ZeroVelocityUpdateRemovesABiasAndReportsIt) {
  const Vec3 bias(0.03, -0.02, 0.05);  // a calibration or attitude error [m/s²]
  const Push p = makePush(bias);
  for (IntegrationRule rule : {IntegrationRule::kTrapezoid, IntegrationRule::kSimpson}) {
    KinematicsOptions options;
    options.rule = rule;
    auto k = integrateKinematics(p.acc, kRate, p.still, options);
    ASSERT_TRUE(k.ok());
    // Still samples are at rest; the motion's velocity is the true one once the ramp is gone.
    for (std::size_t i = 0; i < 300; ++i) EXPECT_EQ(k->velocity_mps[i], Vec3::Zero());
    double worst = 0.0;
    for (std::size_t i = 0; i < p.acc.size(); ++i) {
      worst = std::max(worst, (k->velocity_mps[i] - p.true_velocity[i]).norm());
    }
    EXPECT_LT(worst, 1e-4) << integrationRuleName(rule);
    ASSERT_EQ(k->segments.size(), 1u);
    const ZuptSegment& seg = k->segments[0];
    EXPECT_TRUE(seg.closed);
    EXPECT_EQ(seg.from_sample, 299u);
    EXPECT_EQ(seg.to_sample, 700u);
    EXPECT_LT((seg.residual_drift_mps2 - bias).norm(), 1e-5);
    EXPECT_LT((seg.velocity_misclosure_mps - bias * (401.0 / kRate)).norm(), 1e-4);
    EXPECT_NEAR(k->max_residual_drift_mps2, bias.norm(), 1e-5);
    // The position moves by ∫v = A T² / (2π) and then stays.
    const Vec3 travel = Vec3(0.6, -0.3, 0.2) * (4.0 / (2 * kPi));
    EXPECT_LT((k->position_m.back() - travel).norm(), 1e-3);
    EXPECT_LT((k->position_m[750] - k->position_m.back()).norm(), 1e-12);
  }
  // Without the update the same bias drifts: 0.05 m/s² over 5 s is 0.25 m/s.
  KinematicsOptions off;
  off.zero_velocity_updates = false;
  auto drifting = integrateKinematics(p.acc, kRate, p.still, off);
  ASSERT_TRUE(drifting.ok());
  EXPECT_NEAR(drifting->velocity_mps.back().z(), 0.05 * 999.0 / kRate, 1e-9);
}

TEST(Kinematics, OpenEndsAreAnchoredAtTheirStillInstant) {
  // Motion before the first and after the last still period: the first is integrated back from
  // v = 0 at the period's start, the last forwards from its end; neither can be corrected.
  std::vector<Vec3> acc(600, Vec3::Zero());
  for (std::size_t i = 0; i < 100; ++i) acc[i] = Vec3(0.2, 0, 0);    // before: speeding up
  for (std::size_t i = 500; i < 600; ++i) acc[i] = Vec3(0, 0.4, 0);  // after
  const std::vector<SampleRange> still = {{100, 200}, {300, 500}};
  auto k = integrateKinematics(acc, kRate, still);
  ASSERT_TRUE(k.ok());
  ASSERT_EQ(k->segments.size(), 3u);
  EXPECT_FALSE(k->segments[0].closed);
  EXPECT_TRUE(k->segments[1].closed);
  EXPECT_FALSE(k->segments[2].closed);
  EXPECT_TRUE(std::isnan(k->segments[2].residual_drift_mps2.x()));
  EXPECT_EQ(k->segments[2].to_sample, 599u);
  // v(99) = −∫ from 99 to 100 of 0.2 (the trapezoid of [0.2, 0]) = −0.0005; v(0) = −0.2·99.5/200.
  EXPECT_NEAR(k->velocity_mps[0].x(), -0.2 * 99.5 / kRate, 1e-12);
  EXPECT_NEAR(k->velocity_mps[599].y(), 0.4 * 99.5 / kRate, 1e-12);
  EXPECT_EQ(k->velocity_mps[150], Vec3::Zero());
  EXPECT_DOUBLE_EQ(k->max_residual_drift_mps2, 0.0);  // the closed segment had no motion
}

TEST(Kinematics, HighPassRemovesDriftWithoutStillInstants) {
  // A 1 Hz oscillation of ±0.1 m with a 0.02 m/s² bias and no still period: integrated plainly
  // the position runs away; a 0.2 Hz zero-phase high-pass on v and x keeps the oscillation.
  const double w = 2 * kPi * 1.0, amplitude_m = 0.1;
  std::vector<Vec3> acc;
  std::vector<double> truth;
  for (std::size_t i = 0; i < 4000; ++i) {
    const double t = static_cast<double>(i) / kRate;
    acc.push_back(Vec3(0, 0, -amplitude_m * w * w * std::sin(w * t) + 0.02));
    truth.push_back(amplitude_m * std::sin(w * t));
  }
  KinematicsOptions plain;
  plain.initial_velocity_mps = Vec3(0, 0, amplitude_m * w);
  auto raw = integrateKinematics(acc, kRate, {}, plain);
  KinematicsOptions hp = plain;
  hp.highpass_hz = 0.2;
  auto filtered = integrateKinematics(acc, kRate, {}, hp);
  ASSERT_TRUE(raw.ok() && filtered.ok());
  double raw_err = 0.0, hp_err = 0.0;
  for (std::size_t i = 1000; i < 3000; ++i) {  // away from the filter's end effects
    raw_err = std::max(raw_err, std::abs(raw->position_m[i].z() - truth[i]));
    hp_err = std::max(hp_err, std::abs(filtered->position_m[i].z() - truth[i]));
  }
  EXPECT_GT(raw_err, 0.5);
  EXPECT_LT(hp_err, 0.01 * 10.0 * amplitude_m);  // ≤ 10 % of the amplitude, measured ≈ 3 %
}

TEST(Kinematics, RefusesBadInput) {
  const std::vector<Vec3> acc(100, Vec3::Zero());
  const std::vector<SampleRange> overlapping = {{0, 50}, {40, 60}};
  const std::vector<SampleRange> outside = {{90, 120}};
  const std::vector<SampleRange> empty_range = {{10, 10}};
  EXPECT_EQ(integrateKinematics(acc, kRate, overlapping).error().kind, ErrorKind::kProcessing);
  EXPECT_FALSE(integrateKinematics(acc, kRate, outside).ok());
  EXPECT_FALSE(integrateKinematics(acc, kRate, empty_range).ok());
  EXPECT_FALSE(integrateKinematics(acc, 0.0, {}).ok());
  std::vector<Vec3> broken = acc;
  broken[42].y() = std::numeric_limits<double>::quiet_NaN();
  auto nan = integrateKinematics(broken, kRate, {});
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("sample 43"), std::string::npos);
  KinematicsOptions bad;
  bad.mass_kg = -3.0;
  EXPECT_EQ(integrateKinematics(acc, kRate, {}, bad).error().kind, ErrorKind::kUsage);
  bad = {};
  bad.highpass_order = 11;
  EXPECT_FALSE(bad.isValid(nullptr));
  bad = {};
  bad.highpass_hz = 150.0;  // above Nyquist at 200 Hz: the filter design refuses it
  EXPECT_FALSE(integrateKinematics(acc, kRate, {}, bad).ok());
  EXPECT_TRUE(integrateKinematics({}, kRate, {}).ok());
}

TEST(Kinematics, EarthMotionAccelerationRemovesGravity) {
  const Mat3 c = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 gt(0, 0, 9.81), motion(0.2, -0.1, 0.5);
  const std::vector<Vec3> sensor = {c.transpose() * (motion + gt), c.transpose() * gt};
  const auto at = earthMotionAcceleration(sensor, c, gt);
  EXPECT_LT((at[0] - motion).norm(), 1e-14);
  EXPECT_LT(at[1].norm(), 1e-14);
}

// The report's guided lift (docs/method.md §8, Fig. 1): the `lifting` scenario (40 kg, 0.5 m in 1.5 s up
// and 1.5 s down, 2 s pauses), the report's noise, the true calibration (Truth::device), static
// periods found by detectStaticPeriods, the attitude from the first one (TRIAD on its means),
// at = C·Ac − Gt, ZUPT. Each 3 s rep: velocity error < 2 % of the peak velocity, displacement
// error < 1 cm.
TEST(Kinematics, GuidedLiftMeetsTheAccuracyTargetsOverSeeds) {
  double worst_v_fraction = 0.0, worst_x_m = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (IntegrationRule rule : {IntegrationRule::kTrapezoid, IntegrationRule::kSimpson}) {
      auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kLifting, seed));
      ASSERT_TRUE(s);
      const sim::Truth& truth = s->sim.truth;
      auto periods = detectStaticPeriods(s->series.acc_sensor_mps2, s->series.field_sensor_unit,
                                         s->series.time);
      ASSERT_TRUE(periods.ok());
      ASSERT_EQ(periods->size(), truth.holds.size());
      const auto refs = attitude::AttitudeReferences::fromSite(truth.gravity_mps2,
                                                               truth.inclination_deg, truth.polarity);
      auto c = attitude::staticAttitude(periods->front().mean_acc_sensor_mps2,
                                        periods->front().mean_field_sensor_unit, refs,
                                        attitude::StaticMethod::kTriad);
      ASSERT_TRUE(c.ok());
      const auto at = earthMotionAcceleration(s->series.acc_sensor_mps2, *c, refs.gravity_earth_mps2);
      KinematicsOptions options;
      options.rule = rule;
      options.mass_kg = *truth.mass_kg;
      options.force_includes_gravity = true;
      options.gravity_earth_mps2 = refs.gravity_earth_mps2;
      const auto ranges = sampleRanges(*periods);
      auto k = integrateKinematics(at, truth.rate_hz, ranges, options);
      ASSERT_TRUE(k.ok());
      for (const sim::RepTruth& rep : truth.reps) {
        const auto first = static_cast<std::size_t>(std::llround(rep.up_start_s * truth.rate_hz));
        const auto last = static_cast<std::size_t>(std::llround(rep.down_end_s * truth.rate_hz));
        const Vec3 x0 = k->position_m[first];
        const Vec3 x0_true = truth.series[first].pos_earth_m;
        double v_err = 0.0, x_err = 0.0, up_work = 0.0;
        for (std::size_t i = first; i <= last; ++i) {
          v_err = std::max(v_err, (k->velocity_mps[i] - truth.series[i].vel_earth_mps).norm());
          x_err = std::max(x_err, ((k->position_m[i] - x0) - (truth.series[i].pos_earth_m - x0_true)).norm());
        }
        const auto up_end = static_cast<std::size_t>(std::llround(rep.up_end_s * truth.rate_hz));
        up_work = k->work_J[up_end] - k->work_J[first];
        worst_v_fraction = std::max(worst_v_fraction, v_err / rep.peak_up_velocity_mps);
        worst_x_m = std::max(worst_x_m, x_err);
        EXPECT_LT(v_err, 0.02 * rep.peak_up_velocity_mps) << "seed " << seed;
        EXPECT_LT(x_err, 0.01) << "seed " << seed;
        // The concentric phase's mean power is m g h / T_up (the kinetic energy is 0 at both
        // ends), the MYOTEST figure.
        EXPECT_NEAR(up_work / (rep.up_end_s - rep.up_start_s), rep.mean_concentric_power_W,
                    0.01 * rep.mean_concentric_power_W);
      }
      // Only noise is left to drift: well under 0.01 m/s² per segment.
      EXPECT_LT(k->max_residual_drift_mps2, 0.01);
    }
  }
  std::printf("guided lift: worst velocity error %.2f %% of peak, worst displacement %.2f mm\n",
              100.0 * worst_v_fraction, 1000.0 * worst_x_m);
}

}  // namespace
}  // namespace geste::analysis
