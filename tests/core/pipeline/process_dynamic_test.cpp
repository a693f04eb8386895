// process() in dynamic mode on synthetic generic-profile sessions built from a known motion
// (noise-free): a still start, a push, a turn about the free axis with a push, a tilt that
// breaks the constraint; the static interval (automatic or given), kinematics, force, power.

#include <gtest/gtest.h>

#include "core/analysis/static_periods.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::genericOptions;
using testing::genericSession;

constexpr double kRate = 200.0;

struct Motion {
  std::vector<Vec3> acc_earth;  // truth at [m/s²]
  std::vector<Vec3> vel_earth;  // truth v [m/s]
  std::vector<Vec3> acc, field;  // sensor readings
};

// C0 the still attitude; the sensor turns by φ(t) about its own `axis` (C = C0·R(axis, φ)),
// and is pushed along `push` (earth frame) with a sine acceleration that ends at rest:
//   0–2 s still; 2–3 s push; 3–4 s still; 4–5 s turn by 60° and push back; 5–7 s still;
// optionally 5.5–6 s a tilt of tilt_deg about another sensor axis (breaks the constraint).
Motion makeMotion(const Mat3& c0, attitude::FreeAxis axis, const Vec3& push,
                  double tilt_deg = 0.0) {
  const attitude::AttitudeReferences refs{
      Vec3(0, 0, kSeedGravity_mps2),
      earth::fieldReferenceNWU(earth::EarthReferences{}, SensorProfile::generic())};
  const auto other = static_cast<attitude::FreeAxis>((static_cast<int>(axis) + 1) % 3);
  Motion m;
  const int n = static_cast<int>(7.0 * kRate);
  for (int i = 0; i < n; ++i) {
    const double t = i / kRate;
    Vec3 a = Vec3::Zero(), v = Vec3::Zero();
    double phi = 0.0, tilt = 0.0;
    if (t >= 2.0 && t < 3.0) {
      const double w = 2.0 * kPi;
      a = push * std::sin(w * (t - 2.0));
      v = push * (1.0 - std::cos(w * (t - 2.0))) / w;
    }
    if (t >= 4.0 && t < 5.0) {
      const double w = 2.0 * kPi;
      a = -push * std::sin(w * (t - 4.0));
      v = -push * (1.0 - std::cos(w * (t - 4.0))) / w;
      phi = 60.0 * kRadPerDeg * (t - 4.0 - std::sin(w * (t - 4.0)) / w);
    }
    if (t >= 5.0) phi = 60.0 * kRadPerDeg;
    if (t >= 5.5 && t < 6.0) tilt = tilt_deg * kRadPerDeg * std::sin(kPi * (t - 5.5) / 0.5);
    const Mat3 c = c0 * attitude::rotationAboutAxis(axis, phi) *
                   attitude::rotationAboutAxis(other, tilt);
    m.acc_earth.push_back(a);
    m.vel_earth.push_back(v);
    m.acc.push_back(c.transpose() * (a + refs.gravity_earth_mps2));
    m.field.push_back(c.transpose() * refs.field_earth_unit);
  }
  return m;
}

struct AxisCase {
  attitude::FreeAxis axis;
  attitude::EulerZyxDeg still;  // C0
  const char* name;
};

class ProcessDynamic : public ::testing::TestWithParam<AxisCase> {};

