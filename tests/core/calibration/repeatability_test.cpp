#include "core/calibration/repeatability.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

namespace geste::calib {
namespace {

SensorCalibration eq3Sensor(const Vec3& S, const Vec3& O, const char* method) {
  DiagonalModel d;
  d.S = S;
  d.O = O;
  SensorCalibration c;
  c.model = toLinear(d);
  c.eq3 = d;
  c.method = parseCalibrationMethod(method);
  return c;
}

std::vector<RepeatabilityEntry> randomEntries(std::mt19937& prng, int n) {
  std::normal_distribution<double> s(0.0, 0.5), o(0.0, 0.001);
  std::vector<RepeatabilityEntry> out;
  for (int i = 0; i < n; ++i) {
    for (const char* method : {"extremum", "ellipsoid"}) {
      RepeatabilityEntry e;
      e.label = "session" + std::to_string(i);
      e.method = method;
      e.accelerometer = eq3Sensor(Vec3(140 + s(prng), 139 + s(prng), 134 + s(prng)),
                                  Vec3(2.04 + o(prng), 2.0 + o(prng), 1.94 + o(prng)), method);
      e.magnetometer = eq3Sensor(Vec3(6.2 + 0.01 * s(prng), 6.2, 5.98),
                                 Vec3(2.74 + o(prng), 1.65, 2.26), method);
      out.push_back(e);
    }
  }
  return out;
}

// Every mean and σ against a direct two-pass computation (σ with N − 1, as the report).
TEST(Repeatability, TableMatchesDirectComputation) {
  std::mt19937 prng(42);
  const auto entries = randomEntries(prng, 10);
  const RepeatabilityTable t = computeRepeatability(entries);
  EXPECT_EQ(t.calibrations, 20u);
  ASSERT_EQ(t.rows.size(), 4u);  // mag extremum, mag ellipsoid, acc extremum, acc ellipsoid
  EXPECT_EQ(t.rows[0].sensor, SensorKind::kMagnetometer);
  EXPECT_EQ(t.rows[0].method, "extremum");
  EXPECT_EQ(t.rows[3].sensor, SensorKind::kAccelerometer);
  EXPECT_EQ(t.rows[3].method, "ellipsoid");
  for (const RepeatabilityRow& row : t.rows) {
    for (std::size_t k = 0; k < 6; ++k) {
      std::vector<double> v;
      for (const auto& e : entries) {
        if (e.method != row.method) continue;
        const SensorCalibration& s =
            row.sensor == SensorKind::kAccelerometer ? *e.accelerometer : *e.magnetometer;
        v.push_back(k < 3 ? s.eq3->S[k] : s.eq3->O[k - 3]);
      }
      double mean = 0.0;
      for (double x : v) mean += x / v.size();
      double ss = 0.0;
      for (double x : v) ss += (x - mean) * (x - mean);
      EXPECT_NEAR(row.stats[k].mean, mean, 1e-12 * std::abs(mean));
      EXPECT_NEAR(row.stats[k].stddev, std::sqrt(ss / (v.size() - 1)), 1e-12);
      EXPECT_EQ(row.stats[k].n, 10u);
    }
  }
  EXPECT_TRUE(t.drift.empty());  // no dates
}

// A parameter that drifts linearly in time gives its slope back exactly.
TEST(Repeatability, DriftOfALinearTrend) {
  std::vector<RepeatabilityEntry> entries;
  const double t0 = 1.7e9;
  for (int i = 0; i < 6; ++i) {
    RepeatabilityEntry e;
    e.label = std::to_string(i);
    e.method = "ellipsoid";
    e.time_unix_s = t0 + 86400.0 * 0.5 * i * i;  // uneven spacing
    const double days = 0.5 * i * i;
    e.accelerometer = eq3Sensor(Vec3(140.0 + 0.25 * days, 139, 134), Vec3(2.04, 2.0, 1.94),
                                "ellipsoid");
    entries.push_back(e);
  }
  const RepeatabilityTable t = computeRepeatability(entries);
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.drift.size(), 6u);
  const DriftTrend& sx = t.drift[0];
  EXPECT_EQ(sx.parameter, 0u);
  EXPECT_NEAR(sx.slope_per_day, 0.25, 1e-12);
  EXPECT_NEAR(sx.slope_sigma_per_day, 0.0, 1e-12);
  EXPECT_NEAR(sx.value_at_first, 140.0, 1e-10);
  EXPECT_NEAR(sx.span_days, 12.5, 1e-12);
  EXPECT_NEAR(t.drift[1].slope_per_day, 0.0, 1e-15);
}

// Full-model entries (no O/S) contribute diag(K) and 1/b.
TEST(Repeatability, FullModelEntries) {
  SensorCalibration full;
  full.model.K << 140, 0.5, 0, 0.5, 139, 0, 0, 0, 134;
  full.model.b = Vec3(0.5, 0.5, 0.5);
  const auto p = eq3Parameters(full);
  EXPECT_DOUBLE_EQ(p[0], 140.0);
  EXPECT_DOUBLE_EQ(p[4], 2.0);
}

TEST(Repeatability, TextCsvJson) {
  std::mt19937 prng(42);
  auto entries = randomEntries(prng, 4);
  for (std::size_t i = 0; i < entries.size(); ++i) entries[i].time_unix_s = 1.7e9 + 3600.0 * i;
  const RepeatabilityTable t = computeRepeatability(entries);
  const std::string text = repeatabilityText(t);
  EXPECT_NE(text.find("magnetometer"), std::string::npos);
  EXPECT_NE(text.find("Drift"), std::string::npos);
  const std::string csv = repeatabilityCsv(t);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header, "sensor,method,statistic,Sx,Sy,Sz,Ox,Oy,Oz");
  std::string first;
  std::getline(lines, first);
  EXPECT_EQ(first.rfind("magnetometer,extremum,mean,", 0), 0u);
  EXPECT_EQ(std::count(first.begin(), first.end(), ','), 8);
  const auto json = nlohmann::json::parse(repeatabilityJson(t));
  EXPECT_EQ(json["calibrations"], 8);
  EXPECT_EQ(json["table"].size(), 4u);
  EXPECT_NEAR(json["table"][2]["mean"]["Sx"].get<double>(), t.rows[2].stats[0].mean, 1e-9);
  EXPECT_EQ(json["sessions"].size(), 8u);
  EXPECT_EQ(json["drift"].size(), t.drift.size());
}

}  // namespace
}  // namespace geste::calib
