// calibration: a slow hand tumble whose gravity direction (in the sensor frame) sweeps the
// whole sphere along a spherical spiral, with random wander, brief pauses and tremor.
//
// The attitude is C = Rz(ψ) · Ry(−θ) · Rz(−φ) · tremor: without tremor the specific force in
// the sensor frame is g · (sin θ cos φ, sin θ sin φ, cos θ) — θ the angle of the sensor z axis
// from the vertical, φ its azimuth — and the field is the same construction applied to Ht:
// the gravity direction offset by the angle between Gt and Ht (26° in Paris) towards the
// local direction α = (azimuth of Ht) − ψ (α = 0 along +θ, α = π back towards θ = 0).
//
// The spiral is the equal-area one (cos θ falls linearly with the spiral parameter x while φ
// turns at a constant rate), so its arms are evenly spread over the sphere's area, 2/turns
// apart in cos θ; near both poles the linear law is blended into a parabola over a fraction
// kPoleBlend of x, so θ' stays finite. ψ makes half a turn at a steady rate, passing α = π
// (the field's offset pointing over the north pole) just when θ equals the field's angle from
// the vertical, and α = 0 (over the south pole) when θ is its supplement, so the field's
// direction crosses both of the sensor's z poles as well (buildCalibrationTumble).
// Rejected: θ linear in x (arms equally spaced in θ, but the box spins about its own z near
// the poles at the full φ rate: 240°/s peaks), a cosine law for θ (rushes through the
// equator, 18 % of the sphere unvisited), a steadily turning ψ (the field's coverage then
// hangs on a resonance between the ψ and φ rates: 80-95 % from one seed to the next).
// Hemisphere: the same spiral down to θmax < 90°, with as many turns as keep the spacing.
// The angles follow an "active clock" w(t) that stops during the pauses, so the hand really
// stops (the tremor goes on).

#include <algorithm>
#include <cmath>

#include "core/model/sensor_profile.h"
#include "core/sim/scenario_builders.h"

