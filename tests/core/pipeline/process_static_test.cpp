// process() in static mode on synthetic generic-profile sessions whose attitude is known
// exactly (noise-free readings made from chosen rotations), and its edges: the ±180° seams
// under the low-pass, unusable samples, errors, progress and cancellation, references.

#include <gtest/gtest.h>

#include <cstring>

#include <random>

#include "core/earth/site.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::genericOptions;
using testing::genericSession;

// The report's references for a +B (generic) sensor: Gt = (0, 0, 9.81), Ht = (cos 64°, 0, −sin 64°).
attitude::AttitudeReferences genericReferences() {
  return {Vec3(0, 0, kSeedGravity_mps2),
          earth::fieldReferenceNWU(earth::EarthReferences{}, SensorProfile::generic())};
}

// Readings of a sensor at rest at each attitude.
Session sessionOf(const std::vector<attitude::EulerZyxDeg>& poses, double rate_hz = 100.0) {
  const auto refs = genericReferences();
  std::vector<Vec3> acc, field;
  for (const auto& p : poses) {
    const Mat3 c = attitude::matrixFromEuler(p);
    acc.push_back(c.transpose() * refs.gravity_earth_mps2);
    field.push_back(c.transpose() * refs.field_earth_unit);
  }
  return genericSession(acc, field, rate_hz);
}

TEST(ProcessStatic, NoiseFreeReadingsGiveTheirAttitudeBack) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> roll(-179.0, 179.0), pitch(-85.0, 85.0);
  std::vector<attitude::EulerZyxDeg> poses(2000);
  for (auto& p : poses) p = {roll(prng), pitch(prng), roll(prng)};
  for (auto method : {attitude::StaticMethod::kTriad, attitude::StaticMethod::kWahba}) {
    ProcessingOptions o = genericOptions();
    o.method = method;
    auto r = process(sessionOf(poses), o);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    ASSERT_EQ(r->size(), poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      ASSERT_NEAR(r->roll_deg[i], poses[i].roll_deg, 1e-9) << i;
      ASSERT_NEAR(r->pitch_deg[i], poses[i].pitch_deg, 1e-9) << i;
      ASSERT_NEAR(r->yaw_deg[i], poses[i].yaw_deg, 1e-9) << i;
      ASSERT_EQ(r->flags[i], 0) << i;
      // The quaternion is the output angles' rotation.
      const attitude::Quat q(r->q_w[i], r->q_x[i], r->q_y[i], r->q_z[i]);
      EXPECT_LT(attitude::rotationVector(attitude::matrixFromQuaternion(q) *
                                         attitude::matrixFromEuler(poses[i]).transpose())
                    .norm(),
                1e-9);
    }
    EXPECT_EQ(r->summary.samples, poses.size());
    EXPECT_TRUE(r->warnings.empty());
  }
}

