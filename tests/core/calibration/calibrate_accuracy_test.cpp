// Accuracy on simulated calibration sessions with the report's noise: ellipsoid O
// within 0.02 % and S within 0.1 % of truth, extremum within 0.3 % / 1 %, the full model's K
// to 0.1 %, and over 10 calibrations of one device every σ at least 3× below the report's
// regression column. Devices are drawn at random (±8 % on S, ±4 % on O around the report's
// means) from std::mt19937(42).

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <array>
#include <optional>
#include <random>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::relErr;
using testing::SimSpec;

struct Case {
  sim::SimulatedSession sim;
  std::optional<CalibrationReport> ellipsoid;
  std::optional<CalibrationReport> extremum;
};

// Six random devices, each tumbled once (75 s at 200 Hz), simulated once per test program;
// each method's calibrations are made when a test first asks for them (ctest runs every test
// in its own process).
class RandomDevices : public ::testing::Test {
 protected:
  static std::vector<Case>& cases(std::optional<Method> method = std::nullopt) {
    static std::vector<Case> all = [] {
      std::vector<Case> out;
      std::mt19937 prng(42);
      for (int i = 0; i < 6; ++i) {
        SimSpec spec;
        spec.seed = 100 + i;
        spec.device_seed = 200 + i;
        sim::ScenarioOptions o = testing::simOptions(spec);
        o.record_truth_samples = true;  // the extremum floor below needs the true field
        testing::randomiseDevice(o.device, prng);
        auto s = sim::simulate(o);
        EXPECT_TRUE(s.ok());
        if (s.ok()) out.push_back({std::move(*s), std::nullopt, std::nullopt});
      }
      return out;
    }();
    for (Case& c : all) {
      if (!method) continue;
      std::optional<CalibrationReport>& slot =
          *method == Method::kExtremum ? c.extremum : c.ellipsoid;
      if (slot) continue;
      CalibrationOptions options;
      options.method = *method;
      auto r = calibrateSession(c.sim.session, options);
      EXPECT_TRUE(r.ok());
      if (r.ok()) slot = std::move(*r);
    }
    return all;
  }
};

const sim::SensorTruth& truthOf(const Case& c, SensorKind kind) {
  return kind == SensorKind::kAccelerometer ? c.sim.truth.device.accelerometer
                                            : c.sim.truth.device.magnetometer;
}
const SensorReport& reportOf(const CalibrationReport& r, SensorKind kind) {
  return kind == SensorKind::kAccelerometer ? *r.accelerometer : *r.magnetometer;
}

// O within 0.02 % and S within 0.1 % of truth; and the error is the noise's: within 4.5σ of
// the fit's own covariance, every parameter.
TEST_F(RandomDevices, EllipsoidWithinTheTargets) {
  for (const Case& c : cases(Method::kEllipsoid)) {
    for (SensorKind kind : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
      const SensorReport& r = reportOf(*c.ellipsoid, kind);
      const DiagonalModel& fit = *r.calibration.eq3;
      const DiagonalModel& truth = *truthOf(c, kind).eq3;
      ASSERT_TRUE(r.sigma_eq3.has_value());
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(relErr(fit.O[k], truth.O[k]), 2e-4) << toString(kind) << " O" << k;
        EXPECT_LT(relErr(fit.S[k], truth.S[k]), 1e-3) << toString(kind) << " S" << k;
        EXPECT_LT(std::abs(fit.O[k] - truth.O[k]), 4.5 * r.sigma_eq3->O[k]);
        EXPECT_LT(std::abs(fit.S[k] - truth.S[k]), 4.5 * r.sigma_eq3->S[k]);
      }
    }
    EXPECT_EQ(c.ellipsoid->verdict, Verdict::kGood);
  }
}

TEST_F(RandomDevices, ExtremumAccelerometerWithinTheTargets) {
  for (const Case& c : cases(Method::kExtremum)) {
    const DiagonalModel& fit = *c.extremum->accelerometer->calibration.eq3;
    const DiagonalModel& truth = *c.sim.truth.device.accelerometer.eq3;
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(relErr(fit.O[k], truth.O[k]), 3e-3) << "O" << k;
      EXPECT_LT(relErr(fit.S[k], truth.S[k]), 1e-2) << "S" << k;
    }
    EXPECT_EQ(c.extremum->accelerometer->method, Method::kExtremum);
    EXPECT_TRUE(c.extremum->accelerometer->covariance.size() == 0);  // no σ claimed
  }
}

