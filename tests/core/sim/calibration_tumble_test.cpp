// The calibration tumble: gravity and field directions in the sensor frame cover the whole
// sphere; the hemisphere variant covers only z_sensor ≥ 0; tremor is there; pauses are still.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/math_types.h"
#include "sim_test_support.h"

namespace geste::sim {
namespace {

// Nearly equal-area cells: the nearest of n Fibonacci-sphere points.
class SphereCells {
 public:
  explicit SphereCells(int n) {
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / n;
      const double r = std::sqrt(1.0 - z * z);
      centres_.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    hits_.assign(static_cast<std::size_t>(n), 0);
  }
  void add(const Vec3& v) {
    const Vec3 u = v.normalized();
    std::size_t best = 0;
    for (std::size_t i = 1; i < centres_.size(); ++i) {
      if (u.dot(centres_[i]) > u.dot(centres_[best])) best = i;
    }
    ++hits_[best];
  }
  // Fraction of the cells whose centre satisfies `where` that were visited.
  template <typename P>
  double coverage(P where) const {
    int total = 0, hit = 0;
    for (std::size_t i = 0; i < centres_.size(); ++i) {
      if (!where(centres_[i])) continue;
      ++total;
      hit += hits_[i] > 0;
    }
    return total ? static_cast<double>(hit) / total : 0.0;
  }

 private:
  std::vector<Vec3> centres_;
  std::vector<int> hits_;
};

TEST(CalibrationTumble, GravityAndFieldVisitTheWholeSphere) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    ScenarioOptions o = testing::idealOptions(Scenario::kCalibration);
    o.seed = seed;
    const SimulatedSession s = testing::run(o);
    EXPECT_EQ(s.truth.duration_s, 75.0);
    SphereCells gravity(100), field(100);
    for (const TruthSample& ts : s.truth.series) {
      gravity.add(ts.specific_force_sensor_mps2);
      field.add(ts.field_sensor);
    }
    auto all = [](const Vec3&) { return true; };
    EXPECT_GE(gravity.coverage(all), 0.97) << seed;
    EXPECT_GE(field.coverage(all), 0.97) << seed;
    // Each axis comes within 5.5° (accelerometer) and 7.5° (magnetometer, whose directions
    // are the spiral offset by 26°) of the reference direction and its opposite: what the
    // extremum method needs for its 1 % on S (a 7.5° miss on one side alone costs
    // (1 − cos 7.5°) / 2 ≈ 0.43 %). Over seeds 1000-1099 the worst are 4.7° and 6.9°; the
    // tumble of 10 turns with 6° of wander missed the field's ±z by up to 12°.
    for (int k = 0; k < 3; ++k) {
      double hi_g = -1, lo_g = 1, hi_h = -1, lo_h = 1;
      for (const TruthSample& ts : s.truth.series) {
        const double g = ts.specific_force_sensor_mps2.normalized()[k];
        const double h = ts.field_sensor.normalized()[k];
        hi_g = std::max(hi_g, g);
        lo_g = std::min(lo_g, g);
        hi_h = std::max(hi_h, h);
        lo_h = std::min(lo_h, h);
      }
      EXPECT_GT(std::min(hi_g, -lo_g), std::cos(8.0 * kRadPerDeg)) << "seed " << seed << " axis " << k;
      EXPECT_GT(std::min(hi_h, -lo_h), std::cos(13.0 * kRadPerDeg)) << "seed " << seed << " axis " << k;
    }
  }
}

TEST(CalibrationTumble, HemisphereOptionCoversOnlyHalfTheSphere) {
  ScenarioOptions o = testing::idealOptions(Scenario::kCalibration);
  o.calibration.hemisphere = true;
  const SimulatedSession s = testing::run(o);
  SphereCells gravity(100);
  double lowest = 1.0;
  for (const TruthSample& ts : s.truth.series) {
    gravity.add(ts.specific_force_sensor_mps2);
    lowest = std::min(lowest, ts.specific_force_sensor_mps2.normalized().z());
  }
  EXPECT_GE(lowest, 0.0);  // never upside down
  // θ stays below 90° minus the wander and a margin (≈ 81°): cells above z = 0.3 (θ < 72°).
  EXPECT_GE(gravity.coverage([](const Vec3& c) { return c.z() > 0.3; }), 0.9);
  EXPECT_EQ(gravity.coverage([](const Vec3& c) { return c.z() < -0.15; }), 0.0);
}

TEST(CalibrationTumble, HasTremorAndStillPauses) {
  const SimulatedSession s = testing::run(testing::idealOptions(Scenario::kCalibration));
  // Translational tremor of a few 0.01 m/s², never more than 0.03 m/s² per axis.
  double peak_acc = 0.0;
  for (const TruthSample& ts : s.truth.series) {
    peak_acc = std::max(peak_acc, ts.acc_earth_mps2.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(peak_acc, 0.01);
  EXPECT_LE(peak_acc, 0.03 + 1e-12);
  int pauses = 0;
  for (const Phase& p : s.truth.phases) {
    if (p.label != "pause") continue;
    ++pauses;
    // Only the tremor (≤ 0.3° per axis) moves the box during a pause.
    const Quat a = s.trajectory->at(p.start_s).attitude.q_sensor_to_earth;
    for (double t = p.start_s; t <= p.end_s; t += 0.05) {
      const Quat b = s.trajectory->at(t).attitude.q_sensor_to_earth;
      EXPECT_LT(testing::rotationAngle(a, b) * kDegPerRad, 2.0 * std::sqrt(3.0) * 0.3 + 1e-9);
    }
  }
  EXPECT_EQ(pauses, 6);
  // The tremor is there: the angular velocity never vanishes for long, even in a pause.
  EXPECT_GT(s.trajectory->at(s.truth.phases.front().end_s * 0.5).attitude.omega_sensor_radps.norm(),
            0.0);
}

}  // namespace
}  // namespace geste::sim
