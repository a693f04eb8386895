// The sample sessions in data/ are what the simulator makes with the commands listed
// in data/README.md (scripts/make-sample-data.sh): if this fails after a change to the
// simulator, regenerate them with that script.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/ni_text_writer.h"
#include "core/model/calibration_json.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"
#include "test_support/test_support.h"

namespace geste::sim {
namespace {

using test_support::slurp;

const std::string kData = GESTE_SOURCE_DATA_DIR;

TEST(SampleData, ArcheryDrawIsTheSimulatorsOutputByteForByte) {
  // geste simulate archery --seed 14 --device-seed 2007 --variant fr
  //   --start 2007-04-24T10:12:30.000
  ScenarioOptions o;
  o.scenario = Scenario::kArchery;
  o.seed = 14;
  o.device_seed = 2007;
  auto s = simulate(o);
  ASSERT_TRUE(s.ok());
  io::NiTextWriteOptions w;
  w.variant = io::NiTextVariant::kFrench;
  w.year = 2007;
  w.month = 4;
  w.day = 24;
  w.hour = 10;
  w.minute = 12;
  w.second = 30;
  w.millisecond = 0;
  std::ostringstream out;
  ASSERT_TRUE(io::writeNiText(s->session, out, w).ok());
  const std::string shipped = slurp(kData + "/archery-draw.txt");
  ASSERT_FALSE(shipped.empty());
  EXPECT_TRUE(out.str() == shipped) << "data/archery-draw.txt is stale: run scripts/make-sample-data.sh";
}

TEST(SampleData, ArcheryBowIsTheSimulatorsOutputByteForByte) {
  // geste simulate archery-bow --seed 14 --device-seed 2008 --variant fr
  //   --start 2007-04-24T10:12:29.630
  ScenarioOptions o;
  o.scenario = Scenario::kArcheryBow;
  o.seed = 14;
  o.device_seed = 2008;
  auto s = simulate(o);
  ASSERT_TRUE(s.ok());
  io::NiTextWriteOptions w;
  w.variant = io::NiTextVariant::kFrench;
  w.year = 2007;
  w.month = 4;
  w.day = 24;
  w.hour = 10;
  w.minute = 12;
  w.second = 29;
  w.millisecond = 630;
  std::ostringstream out;
  ASSERT_TRUE(io::writeNiText(s->session, out, w).ok());
  const std::string shipped = slurp(kData + "/archery-bow.txt");
  ASSERT_FALSE(shipped.empty());
  EXPECT_TRUE(out.str() == shipped) << "data/archery-bow.txt is stale: run scripts/make-sample-data.sh";
}

TEST(SampleData, OneTrueCalibrationForEverySession) {
  auto cal = readCalibrationFile(kData + "/calibration-tumble.truth-calibration.json");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  const DeviceTruth device = drawDevice(DeviceOptions{}, 2007, 5.0);
  EXPECT_EQ(cal->accelerometer->model.K, device.accelerometer.model.K);
  EXPECT_EQ(cal->magnetometer->model.b, device.magnetometer.model.b);
  for (const char* name : {"calibration-tumble", "static-poses", "dynamic-z", "archery-draw",
                           "guided-lift", "magnetic-disturbance"}) {
    const auto j = nlohmann::json::parse(slurp(kData + "/" + name + ".truth.json"));
    EXPECT_EQ(j["device_seed"], 2007) << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(j["calibration"]["accelerometer"]["S"][k].get<double>(),
                device.accelerometer.eq3->S[k])
          << name;
      EXPECT_EQ(j["calibration"]["magnetometer"]["O"][k].get<double>(),
                device.magnetometer.eq3->O[k])
          << name;
    }
  }
}

}  // namespace
}  // namespace geste::sim
