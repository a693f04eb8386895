// The result on disk: docs/cli.md's columns in their order for each mode and option, the
// flag columns, refusals for curves the run did not compute, the `# key: value` description,
// and a CSV that reads back (readSession) to the same doubles bit for bit.

#include "core/pipeline/export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/session_reader.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

class ExportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    static_ = testing::simulateScenario(sim::Scenario::kStatic, 8, 2007);
    dynamic_ = testing::simulateScenario(sim::Scenario::kDynamicZ, 8, 2007);
  }
  ProcessingResult run(const sim::SimulatedSession& s, Mode mode, ResultContents contents = {},
                       std::optional<double> mass = std::nullopt) {
    ProcessingOptions o;
    o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
    o.mode = mode;
    o.contents = contents;
    o.mass_kg = mass;
    auto r = process(s.session, o);
    EXPECT_TRUE(r.ok()) << r.error().toString();
    return std::move(*r);
  }
  Names names(const ProcessingResult& r, const ExportOptions& o) {
    auto t = exportTable(r, o);
    EXPECT_TRUE(t.ok()) << t.error().toString();
    return t->names();
  }
  static sim::SimulatedSession static_, dynamic_;
};
sim::SimulatedSession ExportTest::static_, ExportTest::dynamic_;

TEST_F(ExportTest, StaticColumnsInInterfacesOrder) {
  const ProcessingResult r = run(static_, Mode::kStatic);
  EXPECT_EQ(names(r, {}), (Names{"time_s", "roll_deg", "pitch_deg", "yaw_deg"}));
  ExportOptions all;
  all.quaternion = all.flags = all.calibrated = true;
  EXPECT_EQ(names(r, all),
            (Names{"time_s", "roll_deg", "pitch_deg", "yaw_deg", "q_w", "q_x", "q_y", "q_z",
                   "moving", "disturbed", "no_attitude", "gravity_norm_error_mps2",
                   "field_norm_error", "dip_error_deg", "acc_x_mps2", "acc_y_mps2",
                   "acc_z_mps2", "acc_norm_mps2", "field_x", "field_y", "field_z",
                   "field_norm"}));
}

TEST_F(ExportTest, DynamicColumnsInInterfacesOrder) {
  const ProcessingResult plain = run(dynamic_, Mode::kDynamic);
  EXPECT_EQ(names(plain, {}),
            (Names{"time_s", "ax_mps2", "ay_mps2", "az_mps2", "vx_mps", "vy_mps", "vz_mps",
                   "px_m", "py_m", "pz_m", "axial_field_deviation"}));
  const ProcessingResult massive = run(dynamic_, Mode::kDynamic, {}, 40.0);
  ExportOptions o;
  o.angle = o.flags = true;
  EXPECT_EQ(names(massive, o),
            (Names{"time_s", "ax_mps2", "ay_mps2", "az_mps2", "vx_mps", "vy_mps", "vz_mps",
                   "px_m", "py_m", "pz_m", "fx_N", "fy_N", "fz_N", "power_W",
                   "axial_field_deviation", "theta_deg", "disturbed", "no_attitude",
                   "unconstrained"}));
}

TEST_F(ExportTest, CurvesTheRunDidNotComputeAreRefused) {
  const ProcessingResult lean = run(static_, Mode::kStatic, {false, false, false, false});
  for (auto set : {&ExportOptions::quaternion, &ExportOptions::flags,
                   &ExportOptions::calibrated, &ExportOptions::angle}) {
    ExportOptions o;
    o.*set = true;
    auto t = exportTable(lean, o);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.error().kind, ErrorKind::kUsage);
  }
  // contentsFor() gives what each export needs.
  ExportOptions o;
  o.quaternion = o.flags = o.calibrated = true;
  const ProcessingResult enough = run(static_, Mode::kStatic, contentsFor(o));
  EXPECT_TRUE(exportTable(enough, o).ok());
}

