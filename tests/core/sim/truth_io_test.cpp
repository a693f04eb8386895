// The truth files: JSON keys and values, the CSV's header and rows, and the true calibration
// read back through the calibration reader of the model.

#include "core/sim/truth_io.h"

#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/model/calibration_json.h"
#include "sim_test_support.h"
#include "test_support/test_support.h"

namespace geste::sim {
namespace {

namespace fs = std::filesystem;

class TruthFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("geste_truth_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

using test_support::slurp;

TEST_F(TruthFiles, JsonCarriesTheSessionsTruth) {
  ScenarioOptions o;
  o.scenario = Scenario::kDynamicZ;
  o.seed = 17;
  o.device_seed = 2007;
  const SimulatedSession s = testing::run(o);
  ASSERT_TRUE(writeTruthJson(path("t.json"), s).ok());
  const auto j = nlohmann::json::parse(slurp(path("t.json")));
  EXPECT_EQ(j["format"], "geste-simulation-truth");
  EXPECT_EQ(j["scenario"], "dynamic-z");
  EXPECT_EQ(j["seed"], 17);
  EXPECT_EQ(j["device_seed"], 2007);
  EXPECT_EQ(j["rate_hz"], 200.0);
  EXPECT_EQ(j["samples"], s.truth.samples);
  EXPECT_EQ(j["gravity_mps2"], 9.81);
  EXPECT_EQ(j["inclination_deg"], 64.0);
  EXPECT_EQ(j["polarity"], "-B");
  EXPECT_EQ(j["free_axis"], "z");
  EXPECT_TRUE(j["mass_kg"].is_null());
  EXPECT_EQ(j["chain"]["quantization"]["lsb_V"], 20.0 / 65536.0);
  EXPECT_EQ(j["chain"]["noise"]["accel_V"], 0.7e-3);
  // Exact doubles: the O/S read back are the device's.
  const auto& acc = j["calibration"]["accelerometer"];
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(acc["O"][k].get<double>(), s.truth.device.accelerometer.eq3->O[k]);
    EXPECT_EQ(acc["S"][k].get<double>(), s.truth.device.accelerometer.eq3->S[k]);
  }
  ASSERT_EQ(j["phases"].size(), s.truth.phases.size());
  EXPECT_EQ(j["phases"][0]["label"], "still");
  EXPECT_EQ(j["phases"][1]["label"], "push-1");
  ASSERT_EQ(j["holds"].size(), s.truth.holds.size());
  EXPECT_EQ(j["holds"][0]["start_s"], 0.0);
  EXPECT_EQ(j["initial_attitude"]["yaw_deg"], 0.0);
}

TEST_F(TruthFiles, JsonOfLiftingAndDisturbed) {
  ScenarioOptions o;
  o.scenario = Scenario::kLifting;
  const auto lift = nlohmann::json::parse(truthJsonText(testing::run(o)));
  EXPECT_EQ(lift["mass_kg"], 40.0);
  EXPECT_EQ(lift["reps"].size(), 5u);
  EXPECT_EQ(lift["parameters"]["lift_m"], 0.5);
  o.scenario = Scenario::kDisturbed;
  const auto dist = nlohmann::json::parse(truthJsonText(testing::run(o)));
  ASSERT_EQ(dist["disturbances"].size(), 3u);
  EXPECT_NEAR(dist["disturbances"][1]["peak_field_norm"].get<double>(), 2.0, 1e-12);
  EXPECT_NE(dist["disturbances"][1]["peak_inclination_deg"].get<double>(), 64.0);
}

TEST_F(TruthFiles, CsvHasOneRowPerSampleWithExactNumbers) {
  ScenarioOptions o;
  o.scenario = Scenario::kArchery;
  const SimulatedSession s = testing::run(o);
  ASSERT_TRUE(writeTruthCsv(path("t.csv"), s).ok());
  std::ifstream in(path("t.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, truthCsvHeader());
  EXPECT_EQ(line.substr(0, 7), "time_s,");
  const std::size_t columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  EXPECT_EQ(columns, 32u);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ASSERT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1, columns);
    if (rows == 1234) {
      // px_m is column 18 (0-based 17): read back bit for bit.
      std::size_t start = 0;
      for (int c = 0; c < 17; ++c) start = line.find(',', start) + 1;
      const std::string cell = line.substr(start, line.find(',', start) - start);
      double v = 0;
      std::from_chars(cell.data(), cell.data() + cell.size(), v);
      EXPECT_EQ(v, s.truth.series[1234].pos_earth_m.x());
      EXPECT_EQ(line.substr(line.rfind(',') + 1),
                s.truth.phases[static_cast<std::size_t>(s.truth.series[1234].phase_id)].label);
    }
    ++rows;
  }
  EXPECT_EQ(rows, s.truth.samples);
  // Nothing else was left in the folder (atomic write).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(TruthFiles, CsvNeedsTheRecordedSeries) {
  ScenarioOptions o;
  o.record_truth_samples = false;
  const SimulatedSession s = testing::run(o);
  EXPECT_TRUE(s.truth.series.empty());
  EXPECT_FALSE(writeTruthCsv(path("t.csv"), s).ok());
  EXPECT_FALSE(fs::exists(path("t.csv")));
}

TEST_F(TruthFiles, TrueCalibrationReadsBackExactly) {
  for (bool full : {false, true}) {
    ScenarioOptions o;
    o.device_seed = 2007;
    o.device.full_model = full;
    o.duration_s = 1.0;
    const SimulatedSession s = testing::run(o);
    ASSERT_TRUE(writeTrueCalibration(path("cal.json"), s.truth).ok());
    auto cal = readCalibrationFile(path("cal.json"));
    ASSERT_TRUE(cal.ok()) << cal.error().toString();
    ASSERT_TRUE(cal->accelerometer && cal->magnetometer);
    EXPECT_EQ(cal->vcc_V, 5.0);
    EXPECT_EQ(cal->accelerometer->model.K, s.truth.device.accelerometer.model.K);
    EXPECT_EQ(cal->accelerometer->model.b, s.truth.device.accelerometer.model.b);
    EXPECT_EQ(cal->magnetometer->model.K, s.truth.device.magnetometer.model.K);
    EXPECT_EQ(cal->magnetometer->model.b, s.truth.device.magnetometer.model.b);
    EXPECT_EQ(cal->accelerometer->reference_norm, 9.81);
    EXPECT_EQ(cal->accelerometer->method, CalibrationMethod::kTruth);
    EXPECT_EQ(cal->accelerometer->eq3.has_value(), !full);
  }
}

}  // namespace
}  // namespace geste::sim
