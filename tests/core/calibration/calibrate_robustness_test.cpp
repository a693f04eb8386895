// What a calibration must survive or refuse: parasitic accelerations and a passing
// magnetic disturbance do not pull the fit; half a sphere is flagged with the right words; a
// session near metal is refused with that reason; plus the session-level contract (no Vcc
// channel, missing channels, cancel).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::relErr;
using testing::SimSpec;

bool anyReasonContains(const SensorReport& r, const std::string& text) {
  for (const std::string& reason : r.reasons) {
    if (reason.find(text) != std::string::npos) return true;
  }
  return false;
}

bool hasFinding(const SensorReport& r, FindingKind kind) {
  for (const Finding& f : r.findings) {
    if (f.kind == kind) return true;
  }
  return false;
}

// Each reason has its finding, in the same order, no worse than the sensor's verdict and no
// finding is worse than the verdict says.
void expectFindingsMatchReasons(const SensorReport& r) {
  ASSERT_EQ(r.findings.size(), r.reasons.size());
  Verdict worst_seen = Verdict::kGood;
  for (const Finding& f : r.findings) worst_seen = worst(worst_seen, f.level);
  EXPECT_EQ(worst_seen, r.verdict);
}

void expectEq3Within(const SensorReport& r, const sim::SensorTruth& truth, double o_tol,
                     double s_tol) {
  ASSERT_TRUE(r.calibration.eq3.has_value());
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(relErr(r.calibration.eq3->O[k], truth.eq3->O[k]), o_tol) << "O" << k;
    EXPECT_LT(relErr(r.calibration.eq3->S[k], truth.eq3->S[k]), s_tol) << "S" << k;
  }
}

// Adds the voltages an extra specific force `acc(t, f_true)` [m/s²] would give, over [t0, t1).
template <typename F>
void injectAcceleration(sim::SimulatedSession& s, double t0, double t1, F acc) {
  const Mat3 inverse = s.truth.device.accelerometer.model.K.inverse();
  Session& session = s.session;
  const std::vector<double>& vcc = session.find("vcc")->values;
  for (std::size_t i = 0; i < session.rows(); ++i) {
    const double t = session.time.at(i);
    if (t < t0 || t >= t1) continue;
    const Vec3 dv = vcc[i] * (inverse * acc(t, s.truth.series[i].specific_force_sensor_mps2));
    session.find("ax")->values[i] += dv.x();
    session.find("ay")->values[i] += dv.y();
    session.find("az")->values[i] += dv.z();
  }
}

// Bumps and shaking (4 m/s² at 5 Hz, four 0.8 s bursts) and a sustained push (1 m/s² along
// gravity for 3 s): the selection rejects them and the fit stays within the accuracy
// targets; a plain least-squares fit of every sample does not.
TEST(Robustness, ParasiticAccelerationsDoNotPullTheFit) {
  for (int seed : {11, 12, 13}) {
    SimSpec spec;
    spec.seed = seed;
    sim::ScenarioOptions o = testing::simOptions(spec);
    o.record_truth_samples = true;
    auto s = sim::simulate(o);
    ASSERT_TRUE(s.ok());
    for (double t0 : {10.0, 25.0, 41.0, 58.0}) {
      injectAcceleration(*s, t0, t0 + 0.8, [t0](double t, const Vec3&) -> Vec3 {
        const double w = 2.0 * kPi * 5.0 * (t - t0);
        return Vec3(4.0 * std::sin(w), 3.0 * std::cos(w), 4.0 * std::sin(w + 1.0));
      });
    }
    injectAcceleration(*s, 33.0, 36.0,
                       [](double, const Vec3& f) -> Vec3 { return f.normalized(); });
    CalibrationOptions options;
    options.sensors = {true, false};
    auto r = calibrateSession(s->session, options);
    ASSERT_TRUE(r.ok());
    const SensorReport& acc = *r->accelerometer;
    expectEq3Within(acc, s->truth.device.accelerometer, 2e-4, 1e-3);
    EXPECT_GT(acc.counts.rejected_motion, 4u * 140u);  // ≥ 0.7 s of each burst
    EXPECT_GT(acc.counts.rejected_norm, 300u);  // the push, less its edges (caught as motion)
    EXPECT_GE(acc.rejected_runs.size(), 5u);
    EXPECT_GT(acc.residuals.before_percent, 2.0 * acc.residuals.after_percent);
    // Without selection and loss, the same data are fitted far worse.
    CalibrationOptions plain = options;
    plain.selection.rounds = 0;
    plain.robust.loss = LossKind::kNone;
    auto p = calibrateSession(s->session, plain);
    ASSERT_TRUE(p.ok());
    double worst_plain = 0.0, worst = 0.0;
    for (int k = 0; k < 3; ++k) {
      worst_plain = std::max(worst_plain, relErr(p->accelerometer->calibration.eq3->S[k],
                                                 s->truth.device.accelerometer.eq3->S[k]));
      worst = std::max(worst, relErr(acc.calibration.eq3->S[k],
                                     s->truth.device.accelerometer.eq3->S[k]));
    }
    EXPECT_GT(worst_plain, 3.0 * worst);
  }
}

