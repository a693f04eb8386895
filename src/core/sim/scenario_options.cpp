#include "core/sim/scenario_options.h"
#include "core/common/validity.h"

#include <cmath>

namespace geste::sim {

const std::vector<std::string_view>& scenarioNames() {
  static const std::vector<std::string_view> names = {
      "calibration", "static", "dynamic-x", "dynamic-y", "dynamic-z",
      "archery",     "lifting", "disturbed", "shaker",    "archery-bow",
      "holds",       "cyclic"};
  return names;
}

std::string_view scenarioName(Scenario scenario) {
  return scenarioNames()[static_cast<std::size_t>(scenario)];
}

std::optional<Scenario> scenarioFromName(std::string_view name) {
  const auto& names = scenarioNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Scenario>(i);
  }
  return std::nullopt;
}

double ChainOptions::lsbV() const { return 2.0 * adc_range_V / std::ldexp(1.0, adc_bits); }

namespace {

bool posesValid(const std::vector<Pose>& poses, const char* what, std::string* why) {
  if (poses.empty()) return fail(why, std::string(what) + ": at least one pose is needed");
  for (const Pose& p : poses) {
    if (!std::isfinite(p.roll_deg) || !std::isfinite(p.pitch_deg) || !std::isfinite(p.yaw_deg)) {
      return fail(why, std::string(what) + ": pose angles must be finite");
    }
  }
  return true;
}

}  // namespace

bool ChainOptions::isValid(std::string* why) const {
  if (!isPositiveFinite(vcc_nominal_V)) return fail(why, "vcc must be positive");
  if (!isPositiveFinite(bandwidth_hz)) return fail(why, "bandwidth must be positive");
  if (!isPositiveFinite(internal_min_rate_hz)) return fail(why, "internal rate must be positive");
  if (!isNonNegativeFinite(accel_noise_V) || !isNonNegativeFinite(field_noise_V) || !isNonNegativeFinite(vcc_noise_V)) {
    return fail(why, "noise sigmas must be finite and non-negative");
  }
  if (!isPositiveFinite(adc_range_V)) return fail(why, "ADC range must be positive");
  if (adc_bits < 2 || adc_bits > 32) return fail(why, "ADC bits must be in [2, 32]");
  return true;
}

