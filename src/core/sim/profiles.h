#pragma once
// Smooth motion primitives with closed-form derivatives, so that the simulator's truth is
// exact: velocity is the exact integral of acceleration and position that of velocity (to
// rounding), whatever rate a test samples them at. Numerically integrating or differentiating
// a sampled path was rejected: it would bake the simulator's own discretisation error into the
// "truth" that the integration and attitude code are tested against.
//
// The building block is the minimum-jerk profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1]
// (Flash & Hogan's model of a hand reaching movement): s, s' and s'' are 0 at both ends
// except s(1) = 1, so pieces join with continuous position, velocity and acceleration.

#include <vector>

#include "core/common/math_types.h"

namespace geste::sim {

// Minimum-jerk profile and its derivatives in τ; τ is clamped to [0, 1].
double minJerk(double tau);
double minJerkRate(double tau);    // ds/dτ
double minJerkAccel(double tau);   // d²s/dτ²
double minJerkIntegral(double tau);  // ∫0^τ s, = 1/2 at τ = 1
// Peak of |d²s/dτ²| (at τ = (3 ∓ √3)/6): a move of length D over T peaks at this · D / T².
inline constexpr double kMinJerkPeakAccel = 5.773502691896258;  // 10 / √3

// A scalar function of time with its first two derivatives.
struct ScalarState {
  double value = 0.0;
  double rate = 0.0;    // per second
  double accel = 0.0;   // per second²
};

// Sum of a constant, minimum-jerk steps and sinusoids.
class ScalarProfile {
 public:
  explicit ScalarProfile(double initial = 0.0) : initial_(initial) {}
  // Changes the value by `delta` between t0_s and t0_s + duration_s (minimum jerk).
  void addStep(double t0_s, double duration_s, double delta);
  // Adds amplitude · sin(2π f t + phase).
  void addSine(double amplitude, double frequency_hz, double phase_rad);
  ScalarState at(double t_s) const;
  // Value once every step is over and ignoring the sines.
  double finalValue() const;

 private:
  struct Step { double t0_s, duration_s, delta; };
  struct Sine { double amplitude, omega_radps, phase_rad; };
  double initial_;
  std::vector<Step> steps_;
  std::vector<Sine> sines_;
};

// Earth-frame position, velocity and acceleration of the sensor's origin.
struct TranslationState {
  Vec3 pos_m = Vec3::Zero();
  Vec3 vel_mps = Vec3::Zero();
  Vec3 acc_mps2 = Vec3::Zero();
};

// A sum of translation components, each with closed-form p, v, a.
class TranslationPath {
 public:
  // Displacement `delta_m` between t0_s and t0_s + duration_s, at rest at both ends.
  void addMove(double t0_s, double duration_s, const Vec3& delta_m);
  // Velocity change `delta_mps` over [t0_s, t0_s + duration_s] (minimum-jerk shape), then
  // constant: the body keeps drifting at the new velocity until another ramp changes it.
  void addVelocityRamp(double t0_s, double duration_s, const Vec3& delta_mps);
  // p = amplitude_m · sin(2π f t + phase) (per axis, same frequency and phase).
  void addOscillation(const Vec3& amplitude_m, double frequency_hz, double phase_rad);
  // Like addOscillation with an acceleration amplitude: p = −(a/ω²) sin(ωt + φ), a(t) = a sin.
  void addAccelOscillation(const Vec3& acc_amplitude_mps2, double frequency_hz,
                           double phase_rad);
  TranslationState at(double t_s) const;

 private:
  struct Move { double t0_s, duration_s; Vec3 delta_m; };
  struct Ramp { double t0_s, duration_s; Vec3 delta_mps; };
  struct Oscillation { Vec3 amplitude_m; double omega_radps, phase_rad; };
  std::vector<Move> moves_;
  std::vector<Ramp> ramps_;
  std::vector<Oscillation> oscillations_;
};

}  // namespace geste::sim
