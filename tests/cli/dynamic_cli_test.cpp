// geste dynamic through the binary: docs/cli.md's columns, the constraint warning, the
// static interval, the failures.

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using DynamicCli = CliTest;

TEST_F(DynamicCli, EarthAccelerationVelocityPositionAndTheConstraint) {
  const Outcome r = geste({"dynamic", sampleData("dynamic-z.txt"), "--calibration",
                           sampleCalibration(), "--axis", "z", "--json", "-o", path("d.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // a constrained motion: no warning
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["command"], "dynamic");
  EXPECT_EQ(j["unconstrained"], 0);
  EXPECT_EQ(j["static_interval"]["automatic"], true);
  EXPECT_NEAR(j["static_interval"]["end_s"].get<double>(), 3.0, 0.1);  // the 3 s still start
  EXPECT_LT(j["axial_field"]["rms_deviation"].get<double>(), 0.002);
  const std::string text = read(path("d.csv"));
  EXPECT_EQ(csvHeader(text),
            "time_s,ax_mps2,ay_mps2,az_mps2,vx_mps,vy_mps,vz_mps,px_m,py_m,"
            "pz_m,axial_field_deviation");
  EXPECT_EQ(lines(text).size(), 5274u);  // 26.365 s at 200 Hz, plus the header
}

TEST_F(DynamicCli, MassAngleFlagsAndMetadata) {
  const Outcome r =
      geste({"dynamic", sampleData("guided-lift.txt"), "--calibration", sampleCalibration(),
             "--axis", "z", "--mass", "40", "--lowpass", "2", "--with-angle", "--with-flags",
             "--with-quaternion", "--with-metadata", "-o", path("d.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read(path("d.csv"));
  EXPECT_EQ(csvHeader(text),
            "time_s,ax_mps2,ay_mps2,az_mps2,vx_mps,vy_mps,vz_mps,px_m,py_m,pz_m,fx_N,fy_N,fz_N,"
            "power_W,axial_field_deviation,theta_deg,q_w,q_x,q_y,q_z,disturbed,no_attitude,"
            "unconstrained");
  for (const char* key : {"# mode: dynamic\n", "# free_axis: z\n", "# mass_kg: 40\n",
                          "# filter: butterworth lowpass order 5, 2 Hz, zero-phase "
                          "(earth-frame acceleration)\n",
                          "# static_interval_s: "}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(geste({"dynamic", sampleData("guided-lift.txt"), "--calibration", sampleCalibration(),
                   "--axis", "z", "--mass", "40", "--no-kinematics", "-o", path("e.csv")})
                .status,
            2);
}

TEST_F(DynamicCli, AnUnconstrainedMotionIsWarnedAbout) {
  // static-poses turns about every axis: z is not the only free axis.
  const Outcome r =
      geste({"dynamic", sampleData("static-poses.txt"), "--calibration", sampleCalibration(),
             "--axis", "z", "--with-flags", "--json", "-o", path("d.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("geste: warning: the motion was not constrained to the free axis z"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_GT(j["unconstrained"].get<long>(), 1000);
  EXPECT_FALSE(j["warnings"].empty());
}

TEST_F(DynamicCli, AGivenStaticInterval) {
  const Outcome r =
      geste({"dynamic", sampleData("dynamic-z.txt"), "--calibration", sampleCalibration(), "--axis",
             "z", "--static-until", "2", "--json", "-o", path("d.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["static_interval"]["automatic"], false);
  EXPECT_NEAR(j["static_interval"]["end_s"].get<double>(), 2.0, 1e-9);
  const Outcome early =
      geste({"dynamic", sampleData("dynamic-z.txt"), "--calibration", sampleCalibration(), "--axis",
             "z", "--static-until", "0.001", "-o", path("d2.csv")});
  EXPECT_EQ(early.status, 1);
  EXPECT_NE(early.err.find("dynamic-z.txt"), std::string::npos) << early.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"d.csv"}));
}

TEST_F(DynamicCli, NoStillStartFailsWithAHintAndNoFile) {
  // A shaker vibrates from the first sample to the last.
  ASSERT_EQ(geste({"simulate", "shaker", "--duration", "3", "-o", path("shake.txt"),
                   "--truth-calibration", path("shake.cal.json")})
                .status,
            0);
  const Outcome r = geste({"dynamic", path("shake.txt"), "--calibration", path("shake.cal.json"),
                           "--axis", "z", "-o", path("d.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--static-until"), std::string::npos) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"shake.cal.json", "shake.txt"}));
}

TEST_F(DynamicCli, WrongUsageIsStatus2) {
  const std::string in = sampleData("dynamic-z.txt"), cal = sampleCalibration();
  EXPECT_EQ(geste({"dynamic", in, "--calibration", cal, "-o", path("d.csv")}).status, 2);
  EXPECT_EQ(geste({"dynamic", in, "--calibration", cal, "--axis", "w", "-o", path("d.csv")}).status,
            2);
  EXPECT_EQ(geste({"dynamic", in, "--calibration", cal, "--axis", "z", "--mass", "-3", "-o",
                   path("d.csv")})
                .status,
            2);
  EXPECT_EQ(geste({"dynamic", in, "--calibration", cal, "--axis", "z", "--static-until", "inf",
                   "-o", path("d.csv")})
                .status,
            2);
  EXPECT_EQ(geste({"dynamic", in, "--axis", "z", "-o", path("d.csv")}).status, 2);
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace geste::cli::testing
