// Cumulative trapezoid and Simpson against analytic integrals: polynomials of degree ≤ 3 (where
// the Simpson variant must be exact at every index, odd ones included), degree-1 for the
// trapezoid, and the convergence orders on a smooth non-polynomial signal.

#include "core/analysis/integration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace geste::analysis {
namespace {

struct Cubic {
  double c0, c1, c2, c3;
  double at(double t) const { return c0 + t * (c1 + t * (c2 + t * c3)); }
  double integral(double t) const {  // ∫0^t
    return t * (c0 + t * (c1 / 2.0 + t * (c2 / 3.0 + t * c3 / 4.0)));
  }
};

std::vector<double> sample(const Cubic& p, std::size_t n, double h) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = p.at(static_cast<double>(i) * h);
  return y;
}

TEST(Integration, SimpsonIsExactForCubicsAtEveryIndex) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> coef(-3.0, 3.0);
  std::uniform_real_distribution<double> step(0.001, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const Cubic p{coef(prng), coef(prng), coef(prng), coef(prng)};
    const double h = step(prng);
    const std::size_t n = 4 + static_cast<std::size_t>(trial % 37);
    const double initial = coef(prng);
    const auto out = cumulativeSimpson(sample(p, n, h), h, initial);
    ASSERT_EQ(out.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) * h;
      const double exact = initial + p.integral(t);
      const double scale = 1.0 + std::abs(exact) + std::abs(p.at(t)) * t;
      EXPECT_NEAR(out[i], exact, 1e-12 * scale) << "trial " << trial << " i " << i << " n " << n;
    }
  }
}

TEST(Integration, SimpsonWithThreeSamplesIsExactForParabolas) {
  const Cubic p{1.5, -2.0, 0.75, 0.0};
  const double h = 0.3;
  const auto out = cumulativeSimpson(sample(p, 3, h), h);
  EXPECT_NEAR(out[1], p.integral(h), 1e-14);
  EXPECT_NEAR(out[2], p.integral(2 * h), 1e-14);
}

TEST(Integration, SimpsonIsNotExactForDegreeFour) {
  // A test that the cubic exactness above is not an accident of a rule exact for everything:
  // t⁴ over [0, 1] with h = 0.25 must miss by Simpson's known error, h⁴/180 · (b−a) · 24.
  const double h = 0.25;
  std::vector<double> y(5);
  for (int i = 0; i < 5; ++i) y[i] = std::pow(i * h, 4);
  const auto out = cumulativeSimpson(y, h);
  const double error = out[4] - 0.2;
  EXPECT_NEAR(error, std::pow(h, 4) / 180.0 * 24.0, 1e-14);
}

TEST(Integration, TrapezoidIsExactForLinesAndMatchesTheFormula) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> coef(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Cubic line{coef(prng), coef(prng), 0.0, 0.0};
    const double h = 0.01 + 0.001 * trial;
    const auto out = cumulativeTrapezoid(sample(line, 50, h), h, 2.0);
    for (std::size_t i = 0; i < 50; ++i) {
      EXPECT_NEAR(out[i], 2.0 + line.integral(static_cast<double>(i) * h), 1e-12);
    }
  }
  // The parabola t² on a grid: trapezoid error at t = 1 is h²/6 exactly (h = 0.1).
  std::vector<double> y(11);
  for (int i = 0; i <= 10; ++i) y[i] = (i * 0.1) * (i * 0.1);
  EXPECT_NEAR(cumulativeTrapezoid(y, 0.1).back() - 1.0 / 3.0, 0.01 / 6.0, 1e-15);
}

TEST(Integration, ConvergenceOrdersOnASine) {
  // ∫0^t sin = 1 − cos t. Halving h divides the trapezoid's error by ≈ 4, Simpson's by ≈ 16.
  auto worst = [](IntegrationRule rule, std::size_t n) {
    const double h = 3.0 / static_cast<double>(n - 1);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = std::sin(static_cast<double>(i) * h);
    const auto out = cumulativeIntegral(std::span<const double>(y), h, rule);
    double e = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      e = std::max(e, std::abs(out[i] - (1.0 - std::cos(static_cast<double>(i) * h))));
    }
    return e;
  };
  const double t1 = worst(IntegrationRule::kTrapezoid, 101), t2 = worst(IntegrationRule::kTrapezoid, 201);
  const double s1 = worst(IntegrationRule::kSimpson, 101), s2 = worst(IntegrationRule::kSimpson, 201);
  EXPECT_NEAR(t1 / t2, 4.0, 0.1);
  EXPECT_GT(s1 / s2, 14.0);
  EXPECT_LT(s1 / s2, 18.0);
  EXPECT_LT(s1, t1 / 100.0);
}

TEST(Integration, VectorFormIntegratesEachComponent) {
  std::mt19937 prng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Vec3> y(64);
  std::vector<double> cx(64), cz(64);
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = Vec3(noise(prng), noise(prng), noise(prng));
    cx[i] = y[i].x();
    cz[i] = y[i].z();
  }
  for (IntegrationRule rule : {IntegrationRule::kTrapezoid, IntegrationRule::kSimpson}) {
    const auto v = cumulativeIntegral(std::span<const Vec3>(y), 0.005, rule, Vec3(1, 2, 3));
    const auto x = cumulativeIntegral(std::span<const double>(cx), 0.005, rule, 1.0);
    const auto z = cumulativeIntegral(std::span<const double>(cz), 0.005, rule, 3.0);
    for (std::size_t i = 0; i < y.size(); ++i) {
      EXPECT_DOUBLE_EQ(v[i].x(), x[i]);
      EXPECT_DOUBLE_EQ(v[i].z(), z[i]);
    }
  }
}

TEST(Integration, IrregularTrapezoidAndItsErrors) {
  const std::vector<double> t = {0.0, 0.1, 0.35, 0.4, 1.0};
  std::vector<double> y;
  for (double ti : t) y.push_back(3.0 * ti - 1.0);
  auto out = cumulativeTrapezoid(std::span<const double>(y), std::span<const double>(t), 0.5);
  ASSERT_TRUE(out.ok());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR((*out)[i], 0.5 + 1.5 * t[i] * t[i] - t[i], 1e-14);
  }
  const std::vector<double> bad_t = {0.0, 0.2, 0.1};
  const std::vector<double> y3 = {1, 1, 1};
  EXPECT_FALSE(cumulativeTrapezoid(std::span<const double>(y3), std::span<const double>(bad_t)).ok());
  EXPECT_FALSE(cumulativeTrapezoid(std::span<const double>(y3), std::span<const double>(t)).ok());
}

TEST(Integration, ShortAndEmptyInputs) {
  EXPECT_TRUE(cumulativeSimpson({}, 0.1).empty());
  const std::vector<double> one = {4.0};
  EXPECT_EQ(cumulativeSimpson(one, 0.1, 2.0), std::vector<double>{2.0});
  const std::vector<double> two = {1.0, 3.0};
  EXPECT_DOUBLE_EQ(cumulativeSimpson(two, 0.5)[1], 1.0);  // the trapezoid
  EXPECT_EQ(parseIntegrationRule("simpson").value(), IntegrationRule::kSimpson);
  EXPECT_EQ(parseIntegrationRule("trapezoid").value(), IntegrationRule::kTrapezoid);
  EXPECT_EQ(parseIntegrationRule("euler").error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::analysis
