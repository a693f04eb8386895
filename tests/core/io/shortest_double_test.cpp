// writeShortestDouble against its truth, libstdc++'s std::to_chars: the same characters for
// every double, in seeded loops over all bit patterns and over the numbers Geste writes.

#include "core/io/shortest_double.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace geste::io {
namespace {

std::string reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string fast(double v) {
  char buf[kShortestDoubleWriteBytes];
  char* end = writeShortestDouble(buf, v);
  EXPECT_LE(end - buf, kMaxShortestDoubleChars);
  return std::string(buf, end);
}

TEST(ShortestDouble, EdgeValuesAsToChars) {
  const double values[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           0.001,
                           0.0001,
                           1e-5,
                           123456.0,
                           100000.0,
                           1e15,
                           1e16,
                           9007199254740991.0,
                           9007199254740992.0,
                           1.2345678901234568e20,
                           1e22,
                           1e100,
                           1e-100,
                           5e-324,
                           2.2250738585072014e-308,
                           -2.2250738585072014e-308,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           179.99999999999997,
                           -13.406257737905152,
                           0.018534479001906336,
                           1200.0,
                           1199.999,
                           12e3,
                           1.5e-7};
  for (const double v : values) EXPECT_EQ(fast(v), reference(v)) << reference(v);
}

TEST(ShortestDouble, EveryKindOfBitPatternAsToChars) {
  std::mt19937_64 rng(2007);
  for (int i = 0; i < 2'000'000; ++i) {
    const double v = std::bit_cast<double>(rng());
    ASSERT_EQ(fast(v), reference(v)) << "bits " << std::bit_cast<std::uint64_t>(v);
  }
}

// What the CSV files hold: times on a 1 kHz grid, angles, accelerations, small errors, values
// printed with few digits (the shortest form's ties between fixed and scientific live there).
TEST(ShortestDouble, TheNumbersGesteWritesAsToChars) {
  std::mt19937_64 rng(20070424);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::uniform_int_distribution<int> decimals(0, 17);
  std::uniform_int_distribution<int> power(-30, 30);
  for (int i = 0; i < 1'000'000; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    ASSERT_EQ(fast(t), reference(t)) << reference(t);
    const double a = angle(rng);
    ASSERT_EQ(fast(a), reference(a)) << reference(a);
    const double scale = std::pow(10.0, decimals(rng));
    const double rounded = std::round(a * scale) / scale;
    ASSERT_EQ(fast(rounded), reference(rounded)) << reference(rounded);
    const double tiny = a * std::pow(10.0, power(rng));
    ASSERT_EQ(fast(tiny), reference(tiny)) << reference(tiny);
    const double integer = std::round(a * std::pow(10.0, power(rng) / 2));
    ASSERT_EQ(fast(integer), reference(integer)) << reference(integer);
  }
}

}  // namespace
}  // namespace geste::io