// Metal carried past the sensor during the tumble (4 s, field up to 1.6×): rejected, and the
// field's fit stays within the targets.
TEST(Robustness, PassingDisturbanceDoesNotPullTheFit) {
  for (int seed : {21, 22, 23}) {
    SimSpec spec;
    spec.seed = seed;
    sim::ScenarioOptions o = testing::simOptions(spec);
    o.extra_disturbances.push_back({30.0, 34.0, 1.6, 1.0});
    auto s = sim::simulate(o);
    ASSERT_TRUE(s.ok());
    auto r = calibrateSession(s->session, CalibrationOptions{});
    ASSERT_TRUE(r.ok());
    const SensorReport& mag = *r->magnetometer;
    expectEq3Within(mag, s->truth.device.magnetometer, 2e-4, 1e-3);
    EXPECT_GT(mag.counts.rejected_norm, 2u * 200u);
    EXPECT_LT(mag.counts.rejected_norm, 6u * 200u);
    EXPECT_GT(mag.residuals.all_max_abs_percent, 30.0);
    EXPECT_EQ(r->accelerometer->verdict, Verdict::kGood);  // the accelerometer did not see it
  }
}

// Half a sphere (the box never upside down): refused, not silently fitted, and the words say
// which way to turn it — physically: at rest the accelerometer reads +g along the axis that
// points up, so a tumble that never read −z never had +z pointing down.
TEST(Robustness, HalfSphereIsFlaggedWithTheMissingDirection) {
  for (int seed : {31, 32}) {
    SimSpec spec;
    spec.seed = seed;
    spec.hemisphere = true;
    auto s = sim::simulate(testing::simOptions(spec));
    ASSERT_TRUE(s.ok());
    auto r = calibrateSession(s->session, CalibrationOptions{});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->verdict, Verdict::kRefuse);
    const SensorReport& acc = *r->accelerometer;
    EXPECT_EQ(acc.verdict, Verdict::kRefuse);
    EXPECT_LT(acc.coverage.fraction, 0.6);
    ASSERT_FALSE(acc.coverage.missing.empty());
    EXPECT_EQ(acc.coverage.missing.front().axes, "-z");
    EXPECT_TRUE(anyReasonContains(acc, "turn the sensor so that +z points down"));
    // The medallion's field channels read −B: the missing readings are around −z, i.e. +z
    // never pointed along the field, which dips 64° below the horizontal.
    const SensorReport& mag = *r->magnetometer;
    EXPECT_EQ(mag.verdict, Verdict::kRefuse);
    EXPECT_TRUE(anyReasonContains(mag, "+z points along the magnetic field"));
    // No metal here: the tumble starts by turning about the vertical, which the accelerometer
    // cannot see (it reads "still") while the field vector turns with the sensor.
    EXPECT_FALSE(anyReasonContains(mag, "metal")) << seed;
    // The same reasons as data: the coverage found, its number the coverage's own.
    expectFindingsMatchReasons(acc);
    expectFindingsMatchReasons(mag);
    ASSERT_TRUE(hasFinding(acc, FindingKind::kCoverage));
    for (const Finding& f : acc.findings) {
      if (f.kind == FindingKind::kCoverage) {
        EXPECT_DOUBLE_EQ(f.value, 100.0 * acc.coverage.fraction);
        EXPECT_EQ(f.level, Verdict::kRefuse);
      }
    }
  }
}

