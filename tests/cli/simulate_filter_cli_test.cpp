// geste simulate and geste filter through the binary.

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using SimulateCli = CliTest;
using FilterCli = CliTest;

TEST_F(SimulateCli, WritesASessionItsTruthAndItsCalibration) {
  const Outcome r =
      geste({"simulate", "static", "--seed", "3", "--duration", "5", "-o", path("s.txt"), "--truth",
             path("s.truth.json"), "--truth-calibration", path("s.cal.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"s.cal.json", "s.truth.json", "s.txt"}));
  const nlohmann::json truth = nlohmann::json::parse(read(path("s.truth.json")));
  EXPECT_EQ(truth["scenario"], "static");
  EXPECT_EQ(nlohmann::json::parse(read(path("s.cal.json")))["format"], "geste-calibration");
  const Outcome info = geste({"info", path("s.txt"), "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(parseJsonOut(info)["rows"], 1000);  // 5 s at 200 Hz
  // The same seeds give the same bytes.
  ASSERT_EQ(geste({"simulate", "static", "--seed", "3", "--duration", "5", "-o", path("again.txt")})
                .status,
            0);
  EXPECT_EQ(read(path("s.txt")), read(path("again.txt")));
}

TEST_F(SimulateCli, UnknownScenarioIsUsageAndAMissingFolderLeavesNothing) {
  EXPECT_EQ(geste({"simulate", "juggling", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(geste({"simulate", "static"}).status, 2);  // no -o
  const Outcome r = geste({"simulate", "static", "-o", path("no/such/folder/x.txt")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("x.txt"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty());
}

TEST_F(FilterCli, LowpassKeepsTheColumnsAndTheTime) {
  const Outcome r = geste({"filter", sampleData("static-poses.txt"), "--lowpass", "2", "-o",
                           path("f.csv"), "--with-metadata"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read(path("f.csv"));
  EXPECT_EQ(text.rfind("# ", 0), 0u);
  EXPECT_EQ(csvHeader(text), "time_s,Ax (V),Ay (V),Az (V),Hx (V),Hy (V),Hz (V),Vcc (V)");
  const Outcome info = geste({"info", path("f.csv"), "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(parseJsonOut(info)["rows"], 10800);
}

TEST_F(FilterCli, UsageAndProcessingErrorsLeaveNoFile) {
  EXPECT_EQ(geste({"filter", sampleData("static-poses.txt"), "-o", path("f.csv")}).status, 2);
  EXPECT_EQ(geste({"filter", sampleData("static-poses.txt"), "--lowpass", "2", "--highpass", "1",
                   "-o", path("f.csv")})
                .status,
            2);
  EXPECT_EQ(geste({"filter", sampleData("static-poses.txt"), "--lowpass", "2", "--order", "11",
                   "-o", path("f.csv")})
                .status,
            2);
  // 150 Hz is above the 100 Hz Nyquist frequency of a 200 Hz session.
  const Outcome r =
      geste({"filter", sampleData("static-poses.txt"), "--lowpass", "150", "-o", path("f.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(r.err.empty());
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace geste::cli::testing
