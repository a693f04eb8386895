#include "core/model/sensor_model.h"

#include <gtest/gtest.h>

#include <random>

#include "core/model/sensor_profile.h"

namespace geste {
namespace {

TEST(SensorModel, Eq3MatchesTheReportsFormula) {
  DiagonalModel d;
  d.O = Vec3(2.04626, 2.00455, 1.93976);
  d.S = Vec3(140.283, 139.404, 134.795);
  const LinearModel m = toLinear(d);
  const double vcc = 5.01;
  const Vec3 v(2.6, 2.4, 2.7);
  const Vec3 a = m.physicalFromVolts(v, vcc);
  for (int k = 0; k < 3; ++k) {
    const double eq3 = (v[k] - vcc / d.O[k]) / (vcc / d.S[k]);
    EXPECT_NEAR(a[k], eq3, 1e-12 * std::abs(eq3) + 1e-12);
  }
}

TEST(SensorModel, DiagonalAndLinearFormsConvertExactlyBothWays) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> o(1.5, 3.0), s(5.0, 150.0);
  for (int trial = 0; trial < 200; ++trial) {
    DiagonalModel d;
    d.O = Vec3(o(prng), o(prng), o(prng));
    d.S = Vec3(s(prng), s(prng), s(prng));
    const auto back = toDiagonal(toLinear(d));
    ASSERT_TRUE(back.ok());
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(back->O[k], d.O[k], 4e-16 * d.O[k]);  // 1/(1/O): at most one rounding each
      EXPECT_EQ(back->S[k], d.S[k]);
    }
  }
}

TEST(SensorModel, VoltsFromPhysicalInvertsAFullModel) {
  std::mt19937 prng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    LinearModel m;
    m.K = Mat3::Identity() * 130.0 + 2.0 * Mat3::NullaryExpr([&] { return n(prng); });
    m.b = Vec3::Constant(0.5) + 0.01 * Vec3::NullaryExpr([&] { return n(prng); });
    std::string why;
    ASSERT_TRUE(m.isValid(&why)) << why;
    const Vec3 a = 9.81 * Vec3::NullaryExpr([&] { return n(prng); });
    const double vcc = 4.9 + 0.2 * std::abs(n(prng));
    const Vec3 v = m.voltsFromPhysical(a, vcc);
    EXPECT_LT((m.physicalFromVolts(v, vcc) - a).norm(), 1e-11 * (1.0 + a.norm()));
  }
}

TEST(SensorModel, RefusesWhatCannotBeConverted) {
  LinearModel singular;
  singular.K << 1, 2, 3, 2, 4, 6, 0, 0, 1;
  std::string why;
  EXPECT_FALSE(singular.isValid(&why));
  EXPECT_NE(why.find("invertible"), std::string::npos);
  LinearModel cross;
  cross.K(0, 1) = 0.01;
  cross.b = Vec3::Constant(0.5);
  EXPECT_FALSE(toDiagonal(cross).ok());
  DiagonalModel zero;
  zero.S[1] = 0.0;
  EXPECT_FALSE(zero.isValid(&why));
}

TEST(SensorProfile, FieldPolarityFollowsTheSeed) {
  const SensorProfile medallion = SensorProfile::medallion();
  const Vec3 ht = medallion.referenceFieldNWU(64.0);
  EXPECT_NEAR(ht.x(), -std::cos(64.0 * kRadPerDeg), 1e-15);
  EXPECT_EQ(ht.y(), 0.0);
  EXPECT_NEAR(ht.z(), std::sin(64.0 * kRadPerDeg), 1e-15);
  const Vec3 standard = SensorProfile::generic().referenceFieldNWU(64.0);
  EXPECT_NEAR((standard + ht).norm(), 0.0, 1e-15);
  EXPECT_TRUE(SensorProfile::byName("generic").ok());
  EXPECT_FALSE(SensorProfile::byName("imu").ok());
}

}  // namespace
}  // namespace geste
