// geste calibrate and geste analyze through the binary.

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using CalibrateCli = CliTest;
using AnalyzeCli = CliTest;

TEST_F(CalibrateCli, EllipsoidOnTheSampleTumbleIsGoodAndReadable) {
  const Outcome r = geste({"calibrate", sampleData("calibration-tumble.txt"), "--method",
                           "ellipsoid", "-o", path("cal.json"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = parseJsonOut(r);
  EXPECT_EQ(report["verdict"], "good");
  const nlohmann::json cal = nlohmann::json::parse(read(path("cal.json")));
  EXPECT_EQ(cal["format"], "geste-calibration");
  EXPECT_EQ(cal["accelerometer"]["S"].size(), 3u);
  EXPECT_EQ(cal["magnetometer"]["O"].size(), 3u);
  // The calibration it wrote is one the attitude command accepts.
  const Outcome a = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                           path("cal.json"), "-o", path("a.csv")});
  EXPECT_EQ(a.status, 0) << a.err;
}

TEST_F(CalibrateCli, NearMetalTheCalibrationIsRefusedAndNotWritten) {
  const Outcome r = geste({"calibrate", sampleData("magnetic-disturbance.txt"), "--method",
                           "ellipsoid", "-o", path("cal.json")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("refused"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty());
}

TEST_F(CalibrateCli, WrongUsageIsStatus2) {
  EXPECT_EQ(geste({"calibrate", sampleData("calibration-tumble.txt"), "--method", "magic", "-o",
                   path("c.json")})
                .status,
            2);
  EXPECT_EQ(geste({"calibrate", sampleData("calibration-tumble.txt"), "--method", "ellipsoid",
                   "--sensor", "gyro", "-o", path("c.json")})
                .status,
            2);
  EXPECT_TRUE(files().empty());
}

TEST_F(AnalyzeCli, JsonReportOfASampleSession) {
  const Outcome r = geste({"analyze", sampleData("static-poses.txt"), "--calibration",
                           sampleCalibration(), "--static-periods", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["rows"], 10800);
  EXPECT_TRUE(j.contains("disturbance"));
  // Near metal the disturbance is counted.
  const Outcome md = geste({"analyze", sampleData("magnetic-disturbance.txt"), "--calibration",
                            sampleCalibration(), "--json"});
  ASSERT_EQ(md.status, 0) << md.err;
  EXPECT_GT(parseJsonOut(md)["disturbance"]["samples_flagged"].get<long>(), 0);
}

TEST_F(AnalyzeCli, MissingCalibrationIsUsageAndABadOneAFailure) {
  EXPECT_EQ(geste({"analyze", sampleData("static-poses.txt")}).status, 2);
  write(path("bad.json"), "{\"format\": \"geste-calibration\", \"version\": 1,\n  oops}\n");
  const Outcome r = geste(
      {"analyze", sampleData("static-poses.txt"), "--calibration", path("bad.json"), "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(hasFileLineColumn(r.err, "bad.json")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace geste::cli::testing
