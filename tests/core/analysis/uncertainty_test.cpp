// The report's Eq. 8–9: each term against a finite-difference derivative of Eq. 3, the Fig. 14
// behaviour (the error grows with |A|, calibration quality dominating), the series over a
// simulated session, and the calibration's sigma extras.

#include "core/analysis/uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis_test_support.h"
#include "core/model/calibration_json.h"

namespace geste::analysis {
namespace {

// Eq. 3 for one axis.
double eq3(double v, double vcc, double o, double s) { return s * v / vcc - s / o; }

TEST(Uncertainty, EachTermIsTheDerivativeTimesItsUncertainty) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> o_draw(1.6, 2.8), s_draw(5.0, 145.0), v_draw(0.2, 4.8),
      vcc_draw(4.5, 5.5), sigma_draw(1e-4, 1e-2);
  for (int trial = 0; trial < 200; ++trial) {
    DiagonalModel model;
    Eq3Sigma sigma;
    Vec3 volts;
    for (int k = 0; k < 3; ++k) {
      model.O[k] = o_draw(prng);
      model.S[k] = s_draw(prng);
      volts[k] = v_draw(prng);
      sigma.O[k] = sigma_draw(prng);
      sigma.S[k] = sigma_draw(prng) * model.S[k];
    }
    const double vcc = vcc_draw(prng), dv = 1e-3, dvcc = 0.2e-3;
    const UncertaintyTerms t = eq3Uncertainty(volts, vcc, model, sigma, dv, dvcc);
    for (int k = 0; k < 3; ++k) {
      const double o = model.O[k], s = model.S[k], v = volts[k];
      auto central = [](auto f, double x) {
        const double h = 1e-6 * std::max(1.0, std::abs(x));
        return (f(x + h) - f(x - h)) / (2 * h);
      };
      const double d_v = central([&](double x) { return eq3(x, vcc, o, s); }, v);
      const double d_vcc = central([&](double x) { return eq3(v, x, o, s); }, vcc);
      const double d_o = central([&](double x) { return eq3(v, vcc, x, s); }, o);
      const double d_s = central([&](double x) { return eq3(v, vcc, o, x); }, s);
      // The central difference's rounding is ≈ eps·|A|/h: 1e-9 of a unit derivative, which
      // matters only for the scale term near A = 0 (where ∂A/∂S = A/S vanishes).
      EXPECT_NEAR(t.voltage[k], std::abs(d_v) * dv, 1e-6 * t.voltage[k] + 1e-9 * dv);
      EXPECT_NEAR(t.vcc[k], std::abs(d_vcc) * dvcc, 1e-6 * t.vcc[k] + 1e-9 * dvcc);
      EXPECT_NEAR(t.offset[k], std::abs(d_o) * sigma.O[k], 1e-6 * t.offset[k] + 1e-9 * sigma.O[k]);
      EXPECT_NEAR(t.scale[k], std::abs(d_s) * sigma.S[k], 1e-6 * t.scale[k] + 1e-9 * sigma.S[k]);
      EXPECT_DOUBLE_EQ(t.total()[k], t.voltage[k] + t.vcc[k] + t.offset[k] + t.scale[k]);
    }
  }
}

TEST(Uncertainty, ErrorGrowsWithTheReadingAsInFigure14) {
  // The accelerometer's x axis with the report's regression means and repeatability, swept
  // over the ±6 g range: ΔA rises on both sides of 0 and, from |A| ≈ g on, the calibration's
  // scale term is larger than the voltage noise term.
  DiagonalModel model;
  model.O = Vec3::Constant(2.04626);
  model.S = Vec3::Constant(140.283);
  const Eq3Sigma sigma = reportRepeatabilitySigma(SensorKind::kAccelerometer, RepeatabilityColumn::kRegression);
  const double vcc = 5.0;
  auto delta_at = [&](double a) {
    const double v = vcc * (a / model.S[0] + 1.0 / model.O[0]);  // Eq. 3 inverted
    return eq3Uncertainty(Vec3::Constant(v), vcc, model, sigma, 1e-3, 0.2e-3);
  };
  double previous_pos = delta_at(0.0).total()[0], previous_neg = previous_pos;
  for (double a = 0.5; a <= 6 * 9.81; a += 0.5) {
    const double pos = delta_at(a).total()[0], neg = delta_at(-a).total()[0];
    EXPECT_GT(pos, previous_pos) << a;
    EXPECT_GT(neg, previous_neg) << a;
    previous_pos = pos;
    previous_neg = neg;
    if (a >= 9.81) {
      EXPECT_GT(delta_at(a).scale[0], delta_at(a).voltage[0]) << a;
    }
  }
  EXPECT_GT(delta_at(6 * 9.81).total()[0], 4.0 * delta_at(0.0).total()[0]);
}

TEST(Uncertainty, SimulatedSessionLargerReadingsCarryLargerErrors) {
  // The static scenario's poses put each axis anywhere from −g to +g: per axis, the samples
  // reading above g/2 in magnitude have a larger mean ΔA than those below.
  auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kStatic, 2));
  ASSERT_TRUE(s);
  UncertaintyOptions options;
  options.accelerometer = reportRepeatabilitySigma(SensorKind::kAccelerometer, RepeatabilityColumn::kRegression);
  options.magnetometer = reportRepeatabilitySigma(SensorKind::kMagnetometer, RepeatabilityColumn::kRegression);
  auto u = computeUncertainty(s->sim.session, s->calibration, SensorProfile::medallion(), options);
  ASSERT_TRUE(u.ok()) << u.error().toString();
  ASSERT_EQ(u->acc_mps2.size(), s->series.size());
  for (int k = 0; k < 3; ++k) {
    double big = 0.0, small = 0.0;
    std::size_t n_big = 0, n_small = 0;
    for (std::size_t i = 0; i < s->series.size(); ++i) {
      if (std::abs(s->series.acc_sensor_mps2[i][k]) > 0.5 * 9.81) {
        big += u->acc_mps2[i][k];
        ++n_big;
      } else {
        small += u->acc_mps2[i][k];
        ++n_small;
      }
    }
    ASSERT_GT(n_big, 100u);
    ASSERT_GT(n_small, 100u);
    EXPECT_GT(big / n_big, small / n_small) << "axis " << k;
  }
  // Summaries are the series' own mean and maximum.
  Vec3 mean = Vec3::Zero(), max = Vec3::Zero();
  for (const Vec3& d : u->field_unit) {
    mean += d;
    max = max.cwiseMax(d);
  }
  mean /= static_cast<double>(u->field_unit.size());
  EXPECT_LT((u->mean_field_unit - mean).norm(), 1e-15);
  EXPECT_EQ(u->max_field_unit, max);
  // With ΔO = ΔS = 0 only the voltage and supply terms are left: ≈ S/Vcc · 1 mV ≈ 0.028 m/s².
  auto noise_only = computeUncertainty(s->sim.session, s->calibration, SensorProfile::medallion());
  ASSERT_TRUE(noise_only.ok());
  for (int k = 0; k < 3; ++k) {
    const double s_k = s->calibration.accelerometer->eq3->S[k];
    EXPECT_GT(noise_only->mean_acc_mps2[k], s_k / 5.0 * 1e-3);
    EXPECT_LT(noise_only->mean_acc_mps2[k], s_k / 5.0 * 1e-3 * 1.2);
    EXPECT_LT(noise_only->mean_acc_mps2[k], u->mean_acc_mps2[k]);
  }
}

