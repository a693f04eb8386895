// The core names options by their field ("{rate_hz}"); the command line says them as its
// flags. These runs check that every message and warning still says the flags exactly as the
// CLI always wrote them, on stderr and in --json, and that no placeholder is left.

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using OptionFlagsCli = CliTest;

std::string testData(const std::string& relative) {
  return std::string(GESTE_TEST_DATA_DIR) + "/" + relative;
}

// The core's placeholders are gone from what the CLI prints.
void expectNoPlaceholder(const std::string& text) {
  for (const char* key : {"{rate_hz", "{columns", "{site", "{gravity_mps2", "{inclination_deg",
                          "{calibration", "{lowpass_hz", "{prefilter_hz", "{static_until_s",
                          "{sensors"}) {
    EXPECT_EQ(text.find(key), std::string::npos) << key << " in: " << text;
  }
}

TEST_F(OptionFlagsCli, AFileWithoutTimeAsksForTheRateFlag) {
  const std::string file = path("h7.txt");
  write(file, "2.45\t2.51\t3.14\t2.74\t1.65\t2.26\t5.00\n2.45\t2.51\t3.14\t2.74\t1.65\t2.26\t5.00\n");
  const Outcome r = geste({"info", file});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "geste: " + file +
                       ": no time column and no sample rate in the header: give the sample "
                       "rate with --rate HZ\n");
  // With the rate: the medallion order is assumed, and the warning names --columns.
  const Outcome ok = geste({"info", file, "--rate", "100", "--json"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  const nlohmann::json j = parseJsonOut(ok);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0], "no channel names; columns read in the medallion order ax ay az hx "
                              "hy hz vcc (use --columns to say otherwise)");
}

TEST_F(OptionFlagsCli, RateWarningsSayTheFlagAndItsValue) {
  const Outcome json = geste({"info", testData("ni-text/english_200hz.txt"), "--rate", "100",
                              "--json"});
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = parseJsonOut(json);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0], "--rate 100 Hz disagrees with the time column \"Time (s)\" "
                              "(200 Hz); the file's times are used");
  const Outcome text = geste({"info", testData("ni-text/english_200hz.txt"), "--rate", "100"});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("  - --rate 100 Hz disagrees with the time column"), std::string::npos)
      << text.out;
  expectNoPlaceholder(text.out);
}

TEST_F(OptionFlagsCli, ColumnAndSiteErrorsStartWithTheirFlag) {
  const Outcome empty = geste({"info", sampleData("static-poses.txt"), "--columns", "ax,,ay"});
  EXPECT_EQ(empty.status, 2);
  EXPECT_EQ(empty.err,
            "geste: --columns: item 2 is empty; expected a channel name, 'time' or '-'\n");
  const Outcome more = geste({"info", sampleData("static-poses.txt"), "--columns",
                              "time,ax,ay,az,hx,hy,hz,vcc,x,y"});
  EXPECT_EQ(more.status, 2);
  EXPECT_NE(more.err.find(": --columns gives 10 column roles but the file has 8 columns"),
            std::string::npos)
      << more.err;
  const Outcome site = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                              sampleCalibration(), "-o", path("a.csv"), "--site", "95,3"});
  EXPECT_EQ(site.status, 2);
  EXPECT_EQ(site.err,
            "geste: --site: item 1 (latitude): expected degrees from -90 to 90, found \"95\"\n");
}

TEST_F(OptionFlagsCli, FilterAndStaticIntervalErrorsNameTheirFlag) {
  const Outcome lowpass = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                                 sampleCalibration(), "-o", path("a.csv"), "--lowpass", "150"});
  EXPECT_EQ(lowpass.status, 1);
  EXPECT_NE(lowpass.err.find(": --lowpass: the cut-off 150 Hz must be below the Nyquist "
                             "frequency, 100 Hz (half the 200 Hz sample rate)\n"),
            std::string::npos)
      << lowpass.err;
  const Outcome prefilter = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                                   sampleCalibration(), "-o", path("a.csv"), "--prefilter",
                                   "150"});
  EXPECT_EQ(prefilter.status, 1);
  EXPECT_NE(prefilter.err.find(": --prefilter: the cut-off 150 Hz"), std::string::npos)
      << prefilter.err;
  const Outcome until = geste({"dynamic", sampleData("dynamic-z.txt"), "--calibration",
                               sampleCalibration(), "--axis", "z", "-o", path("d.csv"),
                               "--static-until", "0.001"});
  EXPECT_EQ(until.status, 1);
  EXPECT_NE(until.err.find(": --static-until 0.001 s leaves 1 samples before it (the session "
                           "starts at 0 s): at least 3 are needed\n"),
            std::string::npos)
      << until.err;
  for (const Outcome* r : {&lowpass, &prefilter, &until}) expectNoPlaceholder(r->err);
}

TEST_F(OptionFlagsCli, MissingChannelsPointAtTheColumnsFlag) {
  const Outcome r = geste({"calibrate", sampleData("calibration-tumble.txt"), "-o",
                           path("c.json"), "--columns", "time,ax,ay,az,hx,hy"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(": the session has no 'hz' channel (calibration needs hx hy hz; see "
                       "--columns)\n"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace geste::cli::testing
