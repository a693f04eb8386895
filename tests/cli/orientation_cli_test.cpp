// geste orientation and geste evaluate through the binary: the BROAD scores with the
// benchmark's method, the orientation CSV's columns, a 9-axis CSV with units in its headers
// (checked against the closed form of a constant turn), the failures.

#include <cmath>
#include <sstream>

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using OrientationCli = CliTest;

std::string broad(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/broad/" + name + ".hdf5";
}

TEST_F(OrientationCli, EvaluateScoresABroadTrialAsTheBenchmarkDoes) {
  const Outcome r = geste({"evaluate", broad("03_undisturbed_slow_rotation_C"), "--filter", "vqf",
                           "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["trial"], "03_undisturbed_slow_rotation_C");
  EXPECT_EQ(j["filter"], "vqf");
  // The VQF reference implementation's figures (tests/data/broad/published.json).
  EXPECT_NEAR(j["total_rmse_deg"].get<double>(), 1.93, 0.1);
  EXPECT_NEAR(j["heading_rmse_deg"].get<double>(), 1.88, 0.1);
  EXPECT_NEAR(j["inclination_rmse_deg"].get<double>(), 0.42, 0.1);
  EXPECT_EQ(j["samples"], 34385);

  const Outcome six = geste({"evaluate", broad("03_undisturbed_slow_rotation_C"), "--6d",
                             "--json"});
  ASSERT_EQ(six.status, 0) << six.err;
  const nlohmann::json k = parseJsonOut(six);
  EXPECT_TRUE(k["total_rmse_deg"].is_null());  // a 6D heading is arbitrary
  EXPECT_TRUE(k["heading_rmse_deg"].is_null());
  EXPECT_LT(k["inclination_rmse_deg"].get<double>(), 1.0);

  // Madgwick on the rates as read is the benchmark's published 1.768°; with the bias at rest
  // removed first it does better (Madgwick has no bias estimation of its own).
  const Outcome text = geste({"evaluate", broad("24_disturbed_tapping_A"), "--filter",
                              "madgwick"});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Total        1.768 deg RMSE"), std::string::npos) << text.out;
  const Outcome bias = geste({"evaluate", broad("24_disturbed_tapping_A"), "--filter",
                              "madgwick", "--gyro-calibration", "bias", "--json"});
  ASSERT_EQ(bias.status, 0) << bias.err;
  EXPECT_LT(parseJsonOut(bias)["total_rmse_deg"].get<double>(), 1.6);
}

TEST_F(OrientationCli, OrientationOfABroadTrialWritesTheContractColumns) {
  const Outcome r = geste({"orientation", broad("11_undisturbed_slow_translation_B"), "--filter",
                           "vqf", "--with-bias", "--with-flags", "-o", path("q.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read(path("q.csv"));
  EXPECT_EQ(csvHeader(text),
            "time_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg,gyro_bias_x_rps,gyro_bias_y_rps,"
            "gyro_bias_z_rps,rest,mag_disturbed");
  EXPECT_GT(lines(text).size(), 50000u);
}

// A sensor lying flat, turning about the vertical at 10 °/s for 20 s, logged as a 9-axis CSV in
// deg/s, m/s² and µT: yaw grows at 10 °/s from 0, roll and pitch stay 0 (9D: from the field's
// north; 6D: from the start heading, 0 here too).
TEST_F(OrientationCli, NineAxisCsvWithUnitsFollowsAConstantTurn) {
  std::ostringstream csv;
  csv << "time (s),ax (m/s^2),ay (m/s^2),az (m/s^2),gx (deg/s),gy (deg/s),gz (deg/s),"
         "mx (uT),my (uT),mz (uT)\n";
  const double rate_dps = 10.0, inclination = 64.0 * M_PI / 180.0, field = 48.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 100.0;
    const double yaw = rate_dps * t * M_PI / 180.0;
    // Earth field (NWU, +B) in sensor coordinates: Rz(yaw)ᵀ·(cos I, 0, −sin I)·|B|.
    const double bx = field * std::cos(inclination), bz = -field * std::sin(inclination);
    csv << t << ",0,0,9.81,0,0," << rate_dps << ',' << bx * std::cos(yaw) << ','
        << -bx * std::sin(yaw) << ',' << bz << '\n';
  }
  write(path("turn.csv"), csv.str());
  for (const char* mode : {"9d", "6d"}) {
    std::vector<std::string> args = {"orientation", path("turn.csv"), "--gyro-calibration", "none",
                                     "-o", path(std::string("t") + mode + ".csv")};
    if (std::string(mode) == "6d") args.push_back("--6d");
    const Outcome r = geste(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> rows = lines(read(path(std::string("t") + mode + ".csv")));
    ASSERT_EQ(rows.size(), 2002u);
    // The last row: t = 20 s, yaw = 200° = −160°.
    std::vector<double> v;
    std::stringstream ss(rows.back());
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 8u);
    EXPECT_DOUBLE_EQ(v[0], 20.0);
    EXPECT_NEAR(v[5], 0.0, 0.01) << mode;      // roll
    EXPECT_NEAR(v[6], 0.0, 0.01) << mode;      // pitch
    // 9D: the field's heading. 6D: the gyro's from the start; the filters apply each rate
    // sample over the step ending at it, the first one included, so the 6D heading is one
    // step (0.1°) ahead of the closed form from t = 0.
    const double yaw = std::string(mode) == "6d" ? -159.9 : -160.0;
    EXPECT_NEAR(v[7], yaw, 0.01) << mode;
  }
}

TEST_F(OrientationCli, Failures) {
  write(path("acc.csv"), "time,ax,ay,az,hx,hy,hz\n0,0,0,9.8,20,0,-40\n0.01,0,0,9.8,20,0,-40\n"
                   "0.02,0,0,9.8,20,0,-40\n");
  Outcome r = geste({"orientation", path("acc.csv"), "-o", path("o.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gx gy gz"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"acc.csv"});  // nothing written

  r = geste({"evaluate", path("acc.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not an HDF5 file"), std::string::npos) << r.err;

  r = geste({"evaluate", broad("03_undisturbed_slow_rotation_C"), "--filter", "kalman"});
  EXPECT_EQ(r.status, 2);

  r = geste({"orientation", broad("03_undisturbed_slow_rotation_C"), "--kinematics", "-o",
             path("o.csv")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--with-acceleration"), std::string::npos) << r.err;

  r = geste({"evaluate", path("missing.hdf5")});
  EXPECT_EQ(r.status, 1);
}

}  // namespace
}  // namespace geste::cli::testing