// The report's weight-training bench: holds and slow moves with the field up to 2×.
TEST(Robustness, DisturbedSessionIsRefusedForMetal) {
  for (int seed : {1, 2, 3}) {
    SimSpec spec;
    spec.seed = seed;
    spec.scenario = sim::Scenario::kDisturbed;
    auto s = sim::simulate(testing::simOptions(spec));
    ASSERT_TRUE(s.ok());
    auto r = calibrateSession(s->session, CalibrationOptions{});
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->verdict, Verdict::kRefuse);
    EXPECT_EQ(r->magnetometer->verdict, Verdict::kRefuse);
    EXPECT_TRUE(anyReasonContains(*r->magnetometer, "metal")) << seed;
    EXPECT_FALSE(anyReasonContains(*r->magnetometer, "Fig.")) << seed;  // plain words
    ASSERT_TRUE(r->cross.still_field_change.has_value());
    EXPECT_GT(*r->cross.still_field_change, 0.3);
    expectFindingsMatchReasons(*r->magnetometer);
    EXPECT_TRUE(hasFinding(*r->magnetometer, FindingKind::kFieldChangedWhileStill) ||
                hasFinding(*r->magnetometer, FindingKind::kUnstableFieldNorm))
        << seed;
  }
}

// A clean tumble shows no metal: the field stays put while the sensor is still.
TEST(Robustness, CleanTumbleShowsNoMetal) {
  SimSpec spec;
  spec.seed = 41;
  auto s = sim::simulate(testing::simOptions(spec));
  ASSERT_TRUE(s.ok());
  auto r = calibrateSession(s->session, CalibrationOptions{});
  ASSERT_TRUE(r.ok());
  EXPECT_GE(r->cross.still_runs, 3u);  // the start, the pauses, the end
  ASSERT_TRUE(r->cross.still_field_change.has_value());
  EXPECT_LT(*r->cross.still_field_change, 0.01);
  EXPECT_NEAR(*r->cross.dip_angle_deg, 26.0, 0.05);
  EXPECT_FALSE(anyReasonContains(*r->magnetometer, "metal"));
  EXPECT_EQ(r->verdict, Verdict::kGood);
}

// A wrong site: the dip check says so, without refusing.
TEST(Robustness, WrongInclinationIsReported) {
  SimSpec spec;
  spec.seed = 42;
  auto s = sim::simulate(testing::simOptions(spec));
  ASSERT_TRUE(s.ok());
  CalibrationOptions options;
  options.inclination_deg = 40.0;  // the session was made at 64°
  auto r = calibrateSession(s->session, options);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->cross.expected_dip_angle_deg, 50.0, 1e-9);
  EXPECT_EQ(r->magnetometer->verdict, Verdict::kUsable);
  EXPECT_TRUE(anyReasonContains(*r->magnetometer, "wrong site or inclination"));
  expectFindingsMatchReasons(*r->magnetometer);
  ASSERT_TRUE(hasFinding(*r->magnetometer, FindingKind::kDipAngle));
  for (const Finding& f : r->magnetometer->findings) {
    if (f.kind != FindingKind::kDipAngle) continue;
    EXPECT_DOUBLE_EQ(f.value, *r->cross.dip_angle_deg);
    EXPECT_DOUBLE_EQ(f.limit, 50.0);
  }
}

