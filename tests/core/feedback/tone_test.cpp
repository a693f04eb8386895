// Tone PCM: the sample count, the peak amplitude, the pitch (zero crossings and a Goertzel
// filter), the fades that keep it from clicking; the sonifier's phase continuity.

#include "core/feedback/tone.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geste::feedback {
namespace {

// Power of `x` at f by the Goertzel recurrence, normalised by the signal's own power.
double goertzelFraction(const std::vector<std::int16_t>& x, double f, double rate) {
  const double w = 2.0 * 3.141592653589793 * f / rate;
  double s1 = 0.0, s2 = 0.0, energy = 0.0;
  for (std::int16_t v : x) {
    const double s0 = v + 2.0 * std::cos(w) * s1 - s2;
    s2 = s1;
    s1 = s0;
    energy += static_cast<double>(v) * v;
  }
  const double power = s1 * s1 + s2 * s2 - 2.0 * std::cos(w) * s1 * s2;
  return 2.0 * power / (static_cast<double>(x.size()) * energy);
}

TEST(Tone, SamplesAmplitudePitchAndFades) {
  for (double f : {220.0, 440.0, 1000.0, 3150.0}) {
    ToneAction t;
    t.frequency_hz = f;
    t.duration_s = 0.25;
    t.volume = 0.5;
    const auto pcm = synthesizeTone(t);
    ASSERT_EQ(pcm.size(), 12000u);
    int peak = 0;
    for (auto v : pcm) peak = std::max(peak, std::abs(static_cast<int>(v)));
    EXPECT_NEAR(peak, 0.5 * 32767, 0.5 * 32767 * 0.01);
    // Rising zero crossings over the steady part: f · its length.
    int crossings = 0;
    for (std::size_t i = 241; i < pcm.size() - 240; ++i) {
      if (pcm[i - 1] < 0 && pcm[i] >= 0) ++crossings;
    }
    EXPECT_NEAR(crossings, f * (pcm.size() - 481) / 48000.0, 1.5);
    EXPECT_GT(goertzelFraction(pcm, f, 48000.0), 0.95);
    // Faded: it starts at 0 and the first millisecond stays far below the peak.
    EXPECT_EQ(pcm.front(), 0);
    for (std::size_t i = 0; i < 48; ++i) EXPECT_LT(std::abs(pcm[i]), 0.1 * 0.5 * 32767);
    EXPECT_LT(std::abs(pcm.back()), 0.01 * 32767);
  }
}

TEST(Tone, VolumeZeroIsSilenceAndShortTonesKeepTheirFades) {
  ToneAction t;
  t.volume = 0.0;
  for (auto v : synthesizeTone(t)) EXPECT_EQ(v, 0);
  t.volume = 1.0;
  t.duration_s = 0.004;  // shorter than two fades
  const auto pcm = synthesizeTone(t);
  ASSERT_EQ(pcm.size(), 192u);
  EXPECT_EQ(pcm.front(), 0);
}

TEST(Sonifier, PhaseCarriesOverBlocksWithoutAJump) {
  Sonifier s;
  std::vector<std::int16_t> out;
  s.render(500.0, 0.8, 100, &out);
  for (int k = 0; k < 50; ++k) s.render(500.0, 0.8, 37, &out);
  // One continuous 500 Hz sine after the fade in: no sample-to-sample jump beyond the
  // largest slope of the sine (2π f / rate · amplitude).
  const double max_step = 2.0 * 3.141592653589793 * 500.0 / 48000.0 * 0.8 * 32767 * 1.02 + 1;
  for (std::size_t i = 101; i < out.size(); ++i) {
    EXPECT_LE(std::abs(out[i] - out[i - 1]), max_step) << i;
  }
  EXPECT_GT(goertzelFraction(std::vector<std::int16_t>(out.begin() + 100, out.end()), 500.0,
                             48000.0),
            0.95);
}

}  // namespace
}  // namespace geste::feedback
