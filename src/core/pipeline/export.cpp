#include "core/pipeline/export.h"

#include <cstdio>

#include "core/common/version.h"
#include "core/pipeline/series_ops.h"
#include "core/pipeline/steps.h"

namespace geste::pipeline {
namespace {

using detail::number;

// The most columns a table converts and owns: three flags and the reliability's two.
constexpr std::size_t kOwnedColumns = 5;

Error missing(std::string_view what) {
  return Error::usage("the result has no " + std::string(what) +
                      " (the run did not compute it: see ResultContents)");
}

// Appends a view of `values`; false when the curve was not computed.
bool view(std::vector<io::CsvColumn>& columns, const char* name,
          const std::vector<double>& values) {
  if (values.empty()) return false;
  columns.push_back({name, values});
  return true;
}

// The calibrated accelerometer and field columns, in the contract's order; false when the
// result holds no calibrated readings.
bool calibratedColumns(std::vector<io::CsvColumn>& c, const ProcessingResult& r) {
  if (!view(c, "acc_x_mps2", r.acc_x_mps2)) return false;
  view(c, "acc_y_mps2", r.acc_y_mps2);
  view(c, "acc_z_mps2", r.acc_z_mps2);
  view(c, "acc_norm_mps2", r.acc_norm_mps2);
  view(c, "field_x", r.field_x);
  view(c, "field_y", r.field_y);
  view(c, "field_z", r.field_z);
  view(c, "field_norm", r.field_norm);
  return true;
}

// What the static mode's low-pass filtered: " (angles)" when every sample was filtered (one
// pass over a session without unreliable samples), else how it went around them or across.
std::string lowpassScope(const ProcessingOptions& o, const ProcessingResult& r) {
  const ProcessingSummary& s = r.summary;
  if (o.filter.across_unreliable) {
    return s.unreliable > 0 ? " (angles, across " + std::to_string(s.unreliable) +
                                  " unreliable samples)"
                            : " (angles)";
  }
  if (s.unfiltered == 0) return " (angles)";
  std::string text = " (angles: " + std::to_string(s.lowpass_stretches) +
                     " reliable stretches filtered apart; " + std::to_string(s.unfiltered) +
                     " samples unfiltered: " + std::to_string(s.unreliable) +
                     " moving or without an attitude";
  if (s.short_stretches > 0) {
    text += ", " + std::to_string(s.unfiltered - s.unreliable) + " in " +
            std::to_string(s.short_stretches) + " stretches too short for the filter";
  }
  return text + ")";
}

}  // namespace

std::vector<std::string> ExportTable::names() const {
  std::vector<std::string> out{"time_s"};
  for (const io::CsvColumn& c : columns_) out.push_back(c.name);
  return out;
}

// Fusion mode (`geste orientation`): time_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg, then what
// was asked. (A friend of ExportTable, declared there.)
Result<ExportTable> exportFusion(const ProcessingResult& r, const ExportOptions& o,
                                 ExportTable t) {
  auto& c = t.columns_;
  if (!view(c, "qw", r.q_w) || !view(c, "qx", r.q_x) || !view(c, "qy", r.q_y) ||
      !view(c, "qz", r.q_z) || !view(c, "roll_deg", r.roll_deg) ||
      !view(c, "pitch_deg", r.pitch_deg) || !view(c, "yaw_deg", r.yaw_deg)) {
    return missing("orientation");
  }
  if (o.angle) return Error::usage("the angle about a free axis exists in dynamic mode only");
  if (o.acceleration) {
    if (!view(c, "ax_mps2", r.acc_earth_x_mps2)) return missing("earth-frame acceleration");
    view(c, "ay_mps2", r.acc_earth_y_mps2);
    view(c, "az_mps2", r.acc_earth_z_mps2);
    if (view(c, "vx_mps", r.vel_x_mps)) {
      view(c, "vy_mps", r.vel_y_mps);
      view(c, "vz_mps", r.vel_z_mps);
      view(c, "px_m", r.pos_x_m);
      view(c, "py_m", r.pos_y_m);
      view(c, "pz_m", r.pos_z_m);
    }
  }
  if (o.gyro_bias) {
    if (!view(c, "gyro_bias_x_rps", r.gyro_bias_x_rps)) return missing("gyro bias estimate");
    view(c, "gyro_bias_y_rps", r.gyro_bias_y_rps);
    view(c, "gyro_bias_z_rps", r.gyro_bias_z_rps);
  }
  if (o.flags) {
    const std::pair<const char*, std::uint8_t> bits[] = {{"rest", kFlagRest},
                                                         {"mag_disturbed", kFlagDisturbed}};
    t.owned_.reserve(2);
    for (const auto& [name, bit] : bits) {
      std::vector<double>& values = t.owned_.emplace_back(r.flags.size());
      for (std::size_t i = 0; i < r.flags.size(); ++i) values[i] = (r.flags[i] & bit) ? 1 : 0;
      c.push_back({name, values});
    }
  }
  if (o.calibrated) {
    if (!view(c, "gyr_x_rps", r.gyr_x_rps)) return missing("calibrated readings");
    view(c, "gyr_y_rps", r.gyr_y_rps);
    view(c, "gyr_z_rps", r.gyr_z_rps);
    calibratedColumns(c, r);
  }
  return t;
}

Result<ExportTable> exportTable(const ProcessingResult& r, const ExportOptions& o) {
  ExportTable t;
  if (o.reliability && r.mode != Mode::kStatic) {
    return Error::usage("the reliable and filtered columns are the static mode's angles' (the "
                        "other modes' flags say what their samples are worth)");
  }
  if (r.mode == Mode::kFusion) return exportFusion(r, o, std::move(t));
  if (o.acceleration || o.gyro_bias) {
    return Error::usage("{acceleration} and {gyro_bias} belong to the fusion mode");
  }
  t.owned_.reserve(kOwnedColumns);
  auto& c = t.columns_;
  const bool dynamic = r.mode == Mode::kDynamic;
  if (!dynamic) {
    if (!view(c, "roll_deg", r.roll_deg) || !view(c, "pitch_deg", r.pitch_deg) ||
        !view(c, "yaw_deg", r.yaw_deg)) {
      return missing("angles");
    }
    if (o.angle) return Error::usage("the angle about a free axis exists in dynamic mode only");
  } else {
    if (!view(c, "ax_mps2", r.acc_earth_x_mps2) || !view(c, "ay_mps2", r.acc_earth_y_mps2) ||
        !view(c, "az_mps2", r.acc_earth_z_mps2)) {
      return missing("earth-frame acceleration");
    }
    if (view(c, "vx_mps", r.vel_x_mps)) {
      view(c, "vy_mps", r.vel_y_mps);
      view(c, "vz_mps", r.vel_z_mps);
      view(c, "px_m", r.pos_x_m);
      view(c, "py_m", r.pos_y_m);
      view(c, "pz_m", r.pos_z_m);
    }
    if (view(c, "fx_N", r.force_x_N)) {
      view(c, "fy_N", r.force_y_N);
      view(c, "fz_N", r.force_z_N);
      view(c, "power_W", r.power_W);
    }
    if (!view(c, "axial_field_deviation", r.axial_field_deviation)) {
      return missing("constraint deviation");
    }
    if (o.angle && !view(c, "theta_deg", r.theta_deg)) return missing("angle");
  }
  if (o.quaternion) {
    if (!view(c, "q_w", r.q_w)) return missing("quaternions");
    view(c, "q_x", r.q_x);
    view(c, "q_y", r.q_y);
    view(c, "q_z", r.q_z);
  }
  if (o.flags) {
    const std::vector<std::pair<const char*, std::uint8_t>> bits =
        dynamic ? std::vector<std::pair<const char*, std::uint8_t>>{
                      {"disturbed", kFlagDisturbed},
                      {"no_attitude", kFlagNoAttitude},
                      {"unconstrained", kFlagUnconstrained}}
                : std::vector<std::pair<const char*, std::uint8_t>>{
                      {"moving", kFlagMoving},
                      {"disturbed", kFlagDisturbed},
                      {"no_attitude", kFlagNoAttitude}};
    // Reserved up front (kOwnedColumns): the spans taken below must not move with a
    // reallocation.
    for (const auto& [name, bit] : bits) {
      std::vector<double>& values = t.owned_.emplace_back(r.flags.size());
      for (std::size_t i = 0; i < r.flags.size(); ++i) values[i] = (r.flags[i] & bit) ? 1 : 0;
      c.push_back({name, values});
    }
    if (!dynamic) {
      if (!view(c, "gravity_norm_error_mps2", r.gravity_norm_error_mps2)) {
        return missing("confidence numbers");
      }
      view(c, "field_norm_error", r.field_norm_error);
      view(c, "dip_error_deg", r.dip_error_deg);
    }
  }
  if (o.calibrated) {
    if (!calibratedColumns(c, r)) return missing("calibrated readings");
  }
  if (o.reliability) {
    std::vector<double>& reliable = t.owned_.emplace_back(r.flags.size());
    std::vector<double>& filtered = t.owned_.emplace_back(r.flags.size());
    // Whether the run low-passed anything: the flags say where it did not.
    const bool lowpassed = r.summary.lowpass_stretches > 0;
    for (std::size_t i = 0; i < r.flags.size(); ++i) {
      reliable[i] = (r.flags[i] & kUnreliableFlags) ? 0 : 1;
      filtered[i] = lowpassed && !(r.flags[i] & kFlagUnfiltered) ? 1 : 0;
    }
    c.push_back({"reliable", reliable});
    c.push_back({"filtered", filtered});
  }
  return t;
}

ResultContents contentsFor(const ExportOptions& o) {
  ResultContents c;
  c.quaternions = o.quaternion;
  c.calibrated = o.calibrated;
  c.quality = o.flags;
  c.static_periods = false;  // static mode writes no still periods; dynamic detects them anyway
  return c;
}

std::vector<std::pair<std::string, std::string>> describeRun(const Session& session,
                                                             const ProcessingOptions& o,
                                                             const ProcessingResult& r,
                                                             std::string_view calibration) {
  std::vector<std::pair<std::string, std::string>> m;
  m.emplace_back("software", std::string("geste ") + kVersion);
  m.emplace_back("source", session.source_path);
  m.emplace_back("profile", o.profile.name);
  m.emplace_back("calibration", calibration.empty() ? "none" : std::string(calibration));
  if (r.mode == Mode::kFusion) {
    m.emplace_back("mode", "fusion");
    m.emplace_back("fusion_filter", std::string(fusion::filterName(o.fusion.filter.filter)) +
                                 (o.fusion.filter.use_magnetometer ? " 9D" : " 6D"));
    m.emplace_back("gyro_calibration",
                   o.fusion.gyro_calibration_values
                       ? std::string("given")
                       : std::string(gyroCalibrationModeName(o.fusion.gyro_calibration)));
    m.emplace_back("earth_frame", o.fusion.filter.use_magnetometer
                                      ? "NWU, magnetic north"
                                      : "z up, heading from the start (6D)");
  } else if (r.mode == Mode::kStatic) {
    m.emplace_back("mode", "static");
    m.emplace_back("method", std::string(attitude::staticMethodName(o.method)));
  } else {
    m.emplace_back("mode", "dynamic");
    m.emplace_back("free_axis", std::string(attitude::freeAxisName(o.dynamic.axis)));
    m.emplace_back("method", std::string(attitude::staticMethodName(o.method)) +
                                 " (the static interval's M)");
    if (r.static_interval) {
      const StaticInterval& s = *r.static_interval;
      m.emplace_back("static_interval_s", number(s.start_s, 9) + " to " + number(s.end_s, 9) +
                                              (s.automatic ? " (first still period)"
                                                           : " (--static-until)"));
    }
    m.emplace_back("zero_velocity_updates", o.dynamic.zero_velocity_updates ? "on" : "off");
    if (o.mass_kg) m.emplace_back("mass_kg", number(*o.mass_kg, 9));
  }
  m.emplace_back("filter", o.filter.lowpass_hz > 0.0
                               ? describeLowpass(o.filter.lowpass_hz, o.filter.order,
                                                 o.filter.zero_phase) +
                                     (r.mode == Mode::kStatic ? lowpassScope(o, r)
                                                              : " (earth-frame acceleration)")
                               : "none");
  m.emplace_back("prefilter", o.filter.prefilter_hz > 0.0
                                  ? describeLowpass(o.filter.prefilter_hz, o.filter.order,
                                                    o.filter.zero_phase) + " (input channels)"
                                  : "none");
  if (o.earth.site) {
    const earth::SiteSpec& s = *o.earth.site;
    std::string site = number(s.latitude_deg, 9) + "," + number(s.longitude_deg, 9) + "," +
                       number(s.height_m, 9);
    if (s.decimal_year) site += "," + number(*s.decimal_year, 8);
    m.emplace_back("site", site);
  }
  m.emplace_back("gravity_mps2", number(r.references.gravity_mps2, 9));
  m.emplace_back("inclination_deg", number(r.references.inclination_deg, 9));
  m.emplace_back("north", o.north == earth::NorthReference::kTrue
                              ? "true (declination " +
                                    number(r.references.declination_deg, 6) + " deg)"
                              : "magnetic");
  m.emplace_back("samples", std::to_string(r.size()));
  for (std::size_t i = 0; i < r.warnings.size(); ++i) m.emplace_back("warning", r.warnings[i]);
  return m;
}

Status writeResultCsv(const std::string& path, const ProcessingResult& result,
                      const ExportTable& table,
                      const std::vector<std::pair<std::string, std::string>>& metadata,
                      const ProgressCallback& progress, int threads) {
  io::CsvWriteOptions options;
  options.metadata = metadata;
  options.progress = progress;
  options.threads = threads;
  return io::writeCsv(path, result.time, table.columns(), options);
}

}  // namespace geste::pipeline
