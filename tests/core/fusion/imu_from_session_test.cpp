#include "core/fusion/imu_from_session.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geste::fusion {
namespace {

Session nineAxis(std::vector<double> times, const char* gyr_unit, const char* acc_unit,
                 const char* mag_unit) {
  Session s;
  s.source_path = "log.csv";
  const std::size_t n = times.size();
  s.time = TimeBase::explicitTimes(times);
  auto add = [&](const char* name, const char* unit, auto value) {
    Channel c{name, unit, name, std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) c.values[i] = value(times[i]);
    s.channels.push_back(std::move(c));
  };
  add("ax", acc_unit, [](double) { return 0.0; });
  add("ay", acc_unit, [](double) { return 0.0; });
  add("az", acc_unit, [](double) { return 1.0; });
  add("gx", gyr_unit, [](double t) { return 90.0 * t; });  // a ramp: linear interpolation is exact
  add("gy", gyr_unit, [](double) { return 0.0; });
  add("gz", gyr_unit, [](double) { return 180.0; });
  add("hx", mag_unit, [](double) { return 0.2; });
  add("hy", mag_unit, [](double) { return 0.0; });
  add("hz", mag_unit, [](double) { return -0.4; });
  return s;
}

TEST(ImuFromSession, ConvertsTheUnitsTheHeadersGive) {
  std::vector<double> t;
  for (int i = 0; i < 100; ++i) t.push_back(i * 0.01);
  auto imu = imuSeriesFromSession(nineAxis(t, "deg/s", "g", "gauss"));
  ASSERT_TRUE(imu.ok()) << imu.error().message;
  EXPECT_NEAR(imu->sample_rate_hz, 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(imu->acc_mps2[5][2], 9.80665);
  EXPECT_DOUBLE_EQ(imu->gyr_rps[5][2], M_PI);
  EXPECT_DOUBLE_EQ(imu->mag[5][0], 20.0);  // 0.2 gauss = 20 µT
  EXPECT_TRUE(imu->warnings.empty());
  // The options override an absent (or wrong) unit.
  ImuUnitOptions o;
  o.gyr_unit = "rad/s";
  auto raw = imuSeriesFromSession(nineAxis(t, "", "m/s^2", "uT"), o);
  ASSERT_TRUE(raw.ok());
  EXPECT_DOUBLE_EQ(raw->gyr_rps[5][2], 180.0);
  EXPECT_FALSE(raw->warnings.empty());  // 180 rad/s: "if the file is in deg/s, say so"
}

TEST(ImuFromSession, DropsRepeatedSamples) {
  std::vector<double> t;
  for (int i = 0; i < 100; ++i) t.push_back(i * 0.01);
  t.insert(t.begin() + 50, t[49]);  // a logger repeated sample 49
  Session s = nineAxis(t, "deg/s", "m/s^2", "uT");
  auto imu = imuSeriesFromSession(s);
  ASSERT_TRUE(imu.ok());
  EXPECT_EQ(imu->size(), 100u);
  ASSERT_EQ(imu->warnings.size(), 1u);
  EXPECT_NE(imu->warnings[0].find("1 repeated"), std::string::npos);
}

TEST(ImuFromSession, ResamplesJitteryTimesOntoTheMedianStep) {
  std::vector<double> t;
  for (int i = 0; i < 200; ++i) t.push_back(i * 0.01 + ((i % 3 == 1) ? 0.002 : 0.0));
  auto imu = imuSeriesFromSession(nineAxis(t, "deg/s", "m/s^2", "uT"));
  ASSERT_TRUE(imu.ok());
  ASSERT_EQ(imu->warnings.size(), 1u);
  EXPECT_NE(imu->warnings[0].find("resampled"), std::string::npos);
  // Uniform now, and a ramp interpolates exactly: gx(t) = 90 t deg/s.
  for (std::size_t i = 1; i < imu->size(); ++i) {
    EXPECT_NEAR(imu->time_s[i] - imu->time_s[i - 1], imu->time_s[1] - imu->time_s[0], 1e-12);
    EXPECT_NEAR(imu->gyr_rps[i][0], 90.0 * imu->time_s[i] * M_PI / 180.0, 1e-12);
  }
}

TEST(ImuFromSession, Errors) {
  std::vector<double> t = {0.0, 0.01, 0.02, 0.015};
  auto back = imuSeriesFromSession(nineAxis(t, "deg/s", "m/s^2", "uT"));
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("backwards at sample 4"), std::string::npos);
  Session no_gyro = nineAxis({0.0, 0.01, 0.02}, "deg/s", "m/s^2", "uT");
  no_gyro.channels.erase(no_gyro.channels.begin() + 3);
  auto missing = imuSeriesFromSession(no_gyro);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("gx gy gz"), std::string::npos);
  auto unit = imuSeriesFromSession(nineAxis({0.0, 0.01, 0.02}, "furlong/s", "m/s^2", "uT"));
  ASSERT_FALSE(unit.ok());
  EXPECT_NE(unit.error().message.find("rad/s or deg/s"), std::string::npos);
}

}  // namespace
}  // namespace geste::fusion
