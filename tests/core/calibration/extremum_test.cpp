#include "core/calibration/extremum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace geste::calib {
namespace {

// The six axis points of a known model give Eq. 4–5 exactly.
TEST(Extremum, SixAxisPointsGiveTheModel) {
  const Vec3 S(140.3, 139.4, 134.8), b(0.49, 0.50, 0.515);
  std::vector<Vec3> r;
  for (int j = 0; j < 3; ++j) {
    for (double s : {1.0, -1.0}) {
      Vec3 v = b;
      v[j] += s * 9.81 / S[j];
      r.push_back(v);
    }
  }
  auto fit = fitExtremum(r, {}, 9.81);
  ASSERT_TRUE(fit.ok());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(fit->eq3.S[k], S[k], 1e-9);
    EXPECT_NEAR(fit->eq3.O[k], 1.0 / b[k], 1e-12);
    EXPECT_DOUBLE_EQ(fit->ratio_max[k], r[2 * k][k]);
    EXPECT_EQ(fit->index_max[k], 2u * k);
    EXPECT_EQ(fit->index_min[k], 2u * k + 1);
  }
}

// The report's formulas, literally: O = Vcc / ((Vmax + Vmin) / 2), S = 2·9.81·Vcc / (Vmax − Vmin).
TEST(Extremum, MatchesTheReportsVoltageFormulas) {
  const double vcc = 5.0;
  const double vmax = 2.5893, vmin = 2.2977;  // volts on one channel
  std::vector<Vec3> r = {Vec3(vmax, 0.5, 0.5) / vcc, Vec3(vmin, 0.4, 0.4) / vcc,
                         Vec3(2.4, 0.45, 0.45) / vcc};
  auto fit = fitExtremum(r, {}, 9.81);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->eq3.O[0], vcc / ((vmax + vmin) / 2.0), 1e-12);
  EXPECT_NEAR(fit->eq3.S[0], 2.0 * 9.81 * vcc / (vmax - vmin), 1e-9);
}

TEST(Extremum, MaskAndErrors) {
  std::vector<Vec3> r = {Vec3(0.6, 0.6, 0.6), Vec3(0.4, 0.4, 0.4), Vec3(0.9, 0.9, 0.9)};
  const std::vector<std::uint8_t> use = {1, 1, 0};  // the spike is not used
  auto fit = fitExtremum(r, use, 1.0);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->eq3.S[0], 2.0 / 0.2, 1e-12);
  EXPECT_FALSE(fitExtremum(r, std::vector<std::uint8_t>{0, 0, 0}, 1.0).ok());
  EXPECT_FALSE(fitExtremum(std::vector<Vec3>(4, Vec3::Ones()), {}, 1.0).ok());  // never changed
}

// The low-pass removes a 10 Hz micro-acceleration riding on a slow swing, so the extremes are
// the swing's; without it they are off by the tremor's amplitude.
TEST(Extremum, LowPassRemovesTremorFromTheExtremes) {
  const double rate = 200.0;
  std::vector<Vec3> r;
  for (int i = 0; i < 4000; ++i) {
    const double t = i / rate;
    const double slow = 0.07 * std::sin(2.0 * kPi * 0.1 * t);
    const double tremor = 0.002 * std::sin(2.0 * kPi * 10.0 * t);
    r.push_back(Vec3(0.5 + slow + tremor, 0.5 + slow, 0.5 - slow));
  }
  auto raw = fitExtremum(r, {}, 9.81);
  auto lp = lowpassRatios(r, rate, 5, 2.0);
  ASSERT_TRUE(raw.ok() && lp.ok());
  auto filtered = fitExtremum(*lp, {}, 9.81);
  ASSERT_TRUE(filtered.ok());
  const double truth = 2.0 * 9.81 / 0.14;
  EXPECT_GT(std::abs(raw->eq3.S[0] / truth - 1.0), 0.02);
  EXPECT_LT(std::abs(filtered->eq3.S[0] / truth - 1.0), 1e-3);
  EXPECT_FALSE(lowpassRatios(r, rate, 5, 150.0).ok());  // above Nyquist
}

}  // namespace
}  // namespace geste::calib