TEST_F(ExportTest, WrittenFileReadsBackBitForBitWithItsDescription) {
  const ProcessingResult r = run(dynamic_, Mode::kDynamic, {}, 2.0);
  ExportOptions o;
  o.flags = o.quaternion = o.angle = true;
  auto table = exportTable(r, o);
  ASSERT_TRUE(table.ok());
  ProcessingOptions options;
  options.mode = Mode::kDynamic;
  options.mass_kg = 2.0;
  const auto meta = describeRun(dynamic_.session, options, r, "device.json");
  const fs::path path = fs::temp_directory_path() / "geste_pipeline_export_test.csv";
  ASSERT_TRUE(writeResultCsv(path.string(), r, *table, meta).ok());

  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("# software: geste ", 0), 0u) << first;
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const char* line : {"# calibration: device.json\n", "# mode: dynamic\n",
                           "# free_axis: z\n", "# mass_kg: 2\n", "# filter: none\n",
                           "# gravity_mps2: 9.81\n", "# inclination_deg: 64\n",
                           "# static_interval_s: "}) {
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }

  auto back = io::readSession(path.string());
  ASSERT_TRUE(back.ok()) << back.error().toString();
  const std::vector<io::CsvColumn>& columns = table->columns();
  ASSERT_EQ(back->channels.size(), columns.size());
  ASSERT_EQ(back->rows(), r.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    SCOPED_TRACE(columns[c].name);
    EXPECT_EQ(back->channels[c].source_name, columns[c].name);
    for (std::size_t i = 0; i < r.size(); ++i) {
      ASSERT_EQ(back->channels[c].values[i], columns[c].values[i]) << i;
    }
  }
  for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(back->time.at(i), r.time.at(i));
  fs::remove(path);
}

TEST_F(ExportTest, FlagColumnsAreZeroOrOneFromTheBits) {
  ProcessingResult r = run(static_, Mode::kStatic);
  r.flags[3] = kFlagMoving | kFlagNoAttitude;
  ExportOptions o;
  o.flags = true;
  auto t = exportTable(r, o);
  ASSERT_TRUE(t.ok());
  const auto& c = t->columns();
  EXPECT_EQ(c[3].name, "moving");
  EXPECT_EQ(c[3].values[3], 1.0);
  EXPECT_EQ(c[4].values[3], 0.0);  // disturbed
  EXPECT_EQ(c[5].values[3], 1.0);  // no_attitude
  // A moved table keeps its columns valid (they point into storage it owns).
  ExportTable moved = std::move(*t);
  EXPECT_EQ(moved.columns()[5].values[3], 1.0);
  EXPECT_EQ(moved.columns()[0].values.data(), r.roll_deg.data());  // a view, not a copy
}

// --with-reliability: `reliable` from kUnreliableFlags, `filtered` from kFlagUnfiltered when
// the run low-passed anything, after every other group; the flag group's owned columns and
// these two share one store that must not move.
TEST_F(ExportTest, ReliabilityColumnsComeLastFromTheFlags) {
  ProcessingResult r = run(static_, Mode::kStatic);
  r.flags[3] = kFlagMoving | kFlagUnfiltered;
  r.flags[4] = kFlagNoAttitude | kFlagUnfiltered;
  r.flags[5] = kFlagDisturbed;
  r.flags[6] = kFlagUnfiltered;  // a reliable sample in a stretch too short for the filter
  ExportOptions o;
  o.flags = o.calibrated = o.quaternion = o.reliability = true;
  auto t = exportTable(r, o);
  ASSERT_TRUE(t.ok()) << t.error().toString();
  const Names n = t->names();
  ASSERT_EQ(n.size(), 24u);
  EXPECT_EQ(n[22], "reliable");
  EXPECT_EQ(n[23], "filtered");
  const auto& c = t->columns();
  EXPECT_EQ(c[7].values[3], 1.0);  // moving, still valid beside the two below
  const std::vector<double> reliable(c[21].values.begin(), c[21].values.begin() + 8);
  EXPECT_EQ(reliable, (std::vector<double>{1, 1, 1, 0, 0, 1, 1, 1}));
  // The run was not low-passed: nothing is filtered.
  for (const double f : c[22].values) ASSERT_EQ(f, 0.0);
  r.summary.lowpass_stretches = 2;
  auto lowpassed = exportTable(r, o);
  ASSERT_TRUE(lowpassed.ok());
  const std::vector<double> filtered(lowpassed->columns()[22].values.begin(),
                                     lowpassed->columns()[22].values.begin() + 8);
  EXPECT_EQ(filtered, (std::vector<double>{1, 1, 1, 0, 0, 1, 0, 1}));
  // The dynamic mode's samples are not judged so.
  ProcessingResult d = run(dynamic_, Mode::kDynamic);
  ExportOptions reliability;
  reliability.reliability = true;
  auto refused = exportTable(d, reliability);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::pipeline
