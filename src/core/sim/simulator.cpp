#include "core/sim/simulator.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/version.h"
#include "core/sim/biquad.h"
#include "core/sim/rng.h"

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

TruthSample makeTruthSample(double t, const MotionState& s, const Vec3& f, const Vec3& h) {
  TruthSample out;
  out.time_s = t;
  out.q_sensor_to_earth = s.attitude.q_sensor_to_earth;
  out.euler_deg = eulerDegFromQuat(s.attitude.q_sensor_to_earth);
  out.omega_sensor_radps = s.attitude.omega_sensor_radps;
  out.acc_earth_mps2 = s.translation.acc_mps2;
  out.vel_earth_mps = s.translation.vel_mps;
  out.pos_earth_m = s.translation.pos_m;
  out.specific_force_sensor_mps2 = f;
  out.field_sensor = h;
  out.disturbance_earth = s.disturbance.delta_earth;
  out.disturbed = s.disturbance.active;
  out.phase_id = s.phase_id;
  return out;
}

class Quantizer {
 public:
  explicit Quantizer(const ChainOptions& c)
      : lsb_(c.lsbV()), lo_(-std::ldexp(1.0, c.adc_bits - 1)), hi_(-lo_ - 1.0) {}
  double operator()(double volts) const {
    return std::clamp(std::round(volts / lsb_), lo_, hi_) * lsb_;
  }

 private:
  double lsb_, lo_, hi_;
};

}  // namespace

Result<SimulatedSession> simulate(const ScenarioOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const SensorProfile profile = SensorProfile::medallion();
  const Vec3 field_ref = profile.referenceFieldNWU(options.inclination_deg);
  auto built = buildTrajectory(options, field_ref);
  if (!built) return built.error();
  auto trajectory = std::make_shared<const Trajectory>(std::move(*built));

  const ChainOptions& chain = options.chain;
  const double duration = options.duration_s.value_or(trajectory->natural_duration_s);
  const double count_d = std::max(1.0, std::round(duration * options.rate_hz));
  if (count_d > kMaxOutputSamples) {
    return Error::usage("duration x rate exceeds 50 million samples");
  }
  const auto count = static_cast<std::size_t>(count_d);
  const std::size_t k =
      chain.bandwidth
          ? static_cast<std::size_t>(std::ceil(chain.internal_min_rate_hz / options.rate_hz))
          : 1;
  const double internal_rate = options.rate_hz * static_cast<double>(k);

  SimulatedSession out;
  out.options = options;
  out.options.progress = nullptr;
  out.trajectory = trajectory;
  Truth& truth = out.truth;
  truth.scenario = options.scenario;
  truth.seed = options.seed;
  truth.device_seed = options.deviceSeed();
  truth.rate_hz = options.rate_hz;
  truth.internal_rate_hz = internal_rate;
  truth.samples = count;
  truth.duration_s = static_cast<double>(count) / options.rate_hz;
  truth.gravity_mps2 = options.gravity_mps2;
  truth.inclination_deg = options.inclination_deg;
  truth.polarity = profile.field_polarity;
  truth.field_reference_earth = field_ref;
  truth.device = drawDevice(options.device, options.deviceSeed(), chain.vcc_nominal_V);
  truth.chain = chain;
  truth.phases = trajectory->phases;
  truth.holds = trajectory->holds;
  truth.disturbances = trajectory->disturbances;
  truth.free_axis = trajectory->free_axis;
  truth.initial_attitude = trajectory->initial_attitude;
  truth.mass_kg = trajectory->mass_kg;
  truth.reps = trajectory->reps;
  truth.shots = trajectory->shots;
  truth.clock_lead_s = trajectory->clock_lead_s;
  truth.cyclic = trajectory->cyclic;
  if (options.record_truth_samples) truth.series.reserve(count);

  std::array<std::vector<double>, 7> volts;
  for (auto& v : volts) v.resize(count);
  std::vector<ButterworthLowpass2> filters;
  if (chain.bandwidth) {
    filters.assign(6, ButterworthLowpass2(chain.bandwidth_hz, internal_rate));
  }
  Rng noise(options.seed, RngStream::kNoise);
  const Quantizer quantize(chain);
  const LinearModel& acc_model = truth.device.accelerometer.model;
  const LinearModel& mag_model = truth.device.magnetometer.model;
  const std::array<double, 6> sigma = {chain.accel_noise_V, chain.accel_noise_V,
                                       chain.accel_noise_V, chain.field_noise_V,
                                       chain.field_noise_V, chain.field_noise_V};

  const std::size_t internal_count = (count - 1) * k + 1;
  const std::size_t progress_every = std::max<std::size_t>(1, internal_count / 100);
  for (std::size_t j = 0; j < internal_count; ++j) {
    if (j % progress_every == 0 &&
        !reportProgress(options.progress,
                        static_cast<double>(j) / static_cast<double>(internal_count))) {
      return Error::cancelled();
    }
    const double t = static_cast<double>(j) / internal_rate;
    const MotionState state = trajectory->at(t);
    const Vec3 f = specificForceSensor(state, options.gravity_mps2);
    const Vec3 h = fieldSensor(state, field_ref);
    // Ratios V/Vcc: the sensor is ratiometric, so its analog chain is simulated in ratios and
    // the instantaneous supply multiplies them at the sampling instant.
    std::array<double, 6> ratio;
    const Vec3 ra = acc_model.voltsFromPhysical(f, 1.0);
    const Vec3 rh = mag_model.voltsFromPhysical(h, 1.0);
    for (int c = 0; c < 3; ++c) {
      ratio[c] = ra[c];
      ratio[3 + c] = rh[c];
    }
    if (chain.bandwidth) {
      for (std::size_t c = 0; c < 6; ++c) {
        if (j == 0) filters[c].settle(ratio[c]);
        ratio[c] = filters[c].step(ratio[c]);
      }
    }
    if (j % k != 0) continue;
    const std::size_t n = j / k;
    if (options.record_truth_samples) {
      truth.series.push_back(makeTruthSample(static_cast<double>(n) / options.rate_hz, state, f, h));
    }
    const double vcc = chain.vcc_nominal_V + (chain.noise ? chain.vcc_noise_V * noise.normal() : 0.0);
    for (std::size_t c = 0; c < 6; ++c) {
      double v = vcc * ratio[c];
      if (chain.clip_to_supply) v = std::clamp(v, 0.0, vcc);
      if (chain.noise) v += sigma[c] * noise.normal();
      volts[c][n] = chain.quantize ? quantize(v) : v;
    }
    volts[6][n] = chain.quantize ? quantize(vcc) : vcc;
  }
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();

  Session& session = out.session;
  session.format = std::string("simulated");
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
