// geste attitude through the binary: docs/cli.md's columns, the options, the failures.

#include <cmath>
#include <sstream>

#include "cli_test_support.h"
#include "core/calibration/source_checksum.h"

namespace geste::cli::testing {
namespace {

using AttitudeCli = CliTest;

std::vector<double> row(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

TEST_F(AttitudeCli, WritesTimeRollPitchYawForEverySample) {
  const Outcome r = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                           sampleCalibration(), "-o", path("a.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // quiet without --json
  const std::vector<std::string> l = lines(read(path("a.csv")));
  ASSERT_EQ(l.size(), 10801u);
  EXPECT_EQ(l[0], "time_s,roll_deg,pitch_deg,yaw_deg");
  for (std::size_t i = 1; i < l.size(); i += 97) {
    const std::vector<double> v = row(l[i]);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_DOUBLE_EQ(v[0], (i - 1) / 200.0);
    EXPECT_GT(v[1], -180.0);
    EXPECT_LE(v[1], 180.0);
    EXPECT_GE(v[2], -90.0);
    EXPECT_LE(v[2], 90.0);
    EXPECT_GT(v[3], -180.0);
    EXPECT_LE(v[3], 180.0);
  }
  // The first hold is flat and faces north (static-poses: pose 0, 0, 0).
  const std::vector<double> first = row(l[400]);
  EXPECT_NEAR(first[1], 0.0, 1.0);
  EXPECT_NEAR(first[2], 0.0, 1.0);
  EXPECT_NEAR(first[3], 0.0, 2.0);
}

TEST_F(AttitudeCli, OptionalColumnsJsonAndMetadata) {
  const Outcome r = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                           sampleCalibration(), "--method", "wahba", "--lowpass", "2", "--order",
                           "4", "--with-quaternion", "--with-flags", "--with-calibrated",
                           "--with-metadata", "--json", "-o", path("a.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["command"], "attitude");
  EXPECT_EQ(j["samples"], 10800);
  EXPECT_EQ(j["no_attitude"], 0);
  EXPECT_TRUE(j["warnings"].is_array());
  const std::string text = read(path("a.csv"));
  const std::string header = csvHeader(text);
  EXPECT_EQ(header,
            "time_s,roll_deg,pitch_deg,yaw_deg,q_w,q_x,q_y,q_z,moving,disturbed,no_attitude,"
            "gravity_norm_error_mps2,field_norm_error,dip_error_deg,acc_x_mps2,acc_y_mps2,"
            "acc_z_mps2,acc_norm_mps2,field_x,field_y,field_z,field_norm");
  EXPECT_EQ(j["columns"].size(), 22u);
  EXPECT_EQ(text.rfind("# software: geste ", 0), 0u);
  for (const char* key : {"# method: wahba\n",
                          "# filter: butterworth lowpass order 4, 2 Hz, "
                          "zero-phase (angles)\n",
                          "# gravity_mps2: 9.81\n", "# inclination_deg: 64\n", "# calibration: "}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

TEST_F(AttitudeCli, SiteAndOverridesChangeTheReferences) {
  const Outcome site =
      geste({"attitude", sampleData("static-poses.txt"), "--calibration", sampleCalibration(),
             "--site", "48.85,2.35,35,2026-06-01", "--json", "-o", path("a.csv")});
  ASSERT_EQ(site.status, 0) << site.err;
  EXPECT_NEAR(parseJsonOut(site)["inclination_deg"].get<double>(), 64.4, 0.5);
  const Outcome over = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                              sampleCalibration(), "--site", "48.85,2.35", "--inclination", "60",
                              "--gravity", "9.8", "--json", "-o", path("a.csv")});
  ASSERT_EQ(over.status, 0) << over.err;
  EXPECT_EQ(parseJsonOut(over)["inclination_deg"], 60.0);
  EXPECT_EQ(geste({"attitude", sampleData("static-poses.txt"), "--calibration", sampleCalibration(),
                   "--true-north", "-o", path("b.csv")})
                .status,
            2);
  EXPECT_EQ(geste({"attitude", sampleData("static-poses.txt"), "--calibration", sampleCalibration(),
                   "--site", "48.85", "-o", path("b.csv")})
                .status,
            2);
}

TEST_F(AttitudeCli, WrongUsageIsStatus2AndWritesNothing) {
  const std::string in = sampleData("static-poses.txt"), cal = sampleCalibration();
  EXPECT_EQ(geste({"attitude", in, "-o", path("a.csv")}).status, 2);   // no calibration
  EXPECT_EQ(geste({"attitude", in, "--calibration", cal}).status, 2);  // no -o
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--method", "svd", "-o", path("a.csv")}).status,
      2);
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--lowpass", "0", "-o", path("a.csv")}).status,
      2);
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--lowpass", "nan", "-o", path("a.csv")}).status,
      2);
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--order", "0", "-o", path("a.csv")}).status, 2);
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--inclination", "95", "-o", path("a.csv")})
          .status,
      2);
  EXPECT_EQ(
      geste({"attitude", in, "--calibration", cal, "--profile", "imu", "-o", path("a.csv")}).status,
      2);
  EXPECT_TRUE(files().empty());
}

TEST_F(AttitudeCli, InputErrorsAreFileLineColumnAndLeaveTheOldOutputIntact) {
  write(path("a.csv"), "previous results\n");
  write(path("bad.txt"),
        "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\n"
        "0.000\t2.4\t2.5\t2.9\t1.4\t3.0\t2.9\n0.005\t2.4\t2.5\t2.9\t1.4\t3,0\t2.9\n");
  const Outcome session = geste({"attitude", path("bad.txt"), "--calibration", sampleCalibration(),
                                 "-o", path("a.csv"), "--json"});
  EXPECT_EQ(session.status, 1);
  EXPECT_TRUE(hasFileLineColumn(session.err, "bad.txt")) << session.err;
  EXPECT_TRUE(session.out.empty());
  write(path("cal.json"),
        "{\n  \"format\": \"geste-calibration\",\n  \"version\": 1,\n"
        "  \"accelerometer\": {\"O\": [1, 2], \"S\": [1, 2, 3]}\n}\n");
  const Outcome cal = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                             path("cal.json"), "-o", path("a.csv")});
  EXPECT_EQ(cal.status, 1);
  EXPECT_NE(cal.err.find("cal.json"), std::string::npos) << cal.err;
  EXPECT_NE(cal.err.find("accelerometer.O"), std::string::npos) << cal.err;
  const Outcome none = geste(
      {"attitude", path("nothing.txt"), "--calibration", sampleCalibration(), "-o", path("a.csv")});
  EXPECT_EQ(none.status, 1);
  // A filter the session cannot take (above Nyquist): a processing failure.
  const Outcome nyquist = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                                 sampleCalibration(), "--lowpass", "150", "-o", path("a.csv")});
  EXPECT_EQ(nyquist.status, 1);
  EXPECT_NE(nyquist.err.find("--lowpass"), std::string::npos) << nyquist.err;
  // Every failure left the old file as it was, and no temporary beside it.
  EXPECT_EQ(read(path("a.csv")), "previous results\n");
  EXPECT_EQ(files(), (std::vector<std::string>{"a.csv", "bad.txt", "cal.json"}));
}