TEST(Uncertainty, RefusesWhatEquationNineCannotDescribe) {
  auto s = testing::simulateCalibrated(testing::scenario(sim::Scenario::kStatic, 1));
  ASSERT_TRUE(s);
  auto generic = computeUncertainty(s->sim.session, s->calibration, SensorProfile::generic());
  ASSERT_FALSE(generic.ok());
  EXPECT_NE(generic.error().message.find("ratiometric"), std::string::npos);
  Calibration cross = s->calibration;
  cross.accelerometer->eq3.reset();
  cross.accelerometer->model.K(0, 1) = 0.5;
  auto full = computeUncertainty(s->sim.session, cross, SensorProfile::medallion());
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.error().message.find("cross-axis"), std::string::npos);
  Calibration none = s->calibration;
  none.magnetometer.reset();
  EXPECT_FALSE(computeUncertainty(s->sim.session, none, SensorProfile::medallion()).ok());
  UncertaintyOptions bad;
  bad.accelerometer.S.x() = -1.0;
  EXPECT_EQ(computeUncertainty(s->sim.session, s->calibration, SensorProfile::medallion(), bad)
                .error()
                .kind,
            ErrorKind::kUsage);
  // A diagonal K without the O/S form still has one (O = 1/b, S = K's diagonal).
  Calibration linear_only = s->calibration;
  linear_only.accelerometer->eq3.reset();
  EXPECT_TRUE(computeUncertainty(s->sim.session, linear_only, SensorProfile::medallion()).ok());
}

