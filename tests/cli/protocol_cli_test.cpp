// geste protocol, geste report and geste feedback through the built binary: the --json keys
// of every protocol (docs/cli.md), the CSV table, the reports' files, the decisions of a
// preset, and the exit statuses of bad usage and bad input.

#include <gtest/gtest.h>

#include <fstream>

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

class ProtocolCli : public CliTest {};

// Pages of a PDF written by Qt: one "/Type /Page" object per page (and one "/Type /Pages").
int pdfPages(const std::string& bytes) {
  int pages = 0;
  for (std::size_t at = bytes.find("/Type /Page"); at != std::string::npos;
       at = bytes.find("/Type /Page", at + 1)) {
    if (bytes.compare(at, 12, "/Type /Pages") != 0) ++pages;
  }
  return pages;
}

void expectKeys(const nlohmann::json& object, std::initializer_list<const char*> keys) {
  for (const char* k : keys) EXPECT_TRUE(object.contains(k)) << "missing key " << k;
}

TEST_F(ProtocolCli, LiftingJsonKeysAndValues) {
  const Outcome r = geste({"protocol", sampleData("guided-lift.txt"), "--protocol", "lifting",
                           "--calibration", sampleCalibration(), "--mass", "40", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = parseJsonOut(r);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["protocol"], "lifting");
  expectKeys(j, {"file", "reps", "set", "mass_kg", "samples", "sample_rate_hz", "warnings"});
  ASSERT_EQ(j["reps"].size(), 5u);
  for (const auto& rep : j["reps"]) {
    expectKeys(rep, {"start_s", "end_s", "peak_velocity_mps", "mean_velocity_mps", "range_m",
                     "peak_power_w", "mean_power_w"});
    // The sample's truth: 0.625 m/s peak, 130.8 W mean concentric power, 0.5 m.
    EXPECT_NEAR(rep["peak_velocity_mps"].get<double>(), 0.625, 0.03);
    EXPECT_NEAR(rep["mean_power_w"].get<double>(), 130.8, 6.5);
    EXPECT_NEAR(rep["range_m"].get<double>(), 0.5, 0.02);
  }
  expectKeys(j["set"], {"reps", "velocity_loss_pct"});
  EXPECT_EQ(j["set"]["reps"], 5);
}

TEST_F(ProtocolCli, ArcheryHoldsCyclicJsonKeys) {
  Outcome r = geste({"protocol", sampleData("archery-draw.txt"), "--protocol", "archery",
                     "--calibration", sampleCalibration(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = parseJsonOut(r);
  EXPECT_EQ(j["protocol"], "archery");
  ASSERT_EQ(j["shots"].size(), 1u);
  expectKeys(j["shots"][0], {"draw_start_s", "anchor_s", "release_s", "holding_s", "smoothness"});
  EXPECT_NEAR(j["shots"][0]["release_s"].get<double>(), 12.0, 0.006);
  EXPECT_EQ(j["shots"][0]["smooth"], true);

  r = geste({"protocol", sampleData("static-poses.txt"), "--protocol", "holds", "--calibration",
             sampleCalibration(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  j = parseJsonOut(r);
  EXPECT_EQ(j["protocol"], "holds");
  ASSERT_EQ(j["holds"].size(), 8u);
  expectKeys(j["holds"][0], {"start_s", "end_s", "duration_s", "roll_deg", "pitch_deg", "yaw_deg"});

  // A cyclic session made here, with its start marker at 3 s.
  const std::string cyclic = path("cyclic.txt");
  ASSERT_EQ(geste({"simulate", "cyclic", "--seed", "3", "--device-seed", "2007", "-o", cyclic})
                .status,
            0);
  r = geste({"protocol", cyclic, "--protocol", "cyclic", "--calibration", sampleCalibration(),
             "--start-marker", "3", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  j = parseJsonOut(r);
  EXPECT_EQ(j["protocol"], "cyclic");
  expectKeys(j, {"cycles", "cadence_hz", "reaction"});
  ASSERT_GE(j["cycles"].size(), 15u);
  expectKeys(j["cycles"][0], {"start_s", "duration_s"});
  EXPECT_NEAR(j["reaction"]["reaction_time_s"].get<double>(), 0.25, 0.01);
}

TEST_F(ProtocolCli, CsvTableHasTheJsonKeysAsColumns) {
  const std::string csv = path("reps.csv");
  const Outcome r = geste({"protocol", sampleData("guided-lift.txt"), "--protocol", "lifting",
                           "--calibration", sampleCalibration(), "-o", csv});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto rows = lines(read(csv));
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].rfind("rep,start_s,end_s,peak_velocity_mps,mean_velocity_mps,range_m,", 0), 0u)
      << rows[0];
  // Without --mass the power cells are empty.
  EXPECT_NE(rows[1].find(",,"), std::string::npos);
}

TEST_F(ProtocolCli, ReportsArePdfAndHtmlInBothLanguages) {
  const std::string pdf = path("lift.pdf");
  Outcome r = geste({"report", sampleData("guided-lift.txt"), "--protocol", "lifting",
                     "--calibration", sampleCalibration(), "--mass", "40", "--athlete",
                     "A. Martin", "-o", pdf});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string bytes = read(pdf);
  EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
  EXPECT_GT(bytes.size(), 10000u);
  EXPECT_EQ(pdfPages(bytes), 1);
  // A long table (60 cycles) still makes one page, the rows beyond the page counted.
  const std::string strokes = path("strokes.txt");
  ASSERT_EQ(geste({"simulate", "cyclic", "--seed", "4", "--device-seed", "2007", "--cycles", "60",
                   "-o", strokes})
                .status,
            0);
  const std::string many = path("strokes.pdf");
  r = geste({"report", strokes, "--protocol", "cyclic", "--calibration", sampleCalibration(),
             "-o", many});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(pdfPages(read(many)), 1);
  EXPECT_TRUE(r.err.empty()) << r.err;  // no Qt chatter on stderr
  const std::string html = path("arc.html");
  r = geste({"report", sampleData("archery-draw.txt"), "--protocol", "archery",
             "--calibration", sampleCalibration(), "--lang", "fr", "-o", html});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read(html);
  EXPECT_NE(text.find("Rapport pour l'entra"), std::string::npos);
  EXPECT_NE(text.find("Tir à l'arc"), std::string::npos);
  EXPECT_NE(text.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(text.find(">12,0"), std::string::npos);  // the release (12.005 s), decimal comma
  r = geste({"report", sampleData("archery-draw.txt"), "--protocol", "archery",
             "--calibration", sampleCalibration(), "-o", path("arc.docx")});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::ifstream(path("arc.docx")).good());
}

TEST_F(ProtocolCli, FeedbackPresetOnTheArcherySample) {
  const Outcome r = geste({"feedback", sampleData("archery-draw.txt"), "--preset",
                           "archery-smooth-draw", "--calibration", sampleCalibration(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = parseJsonOut(r);
  ASSERT_EQ(j["decisions"].size(), 1u);
  EXPECT_EQ(j["decisions"][0]["label"], "release");
  EXPECT_NEAR(j["decisions"][0]["time_s"].get<double>(), 12.0, 0.01);
  // The same with blocks of 17 samples.
  const Outcome b = geste({"feedback", sampleData("archery-draw.txt"), "--preset",
                           "archery-smooth-draw", "--calibration", sampleCalibration(),
                           "--block", "17", "--json"});
  ASSERT_EQ(b.status, 0);
  EXPECT_EQ(parseJsonOut(b)["decisions"], j["decisions"]);
}

TEST_F(ProtocolCli, UsageAndInputErrors) {
  // No calibration for the medallion: usage.
  Outcome r = geste({"protocol", sampleData("guided-lift.txt"), "--protocol", "lifting"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--calibration"), std::string::npos);
  r = geste({"protocol", sampleData("guided-lift.txt"), "--protocol", "rowing",
             "--calibration", sampleCalibration()});
  EXPECT_EQ(r.status, 2);
  r = geste({"protocol", sampleData("archery-draw.txt"), "--protocol", "archery", "--mass", "3",
             "--calibration", sampleCalibration()});
  EXPECT_EQ(r.status, 2);
  // A session without the still start the lift needs: exit 1 and what to do.
  const std::string bad = path("no-still.txt");
  ASSERT_EQ(geste({"simulate", "archery", "--seed", "2", "--duration", "6", "-o", bad}).status, 0);
  r = geste({"protocol", sampleData("dynamic-z.txt"), "--protocol", "cyclic", "--calibration",
             sampleCalibration(), "--start-marker", "500"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("start marker"), std::string::npos) << r.err;
  r = geste({"protocol", path("missing.txt"), "--protocol", "holds", "--calibration",
             sampleCalibration()});
  EXPECT_EQ(r.status, 1);
}

}  // namespace
}  // namespace geste::cli::testing

namespace geste::cli::testing {
namespace {

TEST_F(ProtocolCli, ArcheryWithTheBundledBowSensor) {
  const Outcome r = geste({"protocol", sampleData("archery-draw.txt"), "--protocol", "archery",
                           "--calibration", sampleCalibration(), "--bow",
                           sampleData("archery-bow.txt"), "--bow-calibration",
                           sampleData("archery-bow.truth-calibration.json"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = parseJsonOut(r);
  ASSERT_TRUE(j["bow"].is_object());
  EXPECT_NEAR(j["bow"]["clock_offset_s"].get<double>(), 0.37, 0.0025);
  EXPECT_TRUE(j["shots"][0].contains("differential_holding_rms_mps2"));
  EXPECT_EQ(geste({"protocol", sampleData("archery-draw.txt"), "--protocol", "archery",
                   "--calibration", sampleCalibration(), "--bow-calibration",
                   sampleCalibration()})
                .status,
            2);
}

}  // namespace
}  // namespace geste::cli::testing
