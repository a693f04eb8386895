#include "core/earth/normal_gravity.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geste::earth {
namespace {

// WGS 84 (NIMA TR8350.2, tables 3.1 and 3.4).
constexpr double kA_m = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kB_m = kA_m * (1.0 - kF);
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kGammaEquator_mps2 = 9.7803253359;
constexpr double kGammaPole_mps2 = 9.8321849378;
constexpr double kM = 0.00344978650684;  // omega^2 a^2 b / GM

// Somigliana's closed form on the ellipsoid (TR8350.2 eq. 4-1).
double somigliana(double lat_deg) {
  const double s2 = std::pow(std::sin(lat_deg * M_PI / 180.0), 2);
  const double k = (kB_m * kGammaPole_mps2) / (kA_m * kGammaEquator_mps2) - 1.0;
  return kGammaEquator_mps2 * (1.0 + k * s2) / std::sqrt(1.0 - kE2 * s2);
}

TEST(NormalGravity, MatchesTheDefiningValuesAtTheEquatorAndThePoles) {
  // The published constants have 10 decimals (the pole's is truncated: 9.83218493786...).
  EXPECT_NEAR(normalGravity_mps2(0.0, 0.0), kGammaEquator_mps2, 1e-10);
  EXPECT_NEAR(normalGravity_mps2(90.0, 0.0), kGammaPole_mps2, 1e-10);
  EXPECT_NEAR(normalGravity_mps2(-90.0, 0.0), kGammaPole_mps2, 1e-10);
}

TEST(NormalGravity, IsSomiglianaOnTheEllipsoid) {
  for (double lat = -90.0; lat <= 90.0; lat += 7.5) {
    // Somigliana with the 10-decimal constants: agreement to their rounding, ~1e-10.
    EXPECT_NEAR(normalGravity_mps2(lat, 0.0), somigliana(lat), 2e-10) << lat;
  }
}

// The usual free-air correction, -3.086e-6 m/s² per metre, is a linearisation: it is within
// 5e-6 m/s² of the exact value up to 1 km. The second-order series of TR8350.2 eq. 4-3 keeps
// only first-order terms in the flattening, so it drifts by ~1e-10 m/s² per metre of height
// (1.5e-6 m/s² at 20 km): the tolerance is 1.5e-10 |h| + 1e-9.
TEST(NormalGravity, AgreesWithTheFreeAirCorrectionsAboveTheEllipsoid) {
  for (double lat : {0.0, 30.0, 45.0, 48.8566, 60.0, 89.0}) {
    const double g0 = somigliana(lat);
    const double s2 = std::pow(std::sin(lat * M_PI / 180.0), 2);
    for (double h : {-400.0, 100.0, 500.0, 1000.0}) {
      EXPECT_NEAR(normalGravity_mps2(lat, h), g0 - 3.086e-6 * h, 5e-6) << lat << " " << h;
    }
    for (double h : {-400.0, 1000.0, 3000.0, 8848.0, 20000.0}) {
      const double series = g0 * (1.0 - 2.0 / kA_m * (1.0 + kF + kM - 2.0 * kF * s2) * h +
                                  3.0 * h * h / (kA_m * kA_m));
      EXPECT_NEAR(normalGravity_mps2(lat, h), series, 1.5e-10 * std::abs(h) + 1e-9)
          << lat << " " << h;
    }
  }
}

struct Golden {
  double latitude_deg, height_m, gravity_mps2;
};
constexpr Golden kGolden[] = {
#include "normal_gravity_golden.inc"
};

// Against the closed-form normal potential evaluated independently (mpmath, 40 digits,
// normal_gravity_golden.py): 1e-9 m/s², far below any accelerometer's resolution.
TEST(NormalGravity, MatchesTheExactNormalFieldAtHeight) {
  ASSERT_GE(std::size(kGolden), 70u);
  for (const Golden& g : kGolden) {
    EXPECT_NEAR(normalGravity_mps2(g.latitude_deg, g.height_m), g.gravity_mps2, 1e-9)
        << g.latitude_deg << " " << g.height_m;
  }
}

TEST(NormalGravity, IsNaNOutsideItsDomain) {
  EXPECT_TRUE(std::isnan(normalGravity_mps2(91.0, 0.0)));
  EXPECT_TRUE(std::isnan(normalGravity_mps2(std::nan(""), 0.0)));
  EXPECT_TRUE(std::isnan(normalGravity_mps2(0.0, INFINITY)));
}

}  // namespace
}  // namespace geste::earth