TEST_F(AttitudeCli, GenericProfileReadsPhysicalUnitsWithoutCalibration) {
  // A flat, north-facing IMU in m/s² and µT (+B field, 64° dip), CSV with a time column.
  std::string csv = "time_s,ax,ay,az,hx,hy,hz\n";
  for (int i = 0; i < 200; ++i) {
    csv += std::to_string(i * 0.01) + ",0,0,9.81," +
           std::to_string(20.0 * std::cos(64 * M_PI / 180)) + ",0," +
           std::to_string(-20.0 * std::sin(64 * M_PI / 180)) + "\n";
  }
  write(path("imu.csv"), csv);
  const Outcome r = geste({"attitude", path("imu.csv"), "--profile", "generic", "--with-flags",
                           "--json", "-o", path("a.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> l = lines(read(path("a.csv")));
  ASSERT_EQ(l.size(), 201u);
  const std::vector<double> v = row(l[100]);
  EXPECT_NEAR(v[1], 0.0, 1e-6);
  EXPECT_NEAR(v[2], 0.0, 1e-6);
  EXPECT_NEAR(v[3], 0.0, 1e-6);
  // The field is 20 units, not 1: every sample is flagged disturbed, and said so in the JSON.
  EXPECT_EQ(parseJsonOut(r)["disturbed"], 200);
}

// --threads changes the speed only: a session large enough to be read in parts (> 16 MB),
// processed and written with 1, 3 and all threads, gives the same bytes; a negative count is
// wrong usage.
TEST_F(AttitudeCli, TheThreadCountChangesNoByteOfTheOutput) {
  const Outcome simulated =
      geste({"simulate", "calibration", "--rate", "1000", "--duration", "240", "--seed", "3",
             "-o", path("long.txt"), "--truth-calibration", path("long.json")});
  ASSERT_EQ(simulated.status, 0) << simulated.err;
  ASSERT_GT(read(path("long.txt")).size(), std::size_t{16} << 20);
  std::string first;
  for (const char* threads : {"1", "3", "0"}) {
    const std::string out = path(std::string("t") + threads + ".csv");
    const Outcome r = geste({"attitude", path("long.txt"), "--calibration", path("long.json"),
                             "--lowpass", "2", "--threads", threads, "-o", out});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = read(out);
    EXPECT_EQ(lines(text).size(), 240001u);
    if (first.empty()) {
      first = text;
    } else {
      EXPECT_TRUE(text == first) << threads << " threads";
    }
  }
  const Outcome refused = geste({"attitude", path("long.txt"), "--calibration",
                                 path("long.json"), "--threads", "-1", "-o", path("x.csv")});
  EXPECT_EQ(refused.status, 2);
}

// The columns of a CSV row by header name.
std::vector<double> column(const std::string& text, const std::string& name) {
  const std::vector<std::string> l = lines(text);
  std::size_t header = 0;
  while (header < l.size() && l[header].rfind("# ", 0) == 0) ++header;
  std::istringstream names(l.at(header));
  std::size_t index = 0;
  for (std::string cell; std::getline(names, cell, ',') && cell != name;) ++index;
  std::vector<double> out;
  for (std::size_t i = header + 1; i < l.size(); ++i) out.push_back(row(l[i]).at(index));
  return out;
}

// --lowpass on the archery sample: the release shock's samples (moving) are left unfiltered
// and each reliable stretch is filtered on its own; --with-reliability says which rows are
// which, the metadata and --json count them, the short stretches are warned about.
TEST_F(AttitudeCli, LowpassFiltersTheReliableStretchesApart) {
  const Outcome r = geste({"attitude", sampleData("archery-draw.txt"), "--calibration",
                           sampleCalibration(), "--lowpass", "2", "--with-flags",
                           "--with-reliability", "--with-metadata", "--json", "-o",
                           path("a.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read(path("a.csv"));
  EXPECT_EQ(csvHeader(text),
            "time_s,roll_deg,pitch_deg,yaw_deg,moving,disturbed,no_attitude,"
            "gravity_norm_error_mps2,field_norm_error,dip_error_deg,reliable,filtered");
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["moving"], 406);
  EXPECT_EQ(j["unreliable"], 406);
  EXPECT_EQ(j["unfiltered"], 446);
  EXPECT_NE(text.find("# filter: butterworth lowpass order 5, 2 Hz, zero-phase (angles: 5 "
                      "reliable stretches filtered apart; 446 samples unfiltered: 406 moving or "
                      "without an attitude, 40 in 13 stretches too short for the filter)\n"),
            std::string::npos);
  EXPECT_NE(r.err.find("geste: warning: --lowpass: 40 reliable samples are not filtered"),
            std::string::npos)
      << r.err;
  const std::vector<double> moving = column(text, "moving");
  const std::vector<double> reliable = column(text, "reliable");
  const std::vector<double> filtered = column(text, "filtered");
  ASSERT_EQ(reliable.size(), 2960u);
  std::size_t unfiltered = 0;
  for (std::size_t i = 0; i < reliable.size(); ++i) {
    ASSERT_EQ(reliable[i], 1.0 - moving[i]) << i;
    if (moving[i] == 1.0) {
      ASSERT_EQ(filtered[i], 0.0) << i;
    }
    unfiltered += filtered[i] == 0.0 ? 1 : 0;
  }
  EXPECT_EQ(unfiltered, 446u);
  EXPECT_EQ(reliable[2401], 0.0);  // t = 12.005 s: the release jolt
  EXPECT_EQ(filtered[2390], 1.0);  // t = 11.95 s: the anchor, filtered

  // Without --lowpass nothing is filtered.
  const Outcome plain = geste({"attitude", sampleData("archery-draw.txt"), "--calibration",
                               sampleCalibration(), "--with-reliability", "-o", path("b.csv")});
  ASSERT_EQ(plain.status, 0) << plain.err;
  for (const double f : column(read(path("b.csv")), "filtered")) ASSERT_EQ(f, 0.0);
  // The dynamic mode has no such columns.
  EXPECT_EQ(geste({"dynamic", sampleData("dynamic-z.txt"), "--calibration", sampleCalibration(),
                   "--axis", "z", "--with-reliability", "-o", path("c.csv")})
                .status,
            2);
}

// --lowpass-across-unreliable is one pass over every sample: the bytes geste wrote before the
// low-pass filtered around unreliable samples. The digest is of the file made by the build of
// commit 1350c3c (the last without the rule) with
//   geste attitude data/archery-draw.txt --calibration data/calibration-tumble.truth-calibration.json
//         --lowpass 2 --with-flags -o OUT.csv
// (the filters give the same bits on every machine: docs/dsp.md, "The kernel").
TEST_F(AttitudeCli, LowpassAcrossUnreliableWritesTheOnePassBytes) {
  const Outcome r = geste({"attitude", sampleData("archery-draw.txt"), "--calibration",
                           sampleCalibration(), "--lowpass", "2", "--lowpass-across-unreliable",
                           "--with-flags", "-o", path("a.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(calib::sha256Hex(read(path("a.csv"))),
            "fb1d3e3ac89202194222c6e2297b4948ab62d09b19c0a2f65f1bf701d5346456");
  const Outcome stretched = geste({"attitude", sampleData("archery-draw.txt"), "--calibration",
                                   sampleCalibration(), "--lowpass", "2", "--with-flags", "-o",
                                   path("b.csv")});
  ASSERT_EQ(stretched.status, 0) << stretched.err;
  EXPECT_NE(read(path("a.csv")), read(path("b.csv")));
}

// A session without unreliable samples gives the same bytes either way (one stretch).
TEST_F(AttitudeCli, WithoutUnreliableSamplesTheRuleChangesNoByte) {
  for (const char* order : {"5", "2"}) {
    const Outcome a = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                             sampleCalibration(), "--lowpass", "2", "--order", order,
                             "--with-flags", "--with-metadata", "-o", path("a.csv")});
    const Outcome b = geste({"attitude", sampleData("static-poses.txt"), "--calibration",
                             sampleCalibration(), "--lowpass", "2", "--order", order,
                             "--with-flags", "--with-metadata", "--lowpass-across-unreliable",
                             "-o", path("b.csv")});
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_TRUE(read(path("a.csv")) == read(path("b.csv"))) << order;
    EXPECT_NE(read(path("a.csv")).find("zero-phase (angles)\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace geste::cli::testing
