// Applying a calibration to a session: the simulator's voltages back to its true specific
// force and field, the ratiometric supply, the generic profile, and the errors that name what
// is missing.

#include "core/analysis/calibrated_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis_test_support.h"

namespace geste::analysis {
namespace {

Session sessionWith(const std::vector<std::string>& names, std::size_t rows, double value) {
  Session s;
  s.source_path = "wrist.txt";
  s.time = TimeBase::uniform(100.0, 0.0, rows);
  for (const auto& name : names) s.channels.push_back({name, "V", name, std::vector<double>(rows, value)});
  return s;
}

Calibration eq3Calibration() {
  Calibration c;
  c.vcc_V = 5.0;
  DiagonalModel acc;
  acc.O = Vec3(2.04626, 2.00455, 1.93976);
  acc.S = Vec3(140.283, 139.404, 134.795);
  DiagonalModel mag;
  mag.O = Vec3(2.74272, 1.65162, 2.26297);
  mag.S = Vec3(6.2254, 6.2128, 5.9850);
  c.accelerometer = SensorCalibration{toLinear(acc), acc, 9.81,
      CalibrationMethod::kEllipsoid, {}, {}};
  c.magnetometer = SensorCalibration{toLinear(mag), mag, 1.0,
      CalibrationMethod::kEllipsoid, {}, {}};
  return c;
}

TEST(CalibratedSeries, SimulatorVoltagesGiveBackTheTruth) {
  for (sim::Scenario scenario : {sim::Scenario::kStatic, sim::Scenario::kDynamicZ}) {
    auto s = testing::simulateCalibrated(testing::scenario(scenario, 4));
    ASSERT_TRUE(s);
    const auto& truth = s->sim.truth.series;
    ASSERT_EQ(s->series.size(), truth.size());
    EXPECT_TRUE(s->series.vcc_from_channel);
    EXPECT_TRUE(s->series.warnings.empty());
    double acc_sq = 0.0, field_sq = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      acc_sq += (s->series.acc_sensor_mps2[i] - truth[i].specific_force_sensor_mps2).squaredNorm() / 3;
      field_sq += (s->series.field_sensor_unit[i] - truth[i].field_sensor).squaredNorm() / 3;
    }
    // The report's noise: 0.7 mV · S / Vcc ≈ 0.0196 m/s² and 1 mV · 6.1 / 5 ≈ 0.0012 per axis
    // (plus the 200 Hz bandwidth's lag on the moving parts).
    EXPECT_NEAR(std::sqrt(acc_sq / truth.size()), 0.0196, 0.004) << sim::scenarioName(scenario);
    EXPECT_NEAR(std::sqrt(field_sq / truth.size()), 0.0012, 0.0003) << sim::scenarioName(scenario);
  }
}

TEST(CalibratedSeries, MeasuredSupplyIsWhatMakesItRatiometric) {
  // The supply sags from 5.0 to 4.5 V; the sensor's outputs follow it (ratiometric), so the
  // logged vcc gives the same reading throughout while the constant 5 V does not.
  const Calibration cal = eq3Calibration();
  const Vec3 reading(1.0, -2.0, 9.5);
  Session s = sessionWith({"ax", "ay", "az", "hx", "hy", "hz", "vcc"}, 2, 0.0);
  const Vec3 field(-0.4, 0.1, 0.9);
  for (std::size_t i = 0; i < 2; ++i) {
    const double vcc = i == 0 ? 5.0 : 4.5;
    const Vec3 va = cal.accelerometer->model.voltsFromPhysical(reading, vcc);
    const Vec3 vh = cal.magnetometer->model.voltsFromPhysical(field, vcc);
    for (int k = 0; k < 3; ++k) {
      s.channels[k].values[i] = va[k];
      s.channels[3 + k].values[i] = vh[k];
    }
    s.channels[6].values[i] = vcc;
  }
  auto measured = applyCalibration(s, cal, SensorProfile::medallion());
  ASSERT_TRUE(measured.ok());
  EXPECT_TRUE(measured->vcc_from_channel);
  EXPECT_LT((measured->acc_sensor_mps2[1] - reading).norm(), 1e-12);
  EXPECT_LT((measured->field_sensor_unit[1] - field).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(measured->vcc_V[1], 4.5);
  ApplyCalibrationOptions constant;
  constant.vcc_source = VccSource::kCalibration;
  auto fixed = applyCalibration(s, cal, SensorProfile::medallion(), constant);
  ASSERT_TRUE(fixed.ok());
  EXPECT_FALSE(fixed->vcc_from_channel);
  EXPECT_LT((fixed->acc_sensor_mps2[0] - reading).norm(), 1e-12);
  EXPECT_GT((fixed->acc_sensor_mps2[1] - reading).norm(), 1.0);  // a 10 % supply error is ≈ 14 m/s²
  ASSERT_EQ(fixed->warnings.size(), 1u);
  EXPECT_NE(fixed->warnings[0].find("vcc channel ignored"), std::string::npos);
}

TEST(CalibratedSeries, WithoutVccChannelTheCalibrationsSupplyIsUsed) {
  const Calibration cal = eq3Calibration();
  const Session s = sessionWith({"ax", "ay", "az", "hx", "hy", "hz"}, 3, 2.5);
  auto out = applyCalibration(s, cal, SensorProfile::medallion());
  ASSERT_TRUE(out.ok());
  EXPECT_FALSE(out->vcc_from_channel);
  EXPECT_EQ(out->vcc_V, std::vector<double>(3, 5.0));
  ASSERT_EQ(out->warnings.size(), 1u);
  EXPECT_NE(out->warnings[0].find("no vcc channel"), std::string::npos);
  // A = S (V / Vcc − 1/O) with V = 2.5, Vcc = 5.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(out->acc_sensor_mps2[0][k], cal.accelerometer->eq3->S[k] * (0.5 - 1.0 / cal.accelerometer->eq3->O[k]), 1e-12);
  }
}

TEST(CalibratedSeries, ErrorsNameWhatIsMissing) {
  const Calibration cal = eq3Calibration();
  auto missing = applyCalibration(sessionWith({"ax", "ay", "az", "hx"}, 3, 2.5), cal,
                                  SensorProfile::medallion());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().toString().find("wrist.txt: missing channels hy, hz"), std::string::npos)
      << missing.error().toString();
  Calibration no_mag = cal;
  no_mag.magnetometer.reset();
  auto no_entry = applyCalibration(sessionWith({"ax", "ay", "az", "hx", "hy", "hz"}, 3, 2.5),
                                   no_mag, SensorProfile::medallion());
  ASSERT_FALSE(no_entry.ok());
  EXPECT_NE(no_entry.error().message.find("no magnetometer entry"), std::string::npos);
  Session dead_supply = sessionWith({"ax", "ay", "az", "hx", "hy", "hz", "vcc"}, 5, 2.5);
  dead_supply.channels[6].values[3] = 0.002;
  auto dead = applyCalibration(dead_supply, cal, SensorProfile::medallion());
  ASSERT_FALSE(dead.ok());
  EXPECT_NE(dead.error().message.find("row 4 (t = 0.03 s)"), std::string::npos) << dead.error().message;
  ApplyCalibrationOptions bad;
  bad.min_vcc_V = 0.0;
  EXPECT_EQ(applyCalibration(dead_supply, cal, SensorProfile::medallion(), bad).error().kind,
            ErrorKind::kUsage);
}

