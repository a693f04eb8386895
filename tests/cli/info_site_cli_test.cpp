// geste info and geste site through the binary.

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using InfoCli = CliTest;
using SiteCli = CliTest;

TEST_F(InfoCli, JsonDescribesASampleSession) {
  const Outcome r = geste({"info", sampleData("static-poses.txt"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["format"], "ni-text");
  EXPECT_EQ(j["rows"], 10800);
  EXPECT_EQ(j["sample_rate_hz"], 200.0);
  EXPECT_EQ(j["channels"], (nlohmann::json{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  EXPECT_EQ(j["time_column"], true);
  EXPECT_TRUE(j["warnings"].is_array());
}

TEST_F(InfoCli, SummaryWithoutJsonIsText) {
  const Outcome r = geste({"info", sampleData("archery-draw.txt")});  // French variant
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(r.out.empty());
  EXPECT_NE(r.out.front(), '{');
}

TEST_F(InfoCli, ABadCellIsReportedAtItsLineAndColumn) {
  const std::string bad = path("bad.txt");
  write(bad,
        "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\n"
        "0.000\t1\t2\t3\t4\t5\t6\n0.005\t1\t2\tx3\t4\t5\t6\n");
  const Outcome r = geste({"info", bad, "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(hasFileLineColumn(r.err, "bad.txt")) << r.err;
  EXPECT_NE(r.err.find("bad.txt:3:11:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // no JSON for a failure
}

TEST_F(InfoCli, MissingFileFailsAndWrongUsageIsStatus2) {
  const Outcome missing = geste({"info", path("nope.txt")});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("nope.txt"), std::string::npos) << missing.err;
  EXPECT_EQ(geste({"info"}).status, 2);  // no FILE
  EXPECT_EQ(geste({"info", sampleData("static-poses.txt"), "--bogus"}).status, 2);
  EXPECT_EQ(geste({"info", sampleData("static-poses.txt"), "--rate", "-5"}).status, 2);
  EXPECT_EQ(geste({}).status, 2);  // no command
  EXPECT_EQ(geste({"frobnicate"}).status, 2);
  const Outcome version = geste({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("geste ", 0), 0u) << version.out;
}

TEST_F(SiteCli, JsonGivesTheSitesReferences) {
  const Outcome r =
      geste({"site", "--lat", "48.85", "--lon", "2.35", "--date", "2026-06-01", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  for (const char* key : {"gravity_mps2", "declination_deg", "inclination_deg",
                          "total_intensity_nT", "north_nT", "east_nT", "down_nT", "model"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["gravity_mps2"].get<double>(), 9.8097, 0.001);
  EXPECT_NEAR(j["inclination_deg"].get<double>(), 64.4, 0.5);  // Paris
  EXPECT_EQ(j["model"], "WMM2025");
}

TEST_F(SiteCli, OutOfRangeIsUsageAndOutOfModelIsAFailure) {
  EXPECT_EQ(geste({"site", "--lat", "100", "--lon", "2"}).status, 2);
  EXPECT_EQ(geste({"site", "--lon", "2"}).status, 2);
  const Outcome late =
      geste({"site", "--lat", "48", "--lon", "2", "--date", "2040-01-01", "--json"});
  EXPECT_EQ(late.status, 1);
  EXPECT_NE(late.err.find("WMM2025"), std::string::npos) << late.err;
  EXPECT_TRUE(late.out.empty());
}

}  // namespace
}  // namespace geste::cli::testing