// Without a Vcc channel the nominal 5 V is used: the supply's 0.2 mV noise no longer
// cancels, and the accuracy targets still hold.
TEST(Robustness, NoVccChannelUsesTheNominalSupply) {
  SimSpec spec;
  spec.seed = 51;
  auto s = sim::simulate(testing::simOptions(spec));
  ASSERT_TRUE(s.ok());
  Session without = s->session;
  std::erase_if(without.channels, [](const Channel& c) { return c.name == "vcc"; });
  auto r = calibrateSession(without, CalibrationOptions{});
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->vcc_measured);
  EXPECT_DOUBLE_EQ(r->calibration.vcc_V, 5.0);
  expectEq3Within(*r->accelerometer, s->truth.device.accelerometer, 2e-4, 1e-3);
  expectEq3Within(*r->magnetometer, s->truth.device.magnetometer, 2e-4, 1e-3);
}

// The 200 Hz sensor bandwidth the other tests leave out changes nothing measurable.
TEST(Robustness, SensorBandwidthChangesNothing) {
  SimSpec spec;
  spec.seed = 61;
  spec.bandwidth = true;
  auto s = sim::simulate(testing::simOptions(spec));
  ASSERT_TRUE(s.ok());
  auto r = calibrateSession(s->session, CalibrationOptions{});
  ASSERT_TRUE(r.ok());
  expectEq3Within(*r->accelerometer, s->truth.device.accelerometer, 2e-4, 1e-3);
  expectEq3Within(*r->magnetometer, s->truth.device.magnetometer, 2e-4, 1e-3);
}

TEST(Robustness, SessionContract) {
  SimSpec spec;
  spec.seed = 71;
  spec.duration_s = 30.0;
  auto s = sim::simulate(testing::simOptions(spec));
  ASSERT_TRUE(s.ok());
  // Only the field: no accelerometer entry, the still check still uses the accelerometer.
  CalibrationOptions mag_only;
  mag_only.sensors = {false, true};
  auto m = calibrateSession(s->session, mag_only);
  ASSERT_TRUE(m.ok());
  EXPECT_FALSE(m->accelerometer.has_value());
  EXPECT_FALSE(m->calibration.accelerometer.has_value());
  EXPECT_TRUE(m->calibration.magnetometer.has_value());
  EXPECT_GT(m->cross.still_runs, 0u);
  // A missing channel names itself.
  Session no_hz = s->session;
  no_hz.source_path = "tumble.txt";
  std::erase_if(no_hz.channels, [](const Channel& c) { return c.name == "hz"; });
  auto e = calibrateSession(no_hz, CalibrationOptions{});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind, ErrorKind::kInput);
  EXPECT_EQ(e.error().file, "tumble.txt");
  EXPECT_NE(e.error().message.find("'hz'"), std::string::npos);
  // Cancel.
  CalibrationOptions cancel;
  cancel.progress = [](double f) { return f < 0.3; };
  auto c = calibrateSession(s->session, cancel);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::kCancelled);
  // Invalid options are a usage error.
  CalibrationOptions bad;
  bad.gravity_mps2 = 0.0;
  auto b = calibrateSession(s->session, bad);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().kind, ErrorKind::kUsage);
  // A sensor never turned cannot be fitted at all: an error, not a verdict (the ratio to the
  // measured supply is constant: the channels follow Vcc, as a ratiometric output does).
  Session flat = s->session;
  const std::vector<double>& vcc = flat.find("vcc")->values;
  for (const char* name : {"ax", "ay", "az"}) {
    std::vector<double>& values = flat.find(name)->values;
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.5 * vcc[i];
  }
  auto f = calibrateSession(flat, CalibrationOptions{});
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind, ErrorKind::kProcessing);
}

}  // namespace
}  // namespace geste::calib
