#pragma once
// The PCM samples of the sounds the feedback rules ask for, so the workbench only has to
// hand them to its audio output (Qt Multimedia's QAudioSink) and a test can check them.
// 16-bit signed mono. A tone has raised-cosine ramps at both ends (5 ms by default): a sine
// switched on or off abruptly clicks, and a click in an earpiece is heard as a second beep.

#include <cstdint>
#include <vector>

#include "core/feedback/rules.h"

namespace geste::feedback {

struct PcmFormat {
  double sample_rate_hz = 48000.0;  // [Hz]
  double ramp_s = 0.005;            // raised-cosine fade in and out [s]
};

// round(duration · rate) samples of volume · 32767 · sin(2π f n / rate), faded in and out.
std::vector<std::int16_t> synthesizeTone(const ToneAction& tone, const PcmFormat& format = {});

// A continuous tone whose pitch and volume change without a click: the phase carries over
// from one render() to the next and the amplitude glides over the block.
class Sonifier {
 public:
  explicit Sonifier(PcmFormat format = {}) : format_(format) {}
  // Appends `samples` samples at pitch_hz and volume (0..1) to *out.
  void render(double pitch_hz, double volume, std::size_t samples, std::vector<std::int16_t>* out);
  void reset() { phase_ = 0.0; amplitude_ = 0.0; }

 private:
  PcmFormat format_;
  double phase_ = 0.0;      // [rad]
  double amplitude_ = 0.0;  // the last sample's amplitude (0..1)
};

}  // namespace geste::feedback
