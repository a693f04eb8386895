#include "core/sim/simulator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/version.h"
#include "core/sim/sample_stream.h"

namespace geste::sim {

Vec3 specificForceSensor(const MotionState& state, double gravity_mps2) {
  return state.attitude.q_sensor_to_earth.conjugate() *
         (state.translation.acc_mps2 + Vec3(0.0, 0.0, gravity_mps2));
}

Vec3 fieldSensor(const MotionState& state, const Vec3& field_reference_earth) {
  return state.attitude.q_sensor_to_earth.conjugate() *
         (field_reference_earth + state.disturbance.delta_earth);
}

namespace {

constexpr std::array<const char*, 7> kHeaders = {"Ax (V)", "Ay (V)", "Az (V)", "Hx (V)",
                                                 "Hy (V)", "Hz (V)", "Vcc (V)"};

}  // namespace

Result<SimulatedSession> simulate(const ScenarioOptions& options) {
  auto created = SampleStream::create(options);
  if (!created) return created.error();
  SampleStream& stream = *created;
  const std::size_t count = stream.count();

  SimulatedSession out;
  out.options = stream.options();
  out.trajectory = stream.trajectory();
  out.truth = stream.truth();
  Truth& truth = out.truth;
  if (options.record_truth_samples) truth.series.resize(count);

  std::array<std::vector<double>, 7> volts;
  for (auto& v : volts) v.resize(count);
  std::array<double, 7> sample{};
  const std::size_t progress_every = std::max<std::size_t>(1, count / 100);
  for (std::size_t n = 0; n < count; ++n) {
    if (n % progress_every == 0 &&
        !reportProgress(options.progress, static_cast<double>(n) / static_cast<double>(count))) {
      return Error::cancelled();
    }
    stream.next(sample, options.record_truth_samples ? &truth.series[n] : nullptr);
    for (std::size_t c = 0; c < 7; ++c) volts[c][n] = sample[c];
  }
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();

  Session& session = out.session;
  session.format = toString(SessionFormat::kSimulated);
  session.time = TimeBase::uniform(options.rate_hz, 0.0, count);
  session.time_column = true;
  for (std::size_t c = 0; c < 7; ++c) {
    session.channels.push_back(Channel{std::string(kMedallionChannels[c]), std::string(1, 'V'),
                                       std::string(kHeaders[c]), std::move(volts[c])});
  }
  session.metadata = {{"generator", std::string("geste ") + kVersion + " simulator"},
                      {"scenario", std::string(scenarioName(options.scenario))},
                      {"seed", std::to_string(options.seed)},
                      {"device_seed", std::to_string(options.deviceSeed())}};
  return out;
}

}  // namespace geste::sim