namespace geste::sim {

namespace {

struct Wander {
  double amplitude[3] = {0, 0, 0};
  double omega[3] = {0, 0, 0};
  double phase[3] = {0, 0, 0};
  // value and d/dw
  std::pair<double, double> at(double w) const {
    double v = 0.0, d = 0.0;
    for (int k = 0; k < 3; ++k) {
      v += amplitude[k] * std::sin(omega[k] * w + phase[k]);
      d += amplitude[k] * omega[k] * std::cos(omega[k] * w + phase[k]);
    }
    return {v, d};
  }
};

Wander makeWander(Rng& rng, double amplitude_rad) {
  Wander w;
  double weights[3];
  double sum = 0.0;
  for (double& x : weights) sum += (x = rng.uniform(0.2, 1.0));
  for (int k = 0; k < 3; ++k) {
    w.amplitude[k] = amplitude_rad * weights[k] / sum;
    w.omega[k] = 2.0 * kPi * rng.uniform(0.03, 0.15);
    w.phase[k] = rng.uniform(0.0, 2.0 * kPi);
  }
  return w;
}

// `count` lengths, equal shares jittered by ±15 %, adding up to `total`.
std::vector<double> jitteredShares(Rng& rng, std::size_t count, double total) {
  std::vector<double> out(count);
  double sum = 0.0;
  for (double& m : out) sum += (m = rng.uniform(0.85, 1.15));
  for (double& m : out) m *= total / sum;
  return out;
}

// Fraction of the spiral parameter over which each pole's linear law is blended.
constexpr double kPoleBlend = 0.03;

struct PolarState {
  double theta_rad;
  double dtheta_dx;
};

// θ(x) of the equal-area spiral: 1 − cos θ = depth · g(x), with g linear in the middle and
// parabolic over kPoleBlend at each end (C¹). 1 − g and g are formed without cancellation,
// so θ and θ' stay exact next to the poles.
PolarState spiralPolar(double x, double depth) {
  constexpr double e = kPoleBlend;
  const double scale = 1.0 / (1.0 - e);
  x = std::clamp(x, 0.0, 1.0);
  double g, one_minus_g, dg;
  if (x < e) {
    g = scale * x * x / (2.0 * e);
    one_minus_g = 1.0 - g;
    dg = scale * x / e;
  } else if (x > 1.0 - e) {
    const double r = 1.0 - x;
    one_minus_g = scale * r * r / (2.0 * e);
    g = 1.0 - one_minus_g;
    dg = scale * r / e;
  } else {
    g = scale * (x - 0.5 * e);
    one_minus_g = 1.0 - g;
    dg = scale;
  }
  const double one_minus_cos = depth * g;                      // 1 − cos θ
  const double one_plus_cos = 2.0 - depth + depth * one_minus_g;  // 1 + cos θ
  PolarState p;
  // tan(θ/2) = √((1 − cos θ) / (1 + cos θ)): exact at both poles, where asin or acos of a
  // number near 1 would lose half the digits.
  p.theta_rad = 2.0 * std::atan2(std::sqrt(one_minus_cos), std::sqrt(one_plus_cos));
  const double sin_theta = std::sqrt(one_minus_cos * one_plus_cos);
  // θ' = depth · g' / sin θ; at the very poles (x = 0, or x = 1 on the sphere) its limit.
  if (sin_theta > 0.0) {
    p.dtheta_dx = depth * dg / sin_theta;
  } else {
    p.dtheta_dx = std::sqrt(depth * scale / e);  // the same limit at both poles
  }
  return p;
}

// The inverse of spiralPolar: the spiral parameter x at which θ(x) = θ (wander aside).
double spiralParameterAt(double theta_rad, double depth) {
  constexpr double e = kPoleBlend;
  const double scale = 1.0 / (1.0 - e);
  const double g = std::clamp((1.0 - std::cos(theta_rad)) / depth, 0.0, 1.0);
  const double g_pole = scale * e / 2.0;  // g where each parabola meets the line
  if (g < g_pole) return std::sqrt(2.0 * e * g / scale);
  if (g > 1.0 - g_pole) return 1.0 - std::sqrt(2.0 * e * (1.0 - g) / scale);
  return g / scale + 0.5 * e;
}

}  // namespace

Trajectory buildCalibrationTumble(const ScenarioOptions& options, Rng& rng) {
  const CalibrationScenario& c = options.calibration;
  const Vec3 field_ref = SensorProfile::medallion().referenceFieldNWU(options.inclination_deg);
  Trajectory t;
  const double total = options.duration_s.value_or(c.duration_s);
  const double still = std::min(c.still_s, 0.2 * total);
  int pauses = c.pauses;
  auto activeFor = [&](int n) { return total - 2.0 * still - n * c.pause_s; };
  // Pauses give way when the session is short: the tumble itself keeps ≥ 40 % of the time.
  while (pauses > 0 && activeFor(pauses) < 0.4 * total) --pauses;
  const double active = activeFor(pauses);
  const std::vector<double> moves =
      jitteredShares(rng, static_cast<std::size_t>(pauses) + 1, active);

  ScalarProfile clock(0.0);  // w(t) [s of active time]
  addPhase(t, "still", 0.0, still);
  t.holds.push_back({0.0, still, Quat::Identity()});  // attitudes set below
  double cursor = still;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    clock.addStep(cursor, moves[i], moves[i]);
    addPhase(t, "tumble", cursor, cursor + moves[i]);
    cursor += moves[i];
    if (i + 1 < moves.size()) {
      t.holds.push_back({cursor, cursor + c.pause_s, Quat::Identity()});
      addPhase(t, "pause", cursor, cursor + c.pause_s);
      cursor += c.pause_s;
    }
  }
  addPhase(t, "still", cursor, std::max(total, cursor));
  t.holds.push_back({cursor, std::max(total, cursor), Quat::Identity()});
  t.natural_duration_s = std::max(total, cursor);