// A sensor turning about the vertical through ±180° (yaw), then rolling upside down through
// ±180° (roll): filtering the wrapped angles would average 179° and −179° into 0°.
TEST(ProcessStatic, LowpassFiltersAcrossTheSeamsOfRollAndYaw) {
  std::vector<attitude::EulerZyxDeg> poses;
  const double rate = 100.0;
  for (int i = 0; i < 2000; ++i) poses.push_back({0.0, 10.0, attitude::wrapDeg180(90.0 + 0.09 * i)});
  for (int i = 0; i < 2000; ++i) poses.push_back({attitude::wrapDeg180(90.0 + 0.09 * i), 0.0, 30.0});
  ProcessingOptions o = genericOptions();
  o.filter.lowpass_hz = 2.0;
  auto r = process(sessionOf(poses, rate), o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  double worst = 0.0;
  std::size_t worst_at = 0;
  // A ramp passes a zero-phase low-pass unchanged, away from the ends (the start-up transient
  // of scipy's short odd pad) and from the corner between the two motions. The seams are at
  // samples 1000 (yaw) and 3000 (roll).
  for (std::size_t i = 200; i + 200 < poses.size(); ++i) {
    if (i > 1500 && i < 2500) continue;  // the steps there ring for seconds
    const double e = std::max({std::abs(attitude::wrapDeg180(r->roll_deg[i] - poses[i].roll_deg)),
                               std::abs(attitude::wrapDeg180(r->yaw_deg[i] - poses[i].yaw_deg)),
                               std::abs(r->pitch_deg[i] - poses[i].pitch_deg)});
    if (e > worst) worst = e, worst_at = i;
    ASSERT_GT(r->roll_deg[i], -180.0);
    ASSERT_LE(r->roll_deg[i], 180.0);
    ASSERT_GT(r->yaw_deg[i], -180.0);
    ASSERT_LE(r->yaw_deg[i], 180.0);
  }
  EXPECT_LT(worst, 1e-3) << "worst at " << worst_at;
}

TEST(ProcessStatic, UnusableSamplesAreInterpolatedFlaggedAndReported) {
  std::vector<attitude::EulerZyxDeg> poses;
  for (int i = 0; i < 100; ++i) poses.push_back({0.0, 0.0, i * 0.5});
  Session s = sessionOf(poses);
  for (const char* name : {"hx", "hy", "hz"}) s.find(name)->values[40] = 0.0;  // dead field
  for (const char* name : {"ax", "ay", "az"}) s.find(name)->values[41] = 0.0;  // free fall
  auto r = process(s, genericOptions());
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_EQ(r->summary.no_attitude, 2u);
  EXPECT_TRUE(r->flags[40] & kFlagNoAttitude);
  EXPECT_TRUE(r->flags[41] & kFlagNoAttitude);
  EXPECT_NEAR(r->yaw_deg[40], 20.0, 1e-9);  // between 19.5 and 21.0, linearly
  EXPECT_NEAR(r->yaw_deg[41], 20.5, 1e-9);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("2 of 100 samples give no attitude"), std::string::npos)
      << r->warnings[0];
  EXPECT_NE(r->warnings[0].find("t = 0.4 s"), std::string::npos) << r->warnings[0];

  for (const char* name : {"hx", "hy", "hz"}) {
    auto& v = s.find(name)->values;
    std::fill(v.begin(), v.end(), 0.0);
  }
  auto none = process(s, genericOptions());
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::kProcessing);
  EXPECT_NE(none.error().message.find("no sample gives an attitude"), std::string::npos);
}

TEST(ProcessStatic, MovingAndDisturbedSamplesAreFlagged) {
  std::vector<attitude::EulerZyxDeg> poses(300, {10.0, 20.0, 30.0});
  Session s = sessionOf(poses);
  for (int i = 100; i < 110; ++i) {  // an acceleration along gravity: the dip is unchanged
    for (const char* name : {"ax", "ay", "az"}) s.find(name)->values[i] *= 1.2;
  }
  for (int i = 200; i < 230; ++i) s.find("hx")->values[i] *= 1.5;  // metal nearby
  auto r = process(s, genericOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->summary.moving, 10u);
  EXPECT_EQ(r->summary.disturbed, 30u);
  EXPECT_TRUE(r->flags[105] & kFlagMoving);
  EXPECT_TRUE(r->flags[215] & kFlagDisturbed);
  EXPECT_EQ(r->flags[50], 0);
  EXPECT_GT(r->gravity_norm_error_mps2[105], 1.0);
  EXPECT_NEAR(r->gravity_norm_error_mps2[50], 0.0, 1e-12);
}

