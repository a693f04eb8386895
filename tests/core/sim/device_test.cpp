// The simulated device: O/S drawn around the report's values, the 1 g voltage swing of the
// LIS3L02AQ, and the full model's misalignment.

#include "core/sim/device.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace geste::sim {
namespace {

TEST(Device, EquationThreeParametersAreNearTheReportsMeans) {
  const DeviceOptions o;
  for (std::uint64_t seed = 1; seed < 50; ++seed) {
    const DeviceTruth d = drawDevice(o, seed, 5.0);
    ASSERT_TRUE(d.accelerometer.eq3.has_value());
    const DiagonalModel& a = *d.accelerometer.eq3;
    const DiagonalModel& m = *d.magnetometer.eq3;
    for (int k = 0; k < 3; ++k) {
      // docs/method.md §3: accelerometer S ≈ 131-141, O ≈ 1.93-2.05; magnetometer S ≈ 5.9-6.3,
      // O ≈ 1.64-2.76.
      EXPECT_GT(a.S[k], 131.0);
      EXPECT_LT(a.S[k], 142.0);
      EXPECT_GT(a.O[k], 1.92);
      EXPECT_LT(a.O[k], 2.06);
      EXPECT_GT(m.S[k], 5.8);
      EXPECT_LT(m.S[k], 6.3);
      EXPECT_GT(m.O[k], 1.64);
      EXPECT_LT(m.O[k], 2.76);
    }
    EXPECT_TRUE(d.accelerometer.model.isDiagonal());
  }
}

TEST(Device, OneGMovesTheAccelerometerByAboutAThirdOfAVolt) {
  // LIS3L02AQ at ±6 g: Vdd/15 per g = 0.333 V at 5 V; Eq. 3 gives Vcc·g/S ≈ 0.35 V.
  const DeviceTruth d = drawDevice(DeviceOptions{}, 3, 5.0);
  const LinearModel& acc = d.accelerometer.model;
  for (int k = 0; k < 3; ++k) {
    const Vec3 zero = acc.voltsFromPhysical(Vec3::Zero(), 5.0);
    const Vec3 one_g = acc.voltsFromPhysical(Vec3::Unit(k) * 9.81, 5.0);
    const double swing = one_g[k] - zero[k];
    EXPECT_GT(swing, 0.33);
    EXPECT_LT(swing, 0.38);
    EXPECT_NEAR(zero[k], 5.0 / d.accelerometer.eq3->O[k], 1e-12);  // zero-g level Vcc/O ≈ Vdd/2
  }
}

TEST(Device, SameSeedSameDeviceAndFullModelKeepsTheAxisGains) {
  DeviceOptions o;
  const DeviceTruth a = drawDevice(o, 11, 5.0);
  const DeviceTruth b = drawDevice(o, 11, 5.0);
  const DeviceTruth c = drawDevice(o, 12, 5.0);
  EXPECT_EQ(a.accelerometer.model.K, b.accelerometer.model.K);
  EXPECT_EQ(a.magnetometer.model.b, b.magnetometer.model.b);
  EXPECT_NE(a.accelerometer.model.K, c.accelerometer.model.K);
  o.full_model = true;
  const DeviceTruth f = drawDevice(o, 11, 5.0);
  EXPECT_EQ(f.accelerometer.nominal.S, a.accelerometer.nominal.S);
  EXPECT_EQ(f.magnetometer.nominal.O, a.magnetometer.nominal.O);
  EXPECT_FALSE(f.accelerometer.eq3.has_value());
  EXPECT_FALSE(f.accelerometer.model.isDiagonal());
}

TEST(Device, FullModelTiltsEachAxisByAtMostTheMisalignmentPlusCrossAxis) {
  DeviceOptions o;
  o.full_model = true;
  for (std::uint64_t seed = 1; seed < 30; ++seed) {
    const DeviceTruth d = drawDevice(o, seed, 5.0);
    for (const SensorTruth* s : {&d.accelerometer, &d.magnetometer}) {
      // K = U⁻¹·diag(S), so the sensing directions are the rows of U = diag(S)·K⁻¹.
      const Mat3 u = s->nominal.S.asDiagonal() * s->model.K.inverse();
      double largest = 0.0;
      for (int k = 0; k < 3; ++k) {
        const Vec3 row = u.row(k).transpose().normalized();
        largest = std::max(largest, std::acos(std::min(1.0, row[k])) * 180.0 / 3.141592653589793);
      }
      // 2° tilt plus up to √2 · 1 % cross-axis (≈ 0.8°).
      EXPECT_LT(largest, 2.0 + 0.9);
      EXPECT_TRUE(s->model.isValid(nullptr));
    }
  }
}

}  // namespace
}  // namespace geste::sim
