#include "core/sim/profiles.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace geste::sim {

namespace {
double clamp01(double tau) { return std::clamp(tau, 0.0, 1.0); }
}  // namespace

double minJerk(double tau) {
  const double t = clamp01(tau);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double minJerkRate(double tau) {
  const double t = clamp01(tau);
  const double u = t * (1.0 - t);
  return 30.0 * u * u;
}

double minJerkAccel(double tau) {
  const double t = clamp01(tau);
  return 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t);
}

double minJerkIntegral(double tau) {
  const double t = clamp01(tau);
  const double t2 = t * t;
  return t2 * t2 * (2.5 + t * (-3.0 + t));
}

void ScalarProfile::addStep(double t0_s, double duration_s, double delta) {
  assert(duration_s > 0.0);
  steps_.push_back({t0_s, duration_s, delta});
}

void ScalarProfile::addSine(double amplitude, double frequency_hz, double phase_rad) {
  sines_.push_back({amplitude, 2.0 * kPi * frequency_hz, phase_rad});
}

ScalarState ScalarProfile::at(double t_s) const {
  ScalarState s;
  s.value = initial_;
  for (const Step& step : steps_) {
    const double tau = (t_s - step.t0_s) / step.duration_s;
    if (tau <= 0.0) continue;
    if (tau >= 1.0) {
      s.value += step.delta;
      continue;
    }
    s.value += step.delta * minJerk(tau);
    s.rate += step.delta * minJerkRate(tau) / step.duration_s;
    s.accel += step.delta * minJerkAccel(tau) / (step.duration_s * step.duration_s);
  }
  for (const Sine& sine : sines_) {
    const double arg = sine.omega_radps * t_s + sine.phase_rad;
    s.value += sine.amplitude * std::sin(arg);
    s.rate += sine.amplitude * sine.omega_radps * std::cos(arg);
    s.accel -= sine.amplitude * sine.omega_radps * sine.omega_radps * std::sin(arg);
  }
  return s;
}

double ScalarProfile::finalValue() const {
  double v = initial_;
  for (const Step& step : steps_) v += step.delta;
  return v;
}

void TranslationPath::addMove(double t0_s, double duration_s, const Vec3& delta_m) {
  assert(duration_s > 0.0);
  moves_.push_back({t0_s, duration_s, delta_m});
}

void TranslationPath::addVelocityRamp(double t0_s, double duration_s, const Vec3& delta_mps) {
  assert(duration_s > 0.0);
  ramps_.push_back({t0_s, duration_s, delta_mps});
}

void TranslationPath::addOscillation(const Vec3& amplitude_m, double frequency_hz,
                                     double phase_rad) {
  oscillations_.push_back({amplitude_m, 2.0 * kPi * frequency_hz, phase_rad});
}

void TranslationPath::addAccelOscillation(const Vec3& acc_amplitude_mps2, double frequency_hz,
                                          double phase_rad) {
  const double omega = 2.0 * kPi * frequency_hz;
  oscillations_.push_back({-acc_amplitude_mps2 / (omega * omega), omega, phase_rad});
}

TranslationState TranslationPath::at(double t_s) const {
  TranslationState s;
  for (const Move& m : moves_) {
    const double tau = (t_s - m.t0_s) / m.duration_s;
    if (tau <= 0.0) continue;
    if (tau >= 1.0) {
      s.pos_m += m.delta_m;
      continue;
    }
    s.pos_m += m.delta_m * minJerk(tau);
    s.vel_mps += m.delta_m * (minJerkRate(tau) / m.duration_s);
    s.acc_mps2 += m.delta_m * (minJerkAccel(tau) / (m.duration_s * m.duration_s));
  }
  for (const Ramp& r : ramps_) {
    const double tau = (t_s - r.t0_s) / r.duration_s;
    if (tau <= 0.0) continue;
    if (tau >= 1.0) {
      // ∫ of the ramp up to its end is T/2 · Δv, then the new velocity is kept.
      s.pos_m += r.delta_mps * (0.5 * r.duration_s + (t_s - r.t0_s - r.duration_s));
      s.vel_mps += r.delta_mps;
      continue;
    }
    s.pos_m += r.delta_mps * (r.duration_s * minJerkIntegral(tau));
    s.vel_mps += r.delta_mps * minJerk(tau);
    s.acc_mps2 += r.delta_mps * (minJerkRate(tau) / r.duration_s);
  }
  for (const Oscillation& o : oscillations_) {
    const double arg = o.omega_radps * t_s + o.phase_rad;
    const double sn = std::sin(arg);
    const double cs = std::cos(arg);
    s.pos_m += o.amplitude_m * sn;
    s.vel_mps += o.amplitude_m * (o.omega_radps * cs);
    s.acc_mps2 -= o.amplitude_m * (o.omega_radps * o.omega_radps * sn);
  }
  return s;
}

}  // namespace geste::sim