TEST(ProcessStatic, StreamedAndWholeSeriesPathsGiveTheSameBits) {
  const sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kStatic, 4, 2007);
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  o.filter.lowpass_hz = 2.0;
  o.contents = {};  // everything: the whole calibrated series is built
  auto whole = process(s.session, o);
  o.contents = {false, false, false, false};  // the CLI's: calibration streamed block by block
  auto streamed = process(s.session, o);
  ASSERT_TRUE(whole.ok() && streamed.ok());
  EXPECT_EQ(whole->roll_deg, streamed->roll_deg);
  EXPECT_EQ(whole->pitch_deg, streamed->pitch_deg);
  EXPECT_EQ(whole->yaw_deg, streamed->yaw_deg);
  EXPECT_EQ(whole->flags, streamed->flags);
  EXPECT_FALSE(whole->acc_x_mps2.empty());
  EXPECT_TRUE(streamed->acc_x_mps2.empty());
  EXPECT_TRUE(streamed->q_w.empty());
  EXPECT_TRUE(streamed->gravity_norm_error_mps2.empty());
  // The still periods come with the whole series: the 8 holds.
  EXPECT_EQ(whole->static_periods.size(), 8u);
}

TEST(ProcessStatic, PrefilterLowersTheNoiseOfTheInputs) {
  const sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kStatic, 5, 2007);
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  auto raw = process(s.session, o);
  o.filter.prefilter_hz = 2.0;
  auto pre = process(s.session, o);
  ASSERT_TRUE(raw.ok() && pre.ok());
  // The first hold (0.5–4.5 s, away from the transition): roll noise down several-fold.
  auto spread = [](const std::vector<double>& v) {
    double mean = 0.0, sq = 0.0;
    for (int i = 100; i < 900; ++i) mean += v[i] / 800.0;
    for (int i = 100; i < 900; ++i) sq += (v[i] - mean) * (v[i] - mean) / 800.0;
    return std::sqrt(sq);
  };
  EXPECT_LT(spread(pre->roll_deg), spread(raw->roll_deg) / 3.0);
  EXPECT_LT(spread(pre->acc_x_mps2), spread(raw->acc_x_mps2) / 3.0);
}

TEST(ProcessStatic, ReferencesComeFromTheSiteUnlessOverridden) {
  std::vector<attitude::EulerZyxDeg> poses(50, {0.0, 0.0, 0.0});
  const Session s = sessionOf(poses);
  ProcessingOptions o = genericOptions();
  auto seed = process(s, o);
  ASSERT_TRUE(seed.ok());
  EXPECT_EQ(seed->references.gravity_mps2, kSeedGravity_mps2);
  EXPECT_EQ(seed->references.inclination_deg, kSeedInclination_deg);

  auto paris = earth::parseSiteSpec("48.85,2.35,35,2026-06-01");
  ASSERT_TRUE(paris.ok());
  o.earth.site = *paris;
  auto site = process(s, o);
  ASSERT_TRUE(site.ok()) << site.error().toString();
  EXPECT_NEAR(site->references.gravity_mps2, 9.809, 0.002);  // WGS 84 at 48.85° N
  EXPECT_TRUE(site->references.from_model);
  o.earth.inclination_deg = 64.0;
  o.earth.gravity_mps2 = 9.81;
  auto overridden = process(s, o);
  ASSERT_TRUE(overridden.ok());
  EXPECT_EQ(overridden->references.gravity_mps2, 9.81);
  EXPECT_EQ(overridden->references.inclination_deg, 64.0);
  // The readings were made against the report's field: the report's references give yaw 0; true
  // north turns the earth frame by the declination, so yaw moves by it.
  EXPECT_NEAR(overridden->yaw_deg[0], 0.0, 1e-9);
  o.north = earth::NorthReference::kTrue;
  auto true_north = process(s, o);
  ASSERT_TRUE(true_north.ok());
  const double declination = true_north->references.declination_deg;
  EXPECT_GT(std::abs(declination), 0.5);  // Paris 2026: ≈ +2.6°
  EXPECT_NEAR(attitude::wrapDeg180(true_north->yaw_deg[0] + declination), 0.0, 1e-6);
}

