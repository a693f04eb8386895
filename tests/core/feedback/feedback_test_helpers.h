#pragma once
// Streams for the feedback tests: simulator sessions calibrated with the device's truth, fed
// to an engine in blocks of chosen sizes.

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <vector>

#include "core/analysis/calibrated_series.h"
#include "core/feedback/engine.h"
#include "core/feedback/live_input.h"
#include "core/sim/device.h"
#include "core/sim/simulator.h"

namespace geste::feedback::testing {

struct Stream {
  std::vector<double> time_s;
  std::vector<Vec3> acc, field;
  std::vector<std::vector<double>> channels;  // extra raw channels (tests add a trigger)
  std::vector<std::string> channel_names;
  double rate_hz = 200.0;
};

inline std::optional<std::pair<sim::SimulatedSession, Stream>> simulatedStream(
    const sim::ScenarioOptions& options) {
  auto s = sim::simulate(options);
  EXPECT_TRUE(s.ok()) << s.error().toString();
  if (!s.ok()) return std::nullopt;
  const Calibration cal = sim::trueCalibration(s->truth.device, s->truth.gravity_mps2);
  auto series = analysis::applyCalibration(s->session, cal, SensorProfile::medallion());
  EXPECT_TRUE(series.ok());
  if (!series.ok()) return std::nullopt;
  Stream st;
  st.time_s = s->session.time.materialize();
  st.acc = series->acc_sensor_mps2;
  st.field = series->field_sensor_unit;
  st.rate_hz = options.rate_hz;
  return std::make_pair(std::move(*s), std::move(st));
}

inline sim::ScenarioOptions scenario(sim::Scenario which, std::uint64_t seed) {
  sim::ScenarioOptions o;
  o.scenario = which;
  o.seed = seed;
  o.record_truth_samples = false;
  return o;
}

// Feeds `stream` to a new engine for `rules`, cutting it with `next_size` (whole when empty).
inline std::vector<Decision> run(const RuleSet& rules, const Stream& stream,
                                 const std::function<std::size_t()>& next_size = {},
                                 FeedbackEngine* keep = nullptr) {
  StreamSetup setup;
  setup.sample_rate_hz = stream.rate_hz;
  setup.channel_names = stream.channel_names;
  auto engine = FeedbackEngine::create(rules, setup);
  EXPECT_TRUE(engine.ok()) << (engine.ok() ? "" : engine.error().toString());
  if (!engine.ok()) return {};
  std::vector<Decision> out;
  const std::size_t n = stream.time_s.size();
  std::size_t begin = 0;
  std::vector<std::span<const double>> ch(stream.channels.size());
  while (begin < n) {
    std::size_t size = next_size ? std::max<std::size_t>(1, next_size()) : n;
    size = std::min(size, n - begin);
    for (std::size_t c = 0; c < ch.size(); ++c) {
      ch[c] = std::span<const double>(stream.channels[c]).subspan(begin, size);
    }
    LiveBlock b;
    b.time_s = std::span<const double>(stream.time_s).subspan(begin, size);
    b.acc_sensor_mps2 = std::span<const Vec3>(stream.acc).subspan(begin, size);
    b.field_sensor_unit = std::span<const Vec3>(stream.field).subspan(begin, size);
    b.channels = ch;
    EXPECT_TRUE(engine->process(b, &out).ok());
    begin += size;
  }
  if (keep) *keep = std::move(*engine);
  return out;
}

}  // namespace geste::feedback::testing
