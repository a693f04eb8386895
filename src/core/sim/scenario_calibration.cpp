// calibration: a slow hand tumble whose gravity direction (in the sensor frame) sweeps the
// whole sphere along a spherical spiral, with random wander, brief pauses and tremor.
//
// The attitude is C = Rz(ψ) · Ry(−θ) · Rz(−φ) · tremor: without tremor the specific force in
// the sensor frame is g · (sin θ cos φ, sin θ sin φ, cos θ) — θ the angle of the sensor z axis
// from the vertical, φ its azimuth — and the field is the same construction applied to Ht,
// i.e. the gravity direction offset by the angle between Gt and Ht (26° in Paris) towards the
// local direction π − ψ + (azimuth of Ht).
//
// Full sphere: two passes, θ 0 → 180° then back to 0, each at a constant rate of the active
// clock while φ turns (arms equally spaced in θ), and ψ chosen so that the field's offset
// points along +θ on the way down and along −θ on the way back: together the two passes also
// bring the field over both poles. The turnaround falls on a move boundary, where the hand is
// at rest, so the angular velocity stays continuous. Rejected: a single cosine law for θ
// (rushes through the equator, where the sphere has most of its area: 18 % left unvisited),
// and a steadily turning ψ (the field's coverage then depends on a resonance between the ψ
// and φ rates: 80-95 % from one seed to the next).
// Hemisphere: one pass, θ 0 → θmax < 90°, the box never upside down.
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
  const bool two_passes = !c.hemisphere;

  // Moves between the pauses; with two passes the turnaround is the boundary after the first
  // half of the moves (a zero-length stop if there is no pause there), at w = active / 2.
  const std::size_t move_count =
      std::max<std::size_t>(static_cast<std::size_t>(pauses) + 1, two_passes ? 2 : 1);
  std::vector<double> moves;
  if (two_passes) {
    const std::size_t first = move_count / 2;
    moves = jitteredShares(rng, first, 0.5 * active);
    const std::vector<double> second = jitteredShares(rng, move_count - first, 0.5 * active);
    moves.insert(moves.end(), second.begin(), second.end());
  } else {
    moves = jitteredShares(rng, move_count, active);
  }

  ScalarProfile clock(0.0);  // w(t) [s of active time]
  addPhase(t, "still", 0.0, still);
  t.holds.push_back({0.0, still, Quat::Identity()});  // attitudes set below
  double cursor = still;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    clock.addStep(cursor, moves[i], moves[i]);
    addPhase(t, "tumble", cursor, cursor + moves[i]);
    cursor += moves[i];
    const double pause = static_cast<int>(i) < pauses ? c.pause_s : 0.0;
    if (i + 1 < moves.size() && pause > 0.0) {
      t.holds.push_back({cursor, cursor + pause, Quat::Identity()});
      addPhase(t, "pause", cursor, cursor + pause);
      cursor += pause;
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
  const double pass_w = two_passes ? 0.5 * active : active;
  // φ makes spiral_turns · θmax/π turns per pass: arm spacing 180° / spiral_turns per pass.
  const double phi_rate = 2.0 * kPi * c.spiral_turns * (theta_max / kPi) / pass_w;
  const double theta_rate = theta_max / pass_w;
  // ψ puts the field's offset along +θ, then (second pass) along −θ; a random ±15° on top.
  const double field_azimuth = std::atan2(field_ref.y(), field_ref.x());
  const double psi0 = field_azimuth + rng.uniform(-15.0, 15.0) * kRadPerDeg;
  ScalarProfile psi_flip(0.0);
  if (two_passes) {
    // Over the first move of the second pass, with the clock: d/dw of a step in w.
    psi_flip.addStep(pass_w, moves[move_count / 2], kPi);
  }
  const Wander wander_theta = makeWander(rng, wander_rad);
  const Wander wander_phi = makeWander(rng, wander_rad);
  const Wander wander_psi = makeWander(rng, wander_rad);

  auto base = [=](double time) {
    const ScalarState w = clock.at(time);
    const double first = std::min(w.value, pass_w);
    const double back = std::max(0.0, w.value - pass_w);
    const double dtheta_dw = w.value < pass_w ? theta_rate : -theta_rate;
    const auto [wt, dwt] = wander_theta.at(w.value);
    const auto [wp, dwp] = wander_phi.at(w.value);
    const auto [wy, dwy] = wander_psi.at(w.value);
    const ScalarState flip = psi_flip.at(w.value);  // evaluated in clock time
    const double theta = theta_rate * (first - back) + wt;
    const double dtheta = (dtheta_dw + dwt) * w.rate;
    const double phi = phi_rate * w.value + wp;
    const double dphi = (phi_rate + dwp) * w.rate;
    const double psi = psi0 + flip.value + wy;
    const double dpsi = (flip.rate + dwy) * w.rate;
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