TEST_P(ProcessDynamic, NoiseFreeMotionGivesTheTrueAccelerationAndVelocity) {
  const Mat3 c0 = attitude::matrixFromEuler(GetParam().still);
  const Motion m = makeMotion(c0, GetParam().axis, Vec3(-1.5, 0.8, 0.0));
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  o.dynamic.axis = GetParam().axis;
  o.mass_kg = 3.0;
  auto r = process(genericSession(m.acc, m.field, kRate), o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_TRUE(r->static_interval);
  EXPECT_TRUE(r->static_interval->automatic);
  EXPECT_EQ(r->static_interval->samples.begin, 0u);
  EXPECT_NEAR(r->static_interval->end_s, 2.0, 0.02);
  EXPECT_LT(attitude::rotationVector(r->static_interval->sensor_to_earth * c0.transpose()).norm(),
            1e-12);
  double worst_acc = 0.0, worst_vel = 0.0;
  for (std::size_t i = 0; i < r->size(); ++i) {
    const Vec3 a(r->acc_earth_x_mps2[i], r->acc_earth_y_mps2[i], r->acc_earth_z_mps2[i]);
    const Vec3 v(r->vel_x_mps[i], r->vel_y_mps[i], r->vel_z_mps[i]);
    worst_acc = std::max(worst_acc, (a - m.acc_earth[i]).norm());
    worst_vel = std::max(worst_vel, (v - m.vel_earth[i]).norm());
    // F = m·a and P = F·v, on the written curves.
    EXPECT_NEAR(r->force_x_N[i], 3.0 * a.x(), 1e-12);
    EXPECT_NEAR(r->power_W[i],
                Vec3(r->force_x_N[i], r->force_y_N[i], r->force_z_N[i]).dot(v), 1e-12);
  }
  EXPECT_LT(worst_acc, 1e-9);
  // The trapezoid on a 1 Hz sine at 200 Hz: error ≈ h²/12 · max|a''| ≈ 1e-4 m/s.
  EXPECT_LT(worst_vel, 2e-4);
  // θ ends at −60°: H(t) = R(−φ)·H0.
  EXPECT_NEAR(r->theta_deg.back(), -60.0, 1e-9);
  EXPECT_EQ(r->summary.unconstrained, 0u);
  EXPECT_LT(r->summary.max_abs_axial_deviation, 1e-12);
  EXPECT_TRUE(r->warnings.empty());
  // The position is back where it started: two opposite pushes.
  EXPECT_LT(Vec3(r->pos_x_m.back(), r->pos_y_m.back(), r->pos_z_m.back()).norm(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    FreeAxes, ProcessDynamic,
    ::testing::Values(AxisCase{attitude::FreeAxis::kX, {0.0, 0.0, 30.0}, "x"},
                      AxisCase{attitude::FreeAxis::kY, {0.0, 0.0, -45.0}, "y"},
                      AxisCase{attitude::FreeAxis::kZ, {0.0, 0.0, 0.0}, "z"},
                      AxisCase{attitude::FreeAxis::kZ, {20.0, -10.0, 100.0}, "z_tilted"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ProcessDynamicChecks, ATurnAboutAnotherAxisIsFlaggedAndReported) {
  const Motion m = makeMotion(Mat3::Identity(), attitude::FreeAxis::kZ, Vec3(1, 0, 0), 10.0);
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  o.dynamic.axis = attitude::FreeAxis::kZ;
  auto r = process(genericSession(m.acc, m.field, kRate), o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_GT(r->summary.unconstrained, 20u);
  EXPECT_GT(r->summary.max_abs_axial_deviation, 0.03);
  // Only inside the tilt (5.5–6 s, with the smoothing window's reach).
  for (std::size_t i = 0; i < r->size(); ++i) {
    const double t = r->time.at(i);
    if (t < 5.4 || t > 6.1) {
      EXPECT_FALSE(r->flags[i] & kFlagUnconstrained) << t;
    }
  }
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("not constrained to the free axis z"), std::string::npos)
      << r->warnings[0];
}

TEST(ProcessDynamicChecks, NoStillStartIsAnErrorThatSaysWhatToDo) {
  Motion m = makeMotion(Mat3::Identity(), attitude::FreeAxis::kZ, Vec3(1, 0, 0));
  std::vector<Vec3> acc(m.acc.begin() + 400, m.acc.begin() + 600);  // the push only
  std::vector<Vec3> field(m.field.begin() + 400, m.field.begin() + 600);
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  auto r = process(genericSession(acc, field, kRate), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  EXPECT_EQ(r.error().file, "synthetic.csv");
  EXPECT_NE(r.error().message.find("{static_until_s SECONDS}"), std::string::npos) << r.error().message;
}

TEST(ProcessDynamicChecks, AGivenStaticIntervalIsUsedAndChecked) {
  const Motion m = makeMotion(Mat3::Identity(), attitude::FreeAxis::kZ, Vec3(1, 0, 0));
  const Session s = genericSession(m.acc, m.field, kRate);
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  o.dynamic.static_until_s = 1.0;
  auto r = process(s, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_FALSE(r->static_interval->automatic);
  EXPECT_EQ(r->static_interval->samples.end, 201u);  // t = 0 .. 1.0 s
  EXPECT_TRUE(r->warnings.empty());
  // Over the push: said to be not still.
  o.dynamic.static_until_s = 2.6;
  auto moving = process(s, o);
  ASSERT_TRUE(moving.ok());
  ASSERT_FALSE(moving->warnings.empty());
  EXPECT_NE(moving->warnings[0].find("is not still"), std::string::npos);
  // Before the session: too few samples.
  o.dynamic.static_until_s = 0.005;
  auto early = process(s, o);
  ASSERT_FALSE(early.ok());
  EXPECT_NE(early.error().message.find("at least 3"), std::string::npos);
}

TEST(ProcessDynamicChecks, AFreeAxisAlongTheFieldIsRefused) {
  // Pitch the sensor so that its z axis points along the field (dip 64° below north):
  // C·z = −Ht/|Ht| for the generic +B field (cos 64°, 0, −sin 64°).
  const Mat3 c0 = attitude::matrixFromEuler({0.0, -26.0, 0.0});  // z along −Ht
  const Vec3 z_earth = c0.col(2);
  const Vec3 ht = earth::fieldReferenceNWU(earth::EarthReferences{}, SensorProfile::generic());
  ASSERT_GT(std::abs(z_earth.dot(ht)), 0.99);
  const Motion m = makeMotion(c0, attitude::FreeAxis::kZ, Vec3(1, 0, 0));
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  auto r = process(genericSession(m.acc, m.field, kRate), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("free axis z"), std::string::npos) << r.error().message;
}

TEST(ProcessDynamicChecks, LowpassFiltersTheAccelerationNotTheIntegrals) {
  const Motion m = makeMotion(Mat3::Identity(), attitude::FreeAxis::kZ, Vec3(1, 0, 0));
  const Session s = genericSession(m.acc, m.field, kRate);
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  auto raw = process(s, o);
  o.filter.lowpass_hz = 2.0;
  o.mass_kg = 2.0;
  auto filtered = process(s, o);
  ASSERT_TRUE(raw.ok() && filtered.ok());
  EXPECT_NE(raw->acc_earth_x_mps2, filtered->acc_earth_x_mps2);
  EXPECT_EQ(raw->vel_x_mps, filtered->vel_x_mps);
  EXPECT_EQ(raw->pos_x_m, filtered->pos_x_m);
  for (std::size_t i = 0; i < filtered->size(); ++i) {
    ASSERT_NEAR(filtered->force_x_N[i], 2.0 * filtered->acc_earth_x_mps2[i], 1e-12);
  }
}

TEST(ProcessDynamicChecks, WithoutZuptABiasDriftsAndWithItIsPinned) {
  Motion m = makeMotion(Mat3::Identity(), attitude::FreeAxis::kZ, Vec3(1, 0, 0));
  for (Vec3& a : m.acc) a.x() += 0.02;  // an accelerometer bias of 0.02 m/s² along north
  const Session s = genericSession(m.acc, m.field, kRate);
  ProcessingOptions o = genericOptions(Mode::kDynamic);
  auto zupt = process(s, o);
  o.dynamic.zero_velocity_updates = false;
  auto plain = process(s, o);
  ASSERT_TRUE(zupt.ok() && plain.ok());
  // The bias is in M (the static interval absorbs it into the tilt): the motion's error is
  // what the tilt makes of it after the turn; plain integration lets it grow, ZUPT pins it.
  EXPECT_LT(std::abs(zupt->vel_x_mps.back()), 1e-9);
  EXPECT_GT(std::abs(plain->vel_x_mps.back()) + std::abs(plain->vel_y_mps.back()), 1e-3);
  EXPECT_FALSE(zupt->zupt_segments.empty());
  EXPECT_TRUE(plain->zupt_segments.empty());
  EXPECT_GE(zupt->static_periods.size(), 3u);
}

}  // namespace
}  // namespace geste::pipeline
