#include "core/feedback/tone.h"

#include <algorithm>
#include <cmath>

namespace geste::feedback {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kFullScale = 32767.0;

std::int16_t toPcm(double x) {
  return static_cast<std::int16_t>(std::lround(std::clamp(x, -1.0, 1.0) * kFullScale));
}
}  // namespace

std::vector<std::int16_t> synthesizeTone(const ToneAction& tone, const PcmFormat& format) {
  const auto n = static_cast<std::size_t>(std::lround(tone.duration_s * format.sample_rate_hz));
  const auto ramp = std::min<std::size_t>(
      n / 2, static_cast<std::size_t>(std::lround(format.ramp_s * format.sample_rate_hz)));
  const double volume = std::clamp(tone.volume, 0.0, 1.0);
  std::vector<std::int16_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    double envelope = 1.0;
    if (ramp > 0 && i < ramp) {
      envelope = 0.5 - 0.5 * std::cos(kTwoPi * 0.5 * static_cast<double>(i) / ramp);
    } else if (ramp > 0 && i >= n - ramp) {
      envelope = 0.5 - 0.5 * std::cos(kTwoPi * 0.5 * static_cast<double>(n - 1 - i) / ramp);
    }
    const double phase = kTwoPi * tone.frequency_hz * static_cast<double>(i) / format.sample_rate_hz;
    out[i] = toPcm(volume * envelope * std::sin(phase));
  }
  return out;
}

void Sonifier::render(double pitch_hz, double volume, std::size_t samples,
                      std::vector<std::int16_t>* out) {
  const double target = std::clamp(volume, 0.0, 1.0);
  const double step = kTwoPi * pitch_hz / format_.sample_rate_hz;
  const double start = amplitude_;
  for (std::size_t i = 0; i < samples; ++i) {
    const double a = start + (target - start) * static_cast<double>(i + 1) / samples;
    out->push_back(toPcm(a * std::sin(phase_)));
    phase_ = std::fmod(phase_ + step, kTwoPi);
  }
  if (samples > 0) amplitude_ = target;
}

}  // namespace geste::feedback