bool ScenarioOptions::isValid(std::string* why) const {
  if (!isPositiveFinite(rate_hz) || rate_hz > 1e6) return fail(why, "rate must be in (0, 1e6] Hz");
  if (duration_s && !isPositiveFinite(*duration_s)) return fail(why, "duration must be positive");
  if (duration_s && *duration_s * rate_hz > kMaxOutputSamples) {
    return fail(why, "duration x rate exceeds 50 million samples");
  }
  if (!isPositiveFinite(gravity_mps2)) return fail(why, "gravity must be positive");
  if (!std::isfinite(inclination_deg) || std::abs(inclination_deg) > 90.0) {
    return fail(why, "inclination must be in [-90, 90] degrees");
  }
  if (!chain.isValid(why) || !device.isValid(why)) return false;
  if (chain.bandwidth) {
    const double internal = rate_hz * std::ceil(chain.internal_min_rate_hz / rate_hz);
    if (chain.bandwidth_hz >= 0.45 * internal) {
      return fail(why, "bandwidth must be below 0.45 x the internal rate");
    }
  }
  const CalibrationScenario& c = calibration;
  if (!isPositiveFinite(c.duration_s) || !isNonNegativeFinite(c.still_s) || c.pauses < 0 ||
      !isNonNegativeFinite(c.pause_s) || !(c.spiral_turns >= 0.0 && c.spiral_turns <= 100.0) ||
      !isNonNegativeFinite(c.wander_deg) || c.wander_deg > 30.0 || !isNonNegativeFinite(c.tremor_deg) ||
      !isNonNegativeFinite(c.tremor_acc_mps2)) {
    return fail(why, "calibration scenario: invalid parameter (durations >= 0, wander <= 30 deg)");
  }
  if (!posesValid(static_poses.poses, "static scenario", why)) return false;
  if (!isPositiveFinite(static_poses.hold_s) || !isPositiveFinite(static_poses.transition_s) ||
      !isNonNegativeFinite(static_poses.tremor_deg)) {
    return fail(why, "static scenario: hold and transition must be positive");
  }
  const DynamicScenario& d = dynamic;
  if (!isNonNegativeFinite(d.still_s) || d.pushes < 0 || !isPositiveFinite(d.push_min_m) ||
      d.push_max_m < d.push_min_m || !isPositiveFinite(d.max_acc_mps2) || !isNonNegativeFinite(d.rest_min_s) ||
      d.rest_max_s < d.rest_min_s || !isNonNegativeFinite(d.turn_min_deg) ||
      d.turn_max_deg < d.turn_min_deg || !isPositiveFinite(d.tilt_limit_deg) ||
      !isNonNegativeFinite(d.elevation_max_deg) || d.elevation_max_deg > 90.0 ||
      !isNonNegativeFinite(d.end_rest_s)) {
    return fail(why, "dynamic scenario: invalid parameter (ranges must be ordered)");
  }
  const ArcheryScenario& a = archery;
  for (double x : {a.rest_s, a.raise_s, a.set_s, a.draw_length_m, a.draw_s, a.creep_s,
                   a.anchor_s, a.release_peak_acc_mps2, a.release_shock_s, a.follow_through_s,
                   a.end_rest_s}) {
    if (!isPositiveFinite(x)) return fail(why, "archery scenario: durations and lengths must be positive");
  }
  if (a.draw_jerks < 0 || a.draw_jerks > 20 || !isPositiveFinite(a.draw_jerk_s) ||
      !isNonNegativeFinite(a.draw_jerk_m) || a.draw_jerks * a.draw_jerk_s > a.creep_s) {
    return fail(why, "archery scenario: 0-20 draw jerks that fit in the creep");
  }
  if (!isNonNegativeFinite(a.bow_clock_lead_s) || a.bow_clock_lead_s > 60.0 ||
      !isNonNegativeFinite(a.bow_release_peak_acc_mps2) || !isNonNegativeFinite(a.bow_tremor_acc_mps2) ||
      !isNonNegativeFinite(a.bow_tremor_deg)) {
    return fail(why, "archery scenario: invalid bow parameter (clock lead 0..60 s)");
  }
  if (!isNonNegativeFinite(a.draw_end_speed_mps) || !isNonNegativeFinite(a.follow_through_m) ||
      !isNonNegativeFinite(a.tremor_acc_mps2) || !isNonNegativeFinite(a.tremor_deg) ||
      !std::isfinite(a.target_azimuth_deg)) {
    return fail(why, "archery scenario: invalid parameter");
  }
  const LiftingScenario& l = lifting;
  if (!isPositiveFinite(l.mass_kg) || l.reps < 1 || !isPositiveFinite(l.lift_m) || !isPositiveFinite(l.up_s) ||
      !isPositiveFinite(l.down_s) || !isNonNegativeFinite(l.pause_s) || !isNonNegativeFinite(l.still_s) ||
      !isNonNegativeFinite(l.velocity_loss_pct) || !(l.velocity_loss_pct < 90.0)) {
    return fail(why, "lifting scenario: mass, reps, lift and phases must be positive, velocity loss in [0, 90) %");
  }
  if (!posesValid(disturbed.poses, "disturbed scenario", why)) return false;
  if (!isPositiveFinite(disturbed.hold_s) || !isPositiveFinite(disturbed.move_s) ||
      !isNonNegativeFinite(disturbed.ramp_s)) {
    return fail(why, "disturbed scenario: hold and move must be positive");
  }
  if (disturbed.poses.size() < disturbedHoldsNeeded(disturbed.peak_ratios.size())) {
    return fail(why, "disturbed scenario: " + std::to_string(disturbed.peak_ratios.size()) +
                         " windows need " +
                         std::to_string(disturbedHoldsNeeded(disturbed.peak_ratios.size())) +
                         " poses");
  }
  for (double r : disturbed.peak_ratios) {
    if (!std::isfinite(r) || r < 1.0 || r > 10.0) {
      return fail(why, "disturbance ratios must be in [1, 10]");
    }
  }
  if (shaker.axis < 0 || shaker.axis > 2 || !isPositiveFinite(shaker.frequency_hz) ||
      !isNonNegativeFinite(shaker.amplitude_mps2) || !isPositiveFinite(shaker.duration_s)) {
    return fail(why, "shaker scenario: axis 0..2, positive frequency and duration");
  }
  if (!posesValid(holds.poses, "holds scenario", why)) return false;
  if (holds.hold_s.size() != holds.poses.size() || !isPositiveFinite(holds.move_s) ||
      !isNonNegativeFinite(holds.tremor_deg) || !isNonNegativeFinite(holds.tremor_acc_mps2)) {
    return fail(why, "holds scenario: one hold time per pose, a positive move time");
  }
  for (double h : holds.hold_s) {
    if (!isPositiveFinite(h)) return fail(why, "holds scenario: hold times must be positive");
  }
  const CyclicScenario& cy = cyclic;
  if (!isNonNegativeFinite(cy.start_marker_s) || !isNonNegativeFinite(cy.reaction_s) || cy.cycles < 1 ||
      cy.cycles > 10000 || !isPositiveFinite(cy.first_period_s) || !isPositiveFinite(cy.last_period_s) ||
      !isPositiveFinite(cy.stroke_m) || !(cy.drive_fraction > 0.1 && cy.drive_fraction < 0.9) ||
      !isNonNegativeFinite(cy.end_rest_s)) {
    return fail(why, "cyclic scenario: positive periods and stroke, 1..10000 cycles, a drive "
                     "fraction in (0.1, 0.9)");
  }
  for (const ExtraDisturbance& e : extra_disturbances) {
    if (!isNonNegativeFinite(e.start_s) || !(e.end_s > e.start_s) || !std::isfinite(e.end_s) ||
        !std::isfinite(e.peak_ratio) || e.peak_ratio < 1.0 || e.peak_ratio > 10.0 ||
        !isNonNegativeFinite(e.ramp_s)) {
      return fail(why, "disturbance window: need 0 <= start < end and a ratio in [1, 10]");
    }
  }
  return true;
}

}  // namespace geste::sim
