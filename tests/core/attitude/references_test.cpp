#include "core/attitude/references.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/model/sensor_profile.h"

namespace geste::attitude {
namespace {

TEST(References, SeedValuesAreTheReportsOnes) {
  const AttitudeReferences r = AttitudeReferences::reportDefaults();
  const double i = 64.0 * kPi / 180.0;
  EXPECT_EQ(r.gravity_earth_mps2, Vec3(0.0, 0.0, 9.81));
  EXPECT_NEAR((r.field_earth_unit - Vec3(-std::cos(i), 0.0, std::sin(i))).norm(), 0.0, 1e-16);
  // The default-constructed references are the report's.
  const AttitudeReferences d;
  EXPECT_EQ(d.gravity_earth_mps2, r.gravity_earth_mps2);
  EXPECT_EQ(d.field_earth_unit, r.field_earth_unit);
  std::string why;
  EXPECT_TRUE(r.isValid(&why)) << why;
}

TEST(References, PolarityFollowsTheSensorProfile) {
  for (double inclination : {64.0, -30.0, 5.0}) {
    for (const SensorProfile& p : {SensorProfile::medallion(), SensorProfile::generic()}) {
      const AttitudeReferences r =
          AttitudeReferences::fromSite(9.80, inclination, p.field_polarity);
      EXPECT_LT((r.field_earth_unit - p.referenceFieldNWU(inclination)).norm(), 1e-15);
      EXPECT_NEAR(r.field_earth_unit.norm(), 1.0, 1e-15);
      EXPECT_EQ(r.gravity_earth_mps2.z(), 9.80);
    }
  }
  // +B in Paris points north and down.
  const Vec3 plus_b =
      AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB).field_earth_unit;
  EXPECT_GT(plus_b.x(), 0.0);
  EXPECT_LT(plus_b.z(), 0.0);
}

TEST(References, DipAngleIsDerivedFromTheVectors) {
  EXPECT_NEAR(AttitudeReferences::reportDefaults().dipAngleDeg(), 90.0 - 64.0, 1e-12);
  EXPECT_NEAR(AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kPlusB).dipAngleDeg(),
              90.0 + 64.0, 1e-12);
  EXPECT_NEAR(AttitudeReferences::fromSite(9.81, -20.0, FieldPolarity::kPlusB).dipAngleDeg(),
              90.0 - 20.0, 1e-12);
  // A declination turns the field about the vertical: the dip does not change.
  EXPECT_NEAR(AttitudeReferences::fromSite(9.81, 64.0, FieldPolarity::kMinusB, 12.0).dipAngleDeg(),
              26.0, 1e-12);
}

TEST(References, DeclinationTurnsTheHorizontalFieldEastOfNorth) {
  const Vec3 h =
      AttitudeReferences::fromSite(9.81, 60.0, FieldPolarity::kPlusB, 10.0).field_earth_unit;
  const double horizontal = std::cos(60.0 * kRadPerDeg);
  EXPECT_NEAR(h.x(), horizontal * std::cos(10.0 * kRadPerDeg), 1e-15);
  EXPECT_NEAR(h.y(), -horizontal * std::sin(10.0 * kRadPerDeg), 1e-15);  // east is −y in NWU
  EXPECT_NEAR(h.z(), -std::sin(60.0 * kRadPerDeg), 1e-15);
}

TEST(References, UnusableReferencesAreRefusedWithAReason) {
  std::string why;
  AttitudeReferences r;
  r.gravity_earth_mps2 = Vec3::Zero();
  EXPECT_FALSE(r.isValid(&why));
  EXPECT_NE(why.find("gravity"), std::string::npos);
  r = AttitudeReferences::reportDefaults();
  r.field_earth_unit.x() = std::nan("");
  EXPECT_FALSE(r.isValid(&why));
  EXPECT_NE(why.find("finite"), std::string::npos);
  // At a magnetic pole the field is vertical: no heading.
  EXPECT_FALSE(AttitudeReferences::fromSite(9.81, 90.0, FieldPolarity::kPlusB).isValid(&why));
  EXPECT_NE(why.find("heading"), std::string::npos);
  EXPECT_TRUE(AttitudeReferences::fromSite(9.81, 88.0, FieldPolarity::kPlusB).isValid(&why));
}

}  // namespace
}  // namespace geste::attitude
