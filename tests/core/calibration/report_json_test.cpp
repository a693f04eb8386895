#include "core/calibration/report_json.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/calibration/source_checksum.h"
#include "core/model/calibration_json.h"
#include "calibration_test_support.h"

namespace geste::calib {
namespace {

// FIPS 180-2's test vectors.
TEST(SourceChecksum, KnownVectors) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string path = ::testing::TempDir() + "/geste_sha_test.bin";
  {
    std::ofstream out(path, std::ios::binary);
    std::string block(1'500'000, 'a');  // more than the 1 MiB read buffer
    out << block;
  }
  auto digest = fileSha256Hex(path);
  ASSERT_TRUE(digest.ok());
  EXPECT_EQ(*digest, sha256Hex(std::string(1'500'000, 'a')));
  std::remove(path.c_str());
  auto missing = fileSha256Hex(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
}

class ReportJson : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    testing::SimSpec spec;
    spec.duration_s = 60.0;
    auto sim = sim::simulate(testing::simOptions(spec));
    ASSERT_TRUE(sim.ok());
    auto r = calibrateSession(sim->session, CalibrationOptions{});
    ASSERT_TRUE(r.ok()) << r.error().message;
    report_ = new CalibrationReport(std::move(*r));
    ReportContext context;
    context.source_file = "tumble.txt";
    context.source_sha256 = sha256Hex("tumble");
    context.session_date = "2026-12-13T10:31:12";
    context.created_utc = "2026-12-14T08:00:00Z";
    context.additional.emplace_back("references", R"({"gravity_mps2": 9.81})");
    attachExtras(*report_, context);
  }
  static void TearDownTestSuite() { delete report_; }
  static CalibrationReport* report_;
};
CalibrationReport* ReportJson::report_ = nullptr;

// The extra keys docs/cli.md ("Calibration file") lists: method, residuals, coverage, σ of each parameter, verdict, samples
// used, source file and checksum, date.
TEST_F(ReportJson, ExtrasArePresent) {
  const auto j = nlohmann::json::parse(calibrationToJson(report_->calibration));
  EXPECT_EQ(j["format"], "geste-calibration");
  EXPECT_EQ(j["method"], "ellipsoid");
  EXPECT_EQ(j["verdict"], "good");
  EXPECT_EQ(j["source_file"], "tumble.txt");
  EXPECT_EQ(j["source_sha256"], sha256Hex("tumble"));
  EXPECT_EQ(j["session_date"], "2026-12-13T10:31:12");
  EXPECT_EQ(j["date"], "2026-12-14T08:00:00Z");
  EXPECT_EQ(j["references"]["gravity_mps2"], 9.81);
  EXPECT_EQ(j["vcc_source"], "channel");
  for (const char* sensor : {"accelerometer", "magnetometer"}) {
    const auto& s = j[sensor];
    EXPECT_EQ(s["method"], "ellipsoid");
    EXPECT_EQ(s["O"].size(), 3u);
    EXPECT_EQ(s["sigma"]["O"].size(), 3u);
    EXPECT_EQ(s["sigma"]["S"].size(), 3u);
    EXPECT_GT(s["sigma"]["S"][0].get<double>(), 0.0);
    EXPECT_GT(s["residual_rms_percent"]["before"].get<double>(), 0.0);
    EXPECT_GT(s["residual_rms_percent"]["after"].get<double>(), 0.0);
    EXPECT_GT(s["coverage"]["fraction"].get<double>(), 0.9);
    EXPECT_EQ(s["samples"]["total"], 12000);
    EXPECT_GT(s["samples"]["used"].get<int>(), 11000);
    EXPECT_EQ(s["verdict"], "good");
    EXPECT_TRUE(s.contains("condition_number"));
  }
  EXPECT_NEAR(j["checks"]["dip_angle_deg"].get<double>(), 26.0, 0.2);
}

// The file reads back through the model's reader, extras kept, numbers exact.
TEST_F(ReportJson, RoundTripsThroughTheCalibrationReader) {
  const std::string text = calibrationToJson(report_->calibration);
  auto back = parseCalibrationJson(text, "cal.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->accelerometer->eq3->S, report_->calibration.accelerometer->eq3->S);
  EXPECT_EQ(back->magnetometer->model.b, report_->calibration.magnetometer->model.b);
  EXPECT_EQ(calibrationToJson(*back), text);
}

TEST_F(ReportJson, SummaryText) {
  const std::string s = formatSummary(*report_);
  EXPECT_EQ(s.rfind("verdict: good\n", 0), 0u);
  EXPECT_NE(s.find("accelerometer (ellipsoid): good"), std::string::npos);
  EXPECT_NE(s.find("% before"), std::string::npos);
  EXPECT_NE(s.find("coverage"), std::string::npos);
  EXPECT_EQ(utcNowIso8601().size(), 20u);
}

}  // namespace
}  // namespace geste::calib