  const double wander_rad = c.wander_deg * kRadPerDeg;
  const double tremor_rad = c.tremor_deg * kRadPerDeg;
  // Hemisphere: θ + wander + tremor stays below 90° with a 2° margin.
  const double theta_max =
      c.hemisphere ? std::max(0.0, kPi / 2 - wander_rad - 2.0 * tremor_rad - 2.0 * kRadPerDeg)
                   : kPi;
  // 1 − cos θ runs from 0 to depth: 2 for the sphere, 1 − cos θmax for the hemisphere.
  const double depth = 1.0 - std::cos(theta_max);
  const double turns = c.spiral_turns * depth / 2.0;
  const double phi_rate = 2.0 * kPi * turns / active;  // d φ / d w
  const double field_azimuth = std::atan2(field_ref.y(), field_ref.x());
  // The field lies along +z_sensor when θ = θ₊ (the angle of Ht from the vertical) and
  // ψ = azimuth(Ht) − π, along −z_sensor when θ = π − θ₊ and ψ = azimuth(Ht): ψ turns its
  // half turn at a steady rate through both of these, at the spiral parameters x₊, x₋ where
  // θ passes θ₊ and π − θ₊, so the field's direction crosses both of the sensor's z poles.
  // Rejected: ψ linear from x = 0 to 1 with a random ±15° start — the field then misses
  // ±z_sensor by about sin 26° × the heading error there (up to 12°, which was the extremum
  // method's floor on the magnetometer: S off by 1.2 %).
  // The hemisphere keeps a fixed random heading (it never reaches θ = π − θ₊ anyway).
  const double heading_jitter = rng.uniform(-15.0, 15.0) * kRadPerDeg;
  const double theta_plus = std::acos(std::clamp(field_ref.normalized().z(), -1.0, 1.0));
  const double x_plus = spiralParameterAt(theta_plus, depth);
  const double x_minus = spiralParameterAt(kPi - theta_plus, depth);
  double psi0, psi_rate;  // ψ = psi0 + psi_rate · w
  if (c.hemisphere || std::abs(x_minus - x_plus) < 1e-3) {
    psi0 = field_azimuth - kPi + heading_jitter;
    psi_rate = 0.0;
  } else {
    psi_rate = kPi / ((x_minus - x_plus) * active);
    psi0 = field_azimuth - kPi - psi_rate * x_plus * active;
  }
  const Wander wander_theta = makeWander(rng, wander_rad);
  const Wander wander_phi = makeWander(rng, wander_rad);
  const Wander wander_psi = makeWander(rng, wander_rad);

  auto base = [=](double time) {
    const ScalarState w = clock.at(time);
    const PolarState polar = spiralPolar(w.value / active, depth);
    const auto [wt, dwt] = wander_theta.at(w.value);
    const auto [wp, dwp] = wander_phi.at(w.value);
    const auto [wy, dwy] = wander_psi.at(w.value);
    const double theta = polar.theta_rad + wt;
    const double dtheta = (polar.dtheta_dx / active + dwt) * w.rate;
    const double phi = phi_rate * w.value + wp;
    const double dphi = (phi_rate + dwp) * w.rate;
    const double psi = psi0 + psi_rate * w.value + wy;
    const double dpsi = (psi_rate + dwy) * w.rate;
    return evaluateAxisChain(std::vector<AxisAngleRate>{
        {Vec3::UnitZ(), psi, dpsi}, {Vec3::UnitY(), -theta, -dtheta}, {Vec3::UnitZ(), -phi, -dphi}});
  };
  // The stills and pauses are still only up to the tremor; they are listed as holds (for
  // static-period detection) with the attitude the hand stops at.
  for (HoldTruth& h : t.holds) h.q_sensor_to_earth = base(h.start_s).q_sensor_to_earth;
  t.orientation = withTremor(base, makeAngularTremor(rng, c.tremor_deg, 8.0, 12.0));
  addTranslationalTremor(t.translation, rng, c.tremor_acc_mps2, 8.0, 12.0);
  return t;
}

}  // namespace geste::sim