TEST(ProcessStatic, IrregularTimesUseTheMeanRateAndSayIt) {
  std::vector<attitude::EulerZyxDeg> poses(200, {5.0, 5.0, 5.0});
  Session s = sessionOf(poses);
  std::vector<double> t(200);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.01 * i + (i % 2 ? 0.001 : 0.0);
  s.time = TimeBase::explicitTimes(t);
  ProcessingOptions o = genericOptions();
  o.filter.lowpass_hz = 2.0;
  auto r = process(s, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_NEAR(r->sample_rate_hz, 100.0, 0.1);
  ASSERT_FALSE(r->warnings.empty());
  EXPECT_NE(r->warnings[0].find("not uniform"), std::string::npos);
}

// The attitude blocks (65 536 samples) are shared out over threads: the thread count changes
// neither a bit of the result, nor which gap the warning names, nor which bad row the error
// names (the first in the session, as one thread meets it).
TEST(ProcessStatic, TheThreadCountChangesNoBitNoWarningAndNoError) {
  sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kCalibration, 5, 2007,
                                                      4000.0);  // 300 000 samples, 5 blocks
  const std::size_t n = s.session.rows();
  ASSERT_GT(n, 4u * 65536u);
  // No field reading in blocks 2 and 4 (a NaN: what a dropped sample becomes in memory).
  s.session.find("hx")->values[270000] = std::nan("");
  s.session.find("hy")->values[70000] = std::nan("");
  for (const auto& contents : {ResultContents{}, ResultContents{false, false, false, false}}) {
    ProcessingOptions o;
    o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
    o.filter.lowpass_hz = 2.0;
    o.contents = contents;
    o.threads = 1;
    auto one = process(s.session, o);
    ASSERT_TRUE(one.ok()) << one.error().toString();
    ASSERT_EQ(one->warnings.size(), 1u);
    EXPECT_NE(one->warnings[0].find("2 of " + std::to_string(n)), std::string::npos);
    for (const int threads : {0, 2, 3, 7}) {
      SCOPED_TRACE("threads " + std::to_string(threads));
      o.threads = threads;
      auto many = process(s.session, o);
      ASSERT_TRUE(many.ok()) << many.error().toString();
      EXPECT_EQ(many->roll_deg, one->roll_deg);
      EXPECT_EQ(many->pitch_deg, one->pitch_deg);
      EXPECT_EQ(many->yaw_deg, one->yaw_deg);
      // The quality curves hold NaN where there is no reading: compared bit for bit.
      for (const auto curve : {&ProcessingResult::gravity_norm_error_mps2,
                               &ProcessingResult::field_norm_error,
                               &ProcessingResult::dip_error_deg}) {
        const std::vector<double>& a = (*many).*curve;
        const std::vector<double>& b = (*one).*curve;
        ASSERT_EQ(a.size(), b.size());
        EXPECT_TRUE(a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
      }
      EXPECT_EQ(many->flags, one->flags);
      EXPECT_EQ(many->warnings, one->warnings);
    }
  }

  // Two unusable supplies, in blocks 3 and 5: the error names the first whatever the threads.
  Channel* vcc = s.session.find("vcc");
  ASSERT_NE(vcc, nullptr);
  vcc->values[290000] = 0.0;
  vcc->values[140000] = 0.0;
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
  o.contents = {false, false, false, false};  // streamed blocks: the check is per block
  o.threads = 1;
  auto one = process(s.session, o);
  ASSERT_FALSE(one.ok());
  for (const int threads : {0, 2, 5}) {
    o.threads = threads;
    auto many = process(s.session, o);
    ASSERT_FALSE(many.ok());
    EXPECT_EQ(many.error().toString(), one.error().toString()) << threads << " threads";
  }
  EXPECT_NE(one.error().toString().find("140001"), std::string::npos) << one.error().toString();

  o.threads = -1;
  auto refused = process(s.session, o);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::pipeline
