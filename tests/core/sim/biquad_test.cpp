// The simulated 200 Hz bandwidth: coefficients against scipy (butter_golden.py), the −3 dB
// point, and a measured sine response.

#include "core/sim/biquad.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/math_types.h"

namespace geste::sim {
namespace {

struct Golden {
  double fs;
  double b[3];
  double a[3];
};
// From butter_golden.py (scipy.signal.butter(2, 200, fs=fs)).
constexpr Golden kGolden[] = {
    {4000.0,
     {0.020083365564211236, 0.04016673112842247, 0.020083365564211236},
     {1.0, -1.5610180758007182, 0.6413515380575631}},
    {2000.0,
     {0.06745527388907192, 0.13491054777814385, 0.06745527388907192},
     {1.0, -1.1429805025399011, 0.41280159809618877}},
};

TEST(ButterworthLowpass2, ImpulseResponseMatchesScipy) {
  for (const Golden& g : kGolden) {
    ButterworthLowpass2 f(200.0, g.fs);
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    for (int n = 0; n < 200; ++n) {
      const double x = n == 0 ? 1.0 : 0.0;
      const double expected = g.b[0] * x + g.b[1] * x1 + g.b[2] * x2 - g.a[1] * y1 - g.a[2] * y2;
      x2 = x1;
      x1 = x;
      y2 = y1;
      y1 = expected;
      EXPECT_NEAR(f.step(x), expected, 1e-12) << "fs " << g.fs << " n " << n;
    }
  }
}

TEST(ButterworthLowpass2, MinusThreeDecibelsAtTheCutoff) {
  const ButterworthLowpass2 f(200.0, 4000.0);
  EXPECT_NEAR(f.gainAt(200.0), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.gainAt(0.0), 1.0, 1e-12);
  EXPECT_LT(f.gainAt(400.0), 0.25);  // ≈ −12 dB/octave
}

TEST(ButterworthLowpass2, MeasuredSineAmplitudeFollowsTheDesign) {
  const double fs = 4000.0;
  for (double freq : {20.0, 100.0, 200.0, 300.0}) {
    ButterworthLowpass2 f(200.0, fs);
    f.settle(0.0);
    double peak = 0.0;
    for (int n = 0; n < 8000; ++n) {
      const double y = f.step(std::sin(2.0 * kPi * freq * n / fs));
      if (n > 4000) peak = std::max(peak, std::abs(y));
    }
    // Sampled peaks miss the true crest by at most 1 − cos(π f / fs).
    EXPECT_NEAR(peak, f.gainAt(freq), 0.02 * f.gainAt(freq)) << freq;
  }
}

TEST(ButterworthLowpass2, SettledFilterHasNoStartTransient) {
  ButterworthLowpass2 f(200.0, 4000.0);
  f.settle(2.5);
  for (int n = 0; n < 100; ++n) EXPECT_NEAR(f.step(2.5), 2.5, 1e-14);
}

}  // namespace
}  // namespace geste::sim
