#include "core/calibration/coverage.h"

#include <gtest/gtest.h>

#include <random>

#include "calibration_test_support.h"

namespace geste::calib {
namespace {

using testing::randomUnit;

TEST(Icosphere, CellsAndNeighbours) {
  for (int s = 0; s <= 3; ++s) {
    const Icosphere& sphere = Icosphere::withSubdivisions(s);
    EXPECT_EQ(sphere.size(), 20u << (2 * s));
    for (std::size_t c = 0; c < sphere.size(); ++c) {
      EXPECT_NEAR(sphere.centre(c).norm(), 1.0, 1e-12);
      EXPECT_EQ(sphere.neighbours(c).size(), 3u);  // a closed triangle mesh
    }
  }
  EXPECT_EQ(&Icosphere::withSubdivisions(1), &Icosphere::withSubdivisions(1));
}

// Near-equal areas: uniform random directions fill the cells within a few per cent of each
// other (a latitude/longitude grid would crowd the poles).
TEST(Icosphere, CellsHaveNearEqualAreas) {
  const Icosphere& sphere = Icosphere::withSubdivisions(1);
  std::mt19937 prng(42);
  std::vector<int> count(sphere.size(), 0);
  const int n = 400000;
  for (int i = 0; i < n; ++i) ++count[sphere.cellOf(randomUnit(prng))];
  const double mean = static_cast<double>(n) / sphere.size();
  for (int c : count) EXPECT_NEAR(c / mean, 1.0, 0.15);
}

TEST(Coverage, UniformDirectionsCoverEverything) {
  std::mt19937 prng(42);
  std::vector<Vec3> v(20000);
  for (Vec3& x : v) x = 9.81 * randomUnit(prng);
  const Coverage c = computeCoverage(v, {}, 0.005, QualityOptions{}, {});
  EXPECT_EQ(c.cells, 80u);
  EXPECT_EQ(c.covered, 80u);
  EXPECT_DOUBLE_EQ(c.fraction, 1.0);
  EXPECT_TRUE(c.missing.empty());
}

// Readings only with z ≥ 0: the accelerometer never saw +z pointing down. One region, centred
// on −z, and the instruction says so.
TEST(Coverage, HemisphereNamesTheMissingDirection) {
  std::mt19937 prng(42);
  std::vector<Vec3> v;
  while (v.size() < 20000) {
    const Vec3 u = randomUnit(prng);
    if (u.z() > 0.05) v.push_back(u);
  }
  GuidanceContext acc;
  const Coverage c = computeCoverage(v, {}, 0.005, QualityOptions{}, acc);
  EXPECT_LT(c.fraction, 0.6);
  EXPECT_GT(c.fraction, 0.4);
  ASSERT_FALSE(c.missing.empty());
  EXPECT_GT(c.missing.front().direction.dot(-Vec3::UnitZ()), 0.95);
  EXPECT_EQ(c.missing.front().axes, "-z");
  EXPECT_EQ(c.missing.front().advice, "turn the sensor so that +z points down");
}

// The mask and the minimum time per cell count.
TEST(Coverage, MaskAndMinimumTime) {
  std::mt19937 prng(42);
  std::vector<Vec3> v(20000);
  for (Vec3& x : v) x = randomUnit(prng);
  std::vector<std::uint8_t> use(v.size(), 1);
  for (std::size_t i = 0; i < v.size(); ++i) use[i] = v[i].x() < 0.0 ? 1 : 0;
  const Coverage masked = computeCoverage(v, use, 0.005, QualityOptions{}, {});
  EXPECT_LT(masked.fraction, 0.65);
  EXPECT_EQ(masked.missing.front().axes, "+x");
  QualityOptions strict;
  strict.min_cell_time_s = 10.0;  // 20000 × 5 ms = 100 s over 80 cells: 1.25 s each
  EXPECT_EQ(computeCoverage(v, {}, 0.005, strict, {}).covered, 0u);
}

TEST(Coverage, AccelerometerWords) {
  GuidanceContext acc;
  EXPECT_EQ(adviceFor(-Vec3::UnitZ(), acc), "turn the sensor so that +z points down");
  EXPECT_EQ(adviceFor(Vec3::UnitX(), acc), "turn the sensor so that +x points up");
  EXPECT_EQ(adviceFor(Vec3(1, 0, -1), acc),
            "turn the sensor so that +x points up and +z points down, each 45° from the "
            "vertical");
  EXPECT_EQ(adviceFor(Vec3(-1, -1, 1), acc),
            "turn the sensor so that +x points down, +y points down and +z points up, each 55° "
            "from the vertical");
  EXPECT_EQ(nearestAxesName(Vec3(0.1, -0.05, -1)), "-z");
  EXPECT_EQ(nearestAxesName(Vec3(1, 0.9, 0)), "+x+y");
}

// The medallion reports −B: a reading never seen along −z means +z never pointed along B.
// A +B sensor: the reading's own direction.
TEST(Coverage, FieldWordsFollowPolarityAndDip) {
  GuidanceContext minus_b;
  minus_b.kind = SensorKind::kMagnetometer;
  minus_b.polarity = FieldPolarity::kMinusB;
  minus_b.inclination_deg = 64.0;
  EXPECT_EQ(adviceFor(-Vec3::UnitZ(), minus_b),
            "turn the sensor so that +z points along the magnetic field (towards magnetic "
            "north, 64° below the horizontal)");
  GuidanceContext plus_b = minus_b;
  plus_b.polarity = FieldPolarity::kPlusB;
  plus_b.inclination_deg = -30.0;
  EXPECT_EQ(adviceFor(Vec3(1, 1, 0), plus_b),
            "turn the sensor so that the direction halfway between +x and +y points along the "
            "magnetic field (towards magnetic north, 30° above the horizontal)");
}

}  // namespace
}  // namespace geste::calib
