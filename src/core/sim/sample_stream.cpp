#include "core/sim/sample_stream.h"

#include <algorithm>
#include <cmath>

namespace geste::sim {

SampleStream::SampleStream(const ScenarioOptions& options,
                           std::shared_ptr<const Trajectory> trajectory)
    : options_(options), trajectory_(std::move(trajectory)), noise_(options.seed, RngStream::kNoise) {
  options_.progress = nullptr;
}

Result<SampleStream> SampleStream::create(const ScenarioOptions& options) {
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

  SampleStream s(options, trajectory);
  s.count_ = static_cast<std::size_t>(count_d);
  s.k_ = chain.bandwidth
             ? static_cast<std::uint64_t>(std::ceil(chain.internal_min_rate_hz / options.rate_hz))
             : 1;
  s.rate_hz_ = options.rate_hz;
  s.internal_rate_hz_ = options.rate_hz * static_cast<double>(s.k_);

  Truth& truth = s.truth_;
  truth.scenario = options.scenario;
  truth.seed = options.seed;
  truth.device_seed = options.deviceSeed();
  truth.rate_hz = options.rate_hz;
  truth.internal_rate_hz = s.internal_rate_hz_;
  truth.samples = s.count_;
  truth.duration_s = static_cast<double>(s.count_) / options.rate_hz;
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

  if (chain.bandwidth) {
    s.filters_.assign(6, ButterworthLowpass2(chain.bandwidth_hz, s.internal_rate_hz_));
  }
  s.sigma_ = {chain.accel_noise_V, chain.accel_noise_V, chain.accel_noise_V,
              chain.field_noise_V, chain.field_noise_V, chain.field_noise_V};
  s.lsb_ = chain.lsbV();
  s.code_lo_ = -std::ldexp(1.0, chain.adc_bits - 1);
  s.code_hi_ = -s.code_lo_ - 1.0;
  return s;
}

void SampleStream::stepInternal(std::uint64_t j, std::array<double, 6>& ratio,
                                MotionState* state_out, Vec3* f_out, Vec3* h_out) {
  const double t = static_cast<double>(j) / internal_rate_hz_;
  const MotionState state = trajectory_->at(t);
  const Vec3 f = specificForceSensor(state, options_.gravity_mps2);
  const Vec3 h = fieldSensor(state, truth_.field_reference_earth);
  // Ratios V/Vcc: the sensor is ratiometric, so its analog chain is simulated in ratios and
  // the instantaneous supply multiplies them at the sampling instant.
  const Vec3 ra = truth_.device.accelerometer.model.voltsFromPhysical(f, 1.0);
  const Vec3 rh = truth_.device.magnetometer.model.voltsFromPhysical(h, 1.0);
  for (int c = 0; c < 3; ++c) {
    ratio[c] = ra[c];
    ratio[3 + c] = rh[c];
  }
  if (!filters_.empty()) {
    for (std::size_t c = 0; c < 6; ++c) {
      if (j == 0) filters_[c].settle(ratio[c]);
      ratio[c] = filters_[c].step(ratio[c]);
    }
  }
  if (state_out != nullptr) {
    *state_out = state;
    *f_out = f;
    *h_out = h;
  }
}

void SampleStream::next(std::array<double, 7>& volts, TruthSample* truth) {
  const std::uint64_t n = next_++;
  // The internal samples since the previous output one, through the bandwidth filter; the
  // output takes the last (point sampling, as an ADC does).
  std::array<double, 6> ratio{};
  const std::uint64_t last = n * k_;
  for (std::uint64_t j = n == 0 ? 0 : (n - 1) * k_ + 1; j < last; ++j) {
    stepInternal(j, ratio, nullptr, nullptr, nullptr);
  }
  MotionState state;
  Vec3 f, h;
  stepInternal(last, ratio, &state, &f, &h);
  if (truth != nullptr) {
    const double t = static_cast<double>(n) / rate_hz_;
    *truth = TruthSample{};
    truth->time_s = t;
    truth->q_sensor_to_earth = state.attitude.q_sensor_to_earth;
    truth->euler_deg = eulerDegFromQuat(state.attitude.q_sensor_to_earth);
    truth->omega_sensor_radps = state.attitude.omega_sensor_radps;
    truth->acc_earth_mps2 = state.translation.acc_mps2;
    truth->vel_earth_mps = state.translation.vel_mps;
    truth->pos_earth_m = state.translation.pos_m;
    truth->specific_force_sensor_mps2 = f;
    truth->field_sensor = h;
    truth->disturbance_earth = state.disturbance.delta_earth;
    truth->disturbed = state.disturbance.active;
    truth->phase_id = state.phase_id;
  }
  const ChainOptions& chain = options_.chain;
  auto quantize = [this](double v) {
    return std::clamp(std::round(v / lsb_), code_lo_, code_hi_) * lsb_;
  };
  const double vcc =
      chain.vcc_nominal_V + (chain.noise ? chain.vcc_noise_V * noise_.normal() : 0.0);
  for (std::size_t c = 0; c < 6; ++c) {
    double v = vcc * ratio[c];
    if (chain.clip_to_supply) v = std::clamp(v, 0.0, vcc);
    if (chain.noise) v += sigma_[c] * noise_.normal();
    volts[c] = chain.quantize ? quantize(v) : v;
  }
  volts[6] = chain.quantize ? quantize(vcc) : vcc;
}

}  // namespace geste::sim