// The extremum method cannot beat the tumble: its S is 2 / (max − min) of the true unit
// directions seen along each axis. The simulated tumble brings the field within 0-6.7° of each
// axis (docs/accuracy.md), so the magnetometer's S is off by up to ~0.35 % whatever the
// estimator; the test checks that the implementation adds nothing to that floor (0.1 %), and
// the 1 % / 0.3 % targets of docs/accuracy.md.
TEST_F(RandomDevices, ExtremumMagnetometerReachesTheTumblesFloor) {
  for (const Case& c : cases(Method::kExtremum)) {
    Vec3 hi = Vec3::Constant(-2.0), lo = Vec3::Constant(2.0);
    for (const sim::TruthSample& t : c.sim.truth.series) {
      const Vec3 u = t.field_sensor.normalized();
      hi = hi.cwiseMax(u);
      lo = lo.cwiseMin(u);
    }
    const DiagonalModel& fit = *c.extremum->magnetometer->calibration.eq3;
    const DiagonalModel& truth = *c.sim.truth.device.magnetometer.eq3;
    for (int k = 0; k < 3; ++k) {
      const double floor_S = 2.0 / (hi[k] - lo[k]);  // S / S_true the tumble allows
      EXPECT_NEAR(fit.S[k] / truth.S[k], floor_S, 1e-3) << "S" << k;
      EXPECT_LT(relErr(fit.S[k], truth.S[k]), 1e-2) << "S" << k;
      EXPECT_LT(relErr(fit.O[k], truth.O[k]), 3e-3) << "O" << k;
    }
  }
}

// The ellipsoid beats the extremum on every device (the report's conclusion, Table §4).
TEST_F(RandomDevices, EllipsoidBeatsExtremum) {
  cases(Method::kEllipsoid);
  for (const Case& c : cases(Method::kExtremum)) {
    for (SensorKind kind : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
      const DiagonalModel& truth = *truthOf(c, kind).eq3;
      double e_ell = 0.0, e_ext = 0.0;
      for (int k = 0; k < 3; ++k) {
        e_ell += relErr(reportOf(*c.ellipsoid, kind).calibration.eq3->S[k], truth.S[k]);
        e_ext += relErr(reportOf(*c.extremum, kind).calibration.eq3->S[k], truth.S[k]);
      }
      EXPECT_LT(e_ell, e_ext) << toString(kind);
    }
  }
}

// Full model: a device with 2° misaligned axes and 1 % cross-axis sensitivity. A norm fit sees
// K only up to a rotation; after the best rotation Q of the accelerometer (Procrustes), both
// sensors' K agree with the truth to 0.1 %: the field frame was aligned onto the
// accelerometer's (alignment.h), so one Q serves both.
TEST(FullModel, RecoversAKnownMisalignedK) {
  std::mt19937 prng(42);
  for (int i = 0; i < 3; ++i) {
    SimSpec spec;
    spec.seed = 300 + i;
    spec.device_seed = 400 + i;
    spec.full_model = true;
    sim::ScenarioOptions o = testing::simOptions(spec);
    testing::randomiseDevice(o.device, prng);
    ASSERT_DOUBLE_EQ(o.device.misalignment_deg, 2.0);
    ASSERT_DOUBLE_EQ(o.device.cross_axis, 0.01);
    auto s = sim::simulate(o);
    ASSERT_TRUE(s.ok());
    CalibrationOptions options;
    options.method = Method::kFull;
    auto r = calibrateSession(s->session, options);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const LinearModel& ta = s->truth.device.accelerometer.model;
    const LinearModel& tm = s->truth.device.magnetometer.model;
    const Mat3& ka = r->accelerometer->calibration.model.K;
    const Mat3& km = r->magnetometer->calibration.model.K;
    EXPECT_GT((ta.K - Mat3(ta.K.diagonal().asDiagonal())).norm() / ta.K.norm(), 5e-3);
    Eigen::JacobiSVD<Mat3> svd(ta.K * ka.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat3 q = svd.matrixU() * svd.matrixV().transpose();
    EXPECT_LT((q * ka - ta.K).norm() / ta.K.norm(), 1e-3);
    EXPECT_LT((q * km - tm.K).norm() / tm.K.norm(), 1e-3);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(relErr(r->accelerometer->calibration.model.b[k], ta.b[k]), 2e-4);
      EXPECT_LT(relErr(r->magnetometer->calibration.model.b[k], tm.b[k]), 2e-4);
    }
    ASSERT_TRUE(r->field_alignment.has_value());
    EXPECT_NEAR(*r->cross.dip_angle_deg, 26.0, 0.05);
    EXPECT_FALSE(r->calibration.accelerometer->eq3.has_value());
    EXPECT_TRUE(r->accelerometer->sigma_K.has_value());
    EXPECT_EQ(r->verdict, Verdict::kGood);
  }
}