TEST(Uncertainty, SigmaExtrasAreReadFromTheCalibrationFile) {
  Calibration cal = sim::trueCalibration(sim::drawDevice({}, 7, 5.0), 9.81);
  cal.accelerometer->extra.push_back(
      {"sigma", R"({"O": [0.0009, 0.0005, 0.0003], "S": [0.57, 0.28, 0.23]})"});
  // Through the file's text and back, as `geste analyze` reads it.
  auto parsed = parseCalibrationJson(calibrationToJson(cal), "cal.json");
  ASSERT_TRUE(parsed.ok()) << parsed.error().toString();
  auto sigma = sigmaFromCalibration(*parsed->accelerometer, SensorKind::kAccelerometer);
  ASSERT_TRUE(sigma.ok());
  ASSERT_TRUE(sigma->has_value());
  EXPECT_EQ((*sigma)->O, Vec3(0.0009, 0.0005, 0.0003));
  EXPECT_EQ((*sigma)->S, Vec3(0.57, 0.28, 0.23));
  auto absent = sigmaFromCalibration(*parsed->magnetometer, SensorKind::kMagnetometer);
  ASSERT_TRUE(absent.ok());
  EXPECT_FALSE(absent->has_value());
  SensorCalibration broken = *parsed->accelerometer;
  broken.extra = {{"sigma", R"({"O": [0.1, 0.2], "S": [1, 2, 3]})"}};
  auto bad = sigmaFromCalibration(broken, SensorKind::kAccelerometer);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("accelerometer.sigma.O"), std::string::npos);
  broken.extra = {{"sigma", R"({"O": [0.1, 0.2, 0.3], "S": [1, -2, 3]})"}};
  EXPECT_FALSE(sigmaFromCalibration(broken, SensorKind::kAccelerometer).ok());
  broken.extra = {{"sigma", "not json"}};
  EXPECT_FALSE(sigmaFromCalibration(broken, SensorKind::kAccelerometer).ok());
}

TEST(Uncertainty, ReportRepeatabilityRegressionBeatsExtremum) {
  // docs/method.md §4: the regression method is more repeatable than the extremum one for every
  // parameter of both sensors, and the accelerometer's regression σ(Sx) is 0.569.
  for (SensorKind sensor : {SensorKind::kAccelerometer, SensorKind::kMagnetometer}) {
    const Eq3Sigma r = reportRepeatabilitySigma(sensor, RepeatabilityColumn::kRegression);
    const Eq3Sigma e = reportRepeatabilitySigma(sensor, RepeatabilityColumn::kExtremum);
    EXPECT_TRUE((r.O.array() < e.O.array()).all());
    EXPECT_TRUE((r.S.array() < e.S.array()).all());
  }
  EXPECT_DOUBLE_EQ(reportRepeatabilitySigma(SensorKind::kAccelerometer, RepeatabilityColumn::kRegression).S.x(), 0.569);
  EXPECT_DOUBLE_EQ(reportRepeatabilitySigma(SensorKind::kMagnetometer, RepeatabilityColumn::kExtremum).O.x(), 0.01049);
}

// The Eq. 9 choice both doors make: the entry's own "sigma" first, else the report's column for
// its method; an extremum calibration gets the extremum column, every other method (a fit, the
// simulator's truth, a word Geste does not know, none) the regression one.
TEST(Uncertainty, ParameterSigmaPrefersTheCalibrationsOwnSigmaThenTheReportsColumn) {
  Calibration cal = sim::trueCalibration(sim::drawDevice({}, 7, 5.0), 9.81);
  SensorCalibration acc = *cal.accelerometer;
  acc.extra = {{"sigma", R"({"O": [0.001, 0.002, 0.003], "S": [0.1, 0.2, 0.3]})"}};
  acc.method = CalibrationMethod::kExtremum;
  auto own = parameterSigma(acc, SensorKind::kAccelerometer);
  ASSERT_TRUE(own.ok()) << own.error().toString();
  EXPECT_EQ(own->source, SigmaSource::kCalibration);
  EXPECT_EQ(own->sigma.S, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(toString(own->source), "calibration");

  acc.extra.clear();
  auto extremum = parameterSigma(acc, SensorKind::kAccelerometer);
  ASSERT_TRUE(extremum.ok());
  EXPECT_EQ(extremum->source, SigmaSource::kReportExtremum);
  EXPECT_EQ(toString(extremum->source), "report-extremum");
  EXPECT_DOUBLE_EQ(extremum->sigma.S.y(), 2.737);  // the report's extremum σ(Sy)

  SensorCalibration field = *cal.magnetometer;
  for (std::optional<CalibrationMethod> m :
       {std::optional<CalibrationMethod>(CalibrationMethod::kEllipsoid),
        std::optional<CalibrationMethod>(CalibrationMethod::kFull),
        std::optional<CalibrationMethod>(CalibrationMethod::kTruth),
        std::optional<CalibrationMethod>()}) {
    field.method = m;
    field.other_method = m ? "" : "someone-elses-fit";
    auto regression = parameterSigma(field, SensorKind::kMagnetometer);
    ASSERT_TRUE(regression.ok());
    EXPECT_EQ(regression->source, SigmaSource::kReportRegression);
    EXPECT_EQ(toString(regression->source), "report-regression");
    EXPECT_DOUBLE_EQ(regression->sigma.O.x(), 0.00355);  // the report's regression σ(Ox)
  }

  field.extra = {{"sigma", R"({"O": [0.1], "S": [1, 2, 3]})"}};
  auto bad = parameterSigma(field, SensorKind::kMagnetometer);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("magnetometer.sigma.O"), std::string::npos);
}

}  // namespace
}  // namespace geste::analysis
