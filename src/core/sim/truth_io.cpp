#include "core/sim/truth_io.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/model/calibration_json.h"

namespace geste::sim {

using Json = nlohmann::ordered_json;  // keys in the documented order, not sorted

namespace {

// + 0.0 turns −0 (e.g. the reference field's y) into 0 in the text.
Json vec(const Vec3& v) { return Json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }
Json quat(const Quat& q) {
  return Json::array({q.w() + 0.0, q.x() + 0.0, q.y() + 0.0, q.z() + 0.0});
}

Json attitudeJson(const Quat& q) {
  const Vec3 e = eulerDegFromQuat(q);
  return Json{{"roll_deg", e.x() + 0.0}, {"pitch_deg", e.y() + 0.0}, {"yaw_deg", e.z() + 0.0},
              {"q_wxyz", quat(q)}};
}

// The true calibration in the geste-calibration layout, written by the model's own writer
// (calibration_json.h) so the file is exactly what `geste calibrate` would write.
Calibration trueCalibrationWithProvenance(const Truth& t) {
  Calibration c = trueCalibration(t.device, t.gravity_mps2);
  c.extra.emplace_back("source",
                       "\"geste simulate: the true calibration of the simulated device\"");
  c.extra.emplace_back("device_seed", std::to_string(t.device_seed));
  return c;
}

Json calibrationJson(const Truth& t) {
  return Json::parse(calibrationToJson(trueCalibrationWithProvenance(t)));
}

// Dip angle of a field as the medallion reports it (−B: the vertical component is +up for
// a field pointing down), or as a +B sensor does.
double inclinationDeg(const Vec3& field, FieldPolarity polarity) {
  const double up = polarity == FieldPolarity::kMinusB ? field.z() : -field.z();
  return std::atan2(up, std::hypot(field.x(), field.y())) * kDegPerRad;
}

Json parametersJson(const SimulatedSession& s) {
  const ScenarioOptions& o = s.options;
  auto poses = [](const std::vector<Pose>& list) {
    Json a = Json::array();
    for (const Pose& p : list) a.push_back(Json::array({p.roll_deg, p.pitch_deg, p.yaw_deg}));
    return a;
  };
  switch (o.scenario) {
    case Scenario::kCalibration: {
      const CalibrationScenario& c = o.calibration;
      return {{"duration_s", o.duration_s.value_or(c.duration_s)}, {"still_s", c.still_s},
              {"pauses", c.pauses}, {"pause_s", c.pause_s}, {"spiral_turns", c.spiral_turns},
{"wander_deg", c.wander_deg},
              {"hemisphere", c.hemisphere}, {"tremor_deg", c.tremor_deg},
              {"tremor_acc_mps2", c.tremor_acc_mps2}};
    }
    case Scenario::kStatic:
      return {{"poses_rpy_deg", poses(o.static_poses.poses)}, {"hold_s", o.static_poses.hold_s},
              {"transition_s", o.static_poses.transition_s},
              {"tremor_deg", o.static_poses.tremor_deg}};
    case Scenario::kDynamicX:
    case Scenario::kDynamicY:
    case Scenario::kDynamicZ: {
      const DynamicScenario& d = o.dynamic;
      return {{"still_s", d.still_s}, {"pushes", d.pushes}, {"push_min_m", d.push_min_m},
              {"push_max_m", d.push_max_m}, {"max_acc_mps2", d.max_acc_mps2},
              {"rest_min_s", d.rest_min_s}, {"rest_max_s", d.rest_max_s},
              {"turn_min_deg", d.turn_min_deg}, {"turn_max_deg", d.turn_max_deg},
              {"tilt_limit_deg", d.tilt_limit_deg}, {"elevation_max_deg", d.elevation_max_deg},
              {"end_rest_s", d.end_rest_s}};
    }
    case Scenario::kArchery:
    case Scenario::kArcheryBow: {
      const ArcheryScenario& a = o.archery;
      return {{"draw_jerks", a.draw_jerks}, {"draw_jerk_m", a.draw_jerk_m},
              {"draw_jerk_s", a.draw_jerk_s}, {"bow_clock_lead_s", a.bow_clock_lead_s},
              {"bow_release_peak_acc_mps2", a.bow_release_peak_acc_mps2},
              {"target_azimuth_deg", a.target_azimuth_deg}, {"draw_length_m", a.draw_length_m},
              {"draw_s", a.draw_s}, {"draw_end_speed_mps", a.draw_end_speed_mps},
              {"creep_s", a.creep_s}, {"anchor_s", a.anchor_s},
              {"release_peak_acc_mps2", a.release_peak_acc_mps2},
              {"release_shock_s", a.release_shock_s}, {"follow_through_m", a.follow_through_m},
              {"follow_through_s", a.follow_through_s}, {"tremor_acc_mps2", a.tremor_acc_mps2},
              {"tremor_deg", a.tremor_deg}};
    }
    case Scenario::kLifting: {
      const LiftingScenario& l = o.lifting;
      return {{"mass_kg", l.mass_kg}, {"reps", l.reps}, {"lift_m", l.lift_m}, {"up_s", l.up_s},
              {"down_s", l.down_s}, {"pause_s", l.pause_s}, {"still_s", l.still_s},
              {"velocity_loss_pct", l.velocity_loss_pct},
              {"bar_attitude_rpy_deg", Json::array({l.bar_attitude.roll_deg,
                                                    l.bar_attitude.pitch_deg,
                                                    l.bar_attitude.yaw_deg})}};
    }
    case Scenario::kDisturbed:
      return {{"poses_rpy_deg", poses(o.disturbed.poses)}, {"hold_s", o.disturbed.hold_s},
              {"move_s", o.disturbed.move_s}, {"peak_ratios", o.disturbed.peak_ratios},
              {"ramp_s", o.disturbed.ramp_s}};
    case Scenario::kHolds: {
      const HoldsScenario& h = o.holds;
      return {{"poses_rpy_deg", poses(h.poses)}, {"hold_s", h.hold_s}, {"move_s", h.move_s},
              {"tremor_deg", h.tremor_deg}, {"tremor_acc_mps2", h.tremor_acc_mps2}};
    }
    case Scenario::kCyclic: {
      const CyclicScenario& c = o.cyclic;
      return {{"start_marker_s", c.start_marker_s}, {"reaction_s", c.reaction_s},
              {"cycles", c.cycles}, {"first_period_s", c.first_period_s},
              {"last_period_s", c.last_period_s}, {"stroke_m", c.stroke_m},
              {"drive_fraction", c.drive_fraction}, {"end_rest_s", c.end_rest_s}};
    }
    case Scenario::kShaker:
      return {{"axis", std::string(1, "xyz"[o.shaker.axis])},
              {"frequency_hz", o.shaker.frequency_hz},
              {"amplitude_mps2", o.shaker.amplitude_mps2}};
  }
  return Json::object();
}

Json truthJson(const SimulatedSession& s) {
  const Truth& t = s.truth;
  const ChainOptions& c = t.chain;
  Json j;
  j["format"] = "geste-simulation-truth";
  j["version"] = 1;
  j["generator"] = std::string("geste ") + kVersion;
  j["scenario"] = std::string(scenarioName(t.scenario));
  j["seed"] = t.seed;
  j["device_seed"] = t.device_seed;
  j["rate_hz"] = t.rate_hz;
  j["internal_rate_hz"] = t.internal_rate_hz;
  j["samples"] = t.samples;
  j["duration_s"] = t.duration_s;
  j["gravity_mps2"] = t.gravity_mps2;
  j["inclination_deg"] = t.inclination_deg;
  j["polarity"] = t.polarity == FieldPolarity::kMinusB ? "-B" : "+B";
  j["field_reference_nwu"] = vec(t.field_reference_earth);
  Json chain;
  chain["vcc_nominal_V"] = c.vcc_nominal_V;
  chain["bandwidth_hz"] = c.bandwidth ? Json(c.bandwidth_hz) : Json(nullptr);
  chain["clip_to_supply"] = c.clip_to_supply;
  chain["noise"] = c.noise ? Json{{"accel_V", c.accel_noise_V}, {"field_V", c.field_noise_V},
                                  {"vcc_V", c.vcc_noise_V}}
                           : Json(nullptr);
  chain["quantization"] = c.quantize ? Json{{"range_V", c.adc_range_V}, {"bits", c.adc_bits},
                                            {"lsb_V", c.lsbV()}}
                                     : Json(nullptr);
  j["chain"] = chain;
  j["calibration"] = calibrationJson(t);
  Json device;
  device["full_model"] = t.device.full_model;
  device["misalignment_deg"] = t.device.misalignment_deg;
  device["cross_axis"] = t.device.cross_axis;
  device["accelerometer_nominal"] = {{"O", vec(t.device.accelerometer.nominal.O)},
                                     {"S", vec(t.device.accelerometer.nominal.S)}};
  device["magnetometer_nominal"] = {{"O", vec(t.device.magnetometer.nominal.O)},
                                    {"S", vec(t.device.magnetometer.nominal.S)}};
  j["device"] = device;
  Json phases = Json::array();
  for (std::size_t i = 0; i < t.phases.size(); ++i) {
    phases.push_back({{"id", i}, {"label", t.phases[i].label}, {"start_s", t.phases[i].start_s},
                      {"end_s", t.phases[i].end_s}});
  }
  j["phases"] = phases;
  Json holds = Json::array();
  for (const HoldTruth& h : t.holds) {
    Json e{{"start_s", h.start_s}, {"end_s", h.end_s}};
    e.update(attitudeJson(h.q_sensor_to_earth));
    holds.push_back(e);
  }
  j["holds"] = holds;
  Json windows = Json::array();
  for (const DisturbanceWindow& w : t.disturbances) {
    const Vec3 peak = t.field_reference_earth + w.delta_earth;
    windows.push_back({{"start_s", w.start_s}, {"end_s", w.end_s}, {"ramp_s", w.ramp_s},
                       {"peak_ratio", w.peak_ratio}, {"delta_nwu", vec(w.delta_earth)},
                       {"peak_field_norm", peak.norm()},
                       {"peak_inclination_deg", inclinationDeg(peak, t.polarity)}});
  }
  j["disturbances"] = windows;
  j["free_axis"] = t.free_axis ? Json(std::string(1, "xyz"[*t.free_axis])) : Json(nullptr);
  j["initial_attitude"] = t.initial_attitude ? attitudeJson(*t.initial_attitude) : Json(nullptr);
  j["mass_kg"] = t.mass_kg ? Json(*t.mass_kg) : Json(nullptr);
  Json reps = Json::array();
  for (const RepTruth& r : t.reps) {
    reps.push_back({{"up_start_s", r.up_start_s}, {"up_end_s", r.up_end_s},
                    {"down_start_s", r.down_start_s}, {"down_end_s", r.down_end_s},
                    {"peak_up_velocity_mps", r.peak_up_velocity_mps},
                    {"mean_concentric_power_W", r.mean_concentric_power_W}});
  }
  j["reps"] = reps;
  Json shots = Json::array();
  for (const ShotTruth& shot : t.shots) {
    shots.push_back({{"raise_start_s", shot.raise_start_s},
                     {"draw_start_s", shot.draw_start_s},
                     {"pull_end_s", shot.pull_end_s},
                     {"anchor_s", shot.anchor_s},
                     {"release_s", shot.release_s},
                     {"follow_through_end_s", shot.follow_through_end_s},
                     {"smooth_draw", shot.smooth_draw},
                     {"draw_jerks", shot.draw_jerks},
                     {"last_jerk_end_s", shot.last_jerk_end_s}});
  }
  j["shots"] = shots;
  j["clock_lead_s"] = t.clock_lead_s ? Json(*t.clock_lead_s) : Json(nullptr);
  if (t.cyclic) {
    Json cycles = Json::array();
    for (const CycleTruth& cycle : t.cyclic->cycles) {
      cycles.push_back({{"start_s", cycle.start_s}, {"duration_s", cycle.duration_s}});
    }
    j["cyclic"] = {{"start_marker_s", t.cyclic->start_marker_s},
                   {"movement_onset_s", t.cyclic->movement_onset_s},
                   {"reaction_time_s", t.cyclic->reaction_time_s},
                   {"cycles", cycles}};
  } else {
    j["cyclic"] = nullptr;
  }
  j["parameters"] = parametersJson(s);
  return j;
}

Status writeText(const std::string& path, const std::string& text) {
  auto file = io::AtomicFile::create(path);
  if (!file) return file.error();
  if (Status st = (*file)->write(text); !st) return st;
  return (*file)->commit();
}

// Shortest text that reads back as the same double (std::to_chars, locale-free); −0 as 0.
void appendDouble(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  out.append(buf, r.ptr);
}

// RFC 4180 quoting, for the phase label (the only free text in the file).
void appendCsvText(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out += '"';
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

}  // namespace

std::string truthJsonText(const SimulatedSession& simulated) {
  return truthJson(simulated).dump(2) + "\n";
}

Status writeTruthJson(const std::string& path, const SimulatedSession& simulated) {
  return writeText(path, truthJsonText(simulated));
}

std::string truthCsvHeader() {
  return "time_s,roll_deg,pitch_deg,yaw_deg,qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,"
         "ax_mps2,ay_mps2,az_mps2,vx_mps,vy_mps,vz_mps,px_m,py_m,pz_m,"
         "fx_sensor_mps2,fy_sensor_mps2,fz_sensor_mps2,hx_sensor,hy_sensor,hz_sensor,"
         "disturbed,dhx_nwu,dhy_nwu,dhz_nwu,phase_id,phase";
}

Status writeTruthCsv(const std::string& path, const SimulatedSession& simulated) {
  const Truth& t = simulated.truth;
  if (t.series.size() != t.samples) {
    return Error::processing("the per-sample truth was not recorded (record_truth_samples)");
  }
  auto file = io::AtomicFile::create(path);
  if (!file) return file.error();
  io::AtomicFile& out = **file;
  std::string buf = truthCsvHeader() + "\n";
  for (const TruthSample& s : t.series) {
    appendDouble(buf, s.time_s);
    auto add3 = [&](const Vec3& v) {
      for (int k = 0; k < 3; ++k) {
        buf += ',';
        appendDouble(buf, v[k]);
      }
    };
    add3(s.euler_deg);
    for (double x : {s.q_sensor_to_earth.w(), s.q_sensor_to_earth.x(), s.q_sensor_to_earth.y(),
                     s.q_sensor_to_earth.z()}) {
      buf += ',';
      appendDouble(buf, x);
    }
    add3(s.omega_sensor_radps);
    add3(s.acc_earth_mps2);
    add3(s.vel_earth_mps);
    add3(s.pos_earth_m);
    add3(s.specific_force_sensor_mps2);
    add3(s.field_sensor);
    buf += s.disturbed ? ",1" : ",0";
    add3(s.disturbance_earth);
    buf += ',' + std::to_string(s.phase_id) + ',';
    if (s.phase_id >= 0) appendCsvText(buf, t.phases[static_cast<std::size_t>(s.phase_id)].label);
    buf += '\n';
    if (buf.size() > (1u << 16)) {
      if (Status st = out.write(buf); !st) return st;
      buf.clear();
    }
  }
  if (Status st = out.write(buf); !st) return st;
  return out.commit();
}

std::string trueCalibrationJsonText(const Truth& truth) {
  return calibrationToJson(trueCalibrationWithProvenance(truth));
}

Status writeTrueCalibration(const std::string& path, const Truth& truth) {
  return writeCalibrationFile(path, trueCalibrationWithProvenance(truth));
}

}  // namespace geste::sim