// The report's regression column (docs/method.md §4), σ over its 10 calibrations:
// Sx Sy Sz Ox Oy Oz for the accelerometer, then the magnetometer.
constexpr std::array<double, 6> kReportAccSigma = {0.569, 0.277, 0.233, 0.00094, 0.00053, 0.00028};
constexpr std::array<double, 6> kReportMagSigma = {0.0403, 0.0591, 0.0761,
                                                   0.00355, 0.00137, 0.00206};

// Ten calibrations of one device (device seed fixed, trajectory and noise seeds 1..10). The
// sessions are 60 s (the short end of a 60-90 s tumble) to keep the test at a few seconds;
// docs/accuracy.md has the same figure for 75 s sessions from bench_calibration.
class TenCalibrations : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reports_ = new std::vector<CalibrationReport>();
    for (int seed = 1; seed <= 10; ++seed) {
      SimSpec spec;
      spec.seed = seed;
      spec.device_seed = 7;
      spec.duration_s = 60.0;
      auto s = sim::simulate(testing::simOptions(spec));
      ASSERT_TRUE(s.ok());
      if (seed == 1) truth_ = new sim::DeviceTruth(s->truth.device);
      auto r = calibrateSession(s->session, CalibrationOptions{});
      ASSERT_TRUE(r.ok());
      reports_->push_back(std::move(*r));
    }
  }
  static void TearDownTestSuite() {
    delete reports_;
    delete truth_;
  }
  // [sensor][parameter] sample σ over the ten runs, and the mean of the fits' own σ.
  static void spread(SensorKind kind, std::array<double, 6>& empirical,
                     std::array<double, 6>& predicted) {
    for (std::size_t k = 0; k < 6; ++k) {
      std::vector<double> v;
      double sum_sigma = 0.0;
      for (const CalibrationReport& r : *reports_) {
        const SensorReport& s = reportOf(r, kind);
        v.push_back(k < 3 ? s.calibration.eq3->S[k] : s.calibration.eq3->O[k - 3]);
        sum_sigma += k < 3 ? s.sigma_eq3->S[k] : s.sigma_eq3->O[k - 3];
      }
      double mean = 0.0;
      for (double x : v) mean += x / v.size();
      double ss = 0.0;
      for (double x : v) ss += (x - mean) * (x - mean);
      empirical[k] = std::sqrt(ss / (v.size() - 1));
      predicted[k] = sum_sigma / v.size();
    }
  }
  static std::vector<CalibrationReport>* reports_;
  static sim::DeviceTruth* truth_;
};
std::vector<CalibrationReport>* TenCalibrations::reports_ = nullptr;
sim::DeviceTruth* TenCalibrations::truth_ = nullptr;

TEST_F(TenCalibrations, EverySigmaThreeTimesBelowTheReportsRegression) {
  for (SensorKind kind : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
    std::array<double, 6> empirical{}, predicted{};
    spread(kind, empirical, predicted);
    const auto& report = kind == SensorKind::kAccelerometer ? kReportAccSigma : kReportMagSigma;
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_LE(empirical[k], report[k] / 3.0) << toString(kind) << " parameter " << k;
    }
  }
}

// The fits' own σ (Ceres covariance) against the spread of the ten: each within a factor 2.5
// (ten runs know a σ to ±24 %), and their pooled RMS ratio within ±35 %.
TEST_F(TenCalibrations, CovarianceSigmaMatchesTheEmpiricalSpread) {
  double sum_log2 = 0.0;
  int count = 0;
  for (SensorKind kind : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
    std::array<double, 6> empirical{}, predicted{};
    spread(kind, empirical, predicted);
    for (std::size_t k = 0; k < 6; ++k) {
      const double ratio = empirical[k] / predicted[k];
      EXPECT_GT(ratio, 0.4) << toString(kind) << " parameter " << k;
      EXPECT_LT(ratio, 2.5) << toString(kind) << " parameter " << k;
      sum_log2 += ratio * ratio;
      ++count;
    }
  }
  const double pooled = std::sqrt(sum_log2 / count);
  EXPECT_GT(pooled, 0.65);
  EXPECT_LT(pooled, 1.35);
}

}  // namespace
}  // namespace geste::calib