TEST(CalibratedSeries, GenericReadingsAreUsedAsTheyAreOrCalibrated) {
  Session s = sessionWith({"ax", "ay", "az", "hx", "hy", "hz", "vcc"}, 2, 0.5);
  for (int k = 0; k < 3; ++k) s.channels[k].unit = "g";
  // No calibration: a reading of 0.5 g is 0.5 · 9.80665 m/s²; vcc is ignored (≡ 1).
  auto raw = applyCalibration(s, Calibration{}, SensorProfile::generic());
  ASSERT_TRUE(raw.ok());
  EXPECT_DOUBLE_EQ(raw->acc_sensor_mps2[0].x(), 0.5 * kStandardGravity_mps2);
  EXPECT_DOUBLE_EQ(raw->field_sensor_unit[1].z(), 0.5);
  EXPECT_EQ(raw->vcc_V, std::vector<double>(2, 1.0));
  EXPECT_FALSE(raw->vcc_from_channel);
  ASSERT_EQ(raw->warnings.size(), 1u);
  // With a calibration: A = K (reading − b), Vcc ≡ 1.
  Calibration cal;
  LinearModel m;
  m.K << 2, 0.1, 0, 0, 3, 0, 0, 0, 4;
  m.b = Vec3(0.1, 0.2, 0.3);
  cal.accelerometer = SensorCalibration{m, std::nullopt, 9.81,
      CalibrationMethod::kFull, {}, {}};
  auto calibrated = applyCalibration(s, cal, SensorProfile::generic());
  ASSERT_TRUE(calibrated.ok());
  EXPECT_LT((calibrated->acc_sensor_mps2[0] - m.K * (Vec3::Constant(0.5) - m.b)).norm(), 1e-15);
  EXPECT_TRUE(calibrated->warnings.empty());
}

TEST(CalibratedSeries, SensorVoltsKeepsTheRawChannels) {
  Session s = sessionWith({"ax", "ay", "az", "hx", "hy", "hz", "vcc"}, 3, 2.0);
  s.channels[4].values[2] = 1.25;
  s.channels[6].values = {5.0, 4.9, 5.1};
  auto v = sensorVolts(s, SensorKind::kMagnetometer, 5.0, SensorProfile::medallion());
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->volts[2], Vec3(2.0, 1.25, 2.0));
  EXPECT_EQ(v->vcc_V, (std::vector<double>{5.0, 4.9, 5.1}));
  EXPECT_TRUE(v->vcc_from_channel);
}

}  // namespace
}  // namespace geste::analysis
