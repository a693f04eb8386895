#include "core/calibration/calibration_options.h"

#include <gtest/gtest.h>

namespace geste::calib {
namespace {

TEST(CalibrationOptions, DefaultsAreValidAndTheReports) {
  const CalibrationOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  EXPECT_EQ(o.method, Method::kEllipsoid);
  EXPECT_DOUBLE_EQ(o.gravity_mps2, 9.81);
  EXPECT_DOUBLE_EQ(o.field_norm, 1.0);
  EXPECT_EQ(o.extremum.order, 5);
  EXPECT_DOUBLE_EQ(o.extremum.cutoff_hz, 2.0);
}

TEST(CalibrationOptions, InvalidValuesSayWhy) {
  std::string why;
  CalibrationOptions o;
  o.sensors = {false, false};
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("no sensor"), std::string::npos);
  o = {};
  o.gravity_mps2 = -1.0;
  EXPECT_FALSE(o.isValid(&why));
  o = {};
  o.extremum.order = 11;
  EXPECT_FALSE(o.isValid(&why));
  o = {};
  o.quality.usable_coverage = 0.9;  // above good
  EXPECT_FALSE(o.isValid(&why));
  o = {};
  o.selection.motion_std_min_fraction = 0.1;  // above max
  EXPECT_FALSE(o.isValid(&why));
  o = {};
  o.robust.scale_sigmas = 0.0;
  EXPECT_FALSE(o.isValid(&why));
  o = {};
  o.nominal_field_S = Vec3(1, -1, 1);
  EXPECT_FALSE(o.isValid(&why));
}

TEST(CalibrationOptions, Names) {
  for (Method m : {Method::kExtremum, Method::kEllipsoid, Method::kFull}) {
    EXPECT_EQ(parseMethod(toString(m)), m);
  }
  EXPECT_FALSE(parseMethod("regression").has_value());
  // The simulator's "truth" is a method a file records, not a fit a run can use.
  EXPECT_FALSE(parseMethod("truth").has_value());
  CalibrationOptions truth;
  truth.method = Method::kTruth;
  std::string why;
  EXPECT_FALSE(truth.isValid(&why));
  EXPECT_NE(why.find("truth"), std::string::npos) << why;
  EXPECT_TRUE(SensorSelection::parse("accel")->accelerometer);
  EXPECT_FALSE(SensorSelection::parse("accel")->magnetometer);
  EXPECT_FALSE(SensorSelection::parse("mag")->accelerometer);
  EXPECT_TRUE(SensorSelection::parse("both")->magnetometer);
  EXPECT_FALSE(SensorSelection::parse("gyro").has_value());
  EXPECT_EQ(toString(SensorKind::kMagnetometer), "magnetometer");
  EXPECT_EQ(toString(LossKind::kCauchy), "cauchy");
}

}  // namespace
}  // namespace geste::calib
