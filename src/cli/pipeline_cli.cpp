#include "cli/pipeline_cli.h"

#include <charconv>
#include <cmath>
#include <iostream>

#include "core/model/calibration_json.h"
#include "core/pipeline/process.h"

namespace geste::cli {
namespace {

std::optional<double> parseDouble(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

nlohmann::json summaryJson(const char* command, const PipelineCommandOptions& o,
                           const pipeline::ProcessingResult& r,
                           const pipeline::ExportTable& table) {
  const pipeline::ProcessingSummary& s = r.summary;
  nlohmann::json j;
  j["command"] = command;
  j["output"] = o.output;
  j["mode"] = std::string(pipeline::modeName(r.mode));
  j["samples"] = s.samples;
  j["sample_rate_hz"] = r.sample_rate_hz;
  j["columns"] = table.names();
  j["gravity_mps2"] = r.references.gravity_mps2;
  j["inclination_deg"] = r.references.inclination_deg;
  j["no_attitude"] = s.no_attitude;
  j["disturbed"] = s.disturbed;
  if (r.mode == pipeline::Mode::kStatic) {
    j["moving"] = s.moving;
    j["unreliable"] = s.unreliable;
    j["unfiltered"] = s.unfiltered;
  } else if (r.mode == pipeline::Mode::kFusion) {
    std::size_t rest = 0;
    for (std::uint8_t f : r.flags) rest += (f & pipeline::kFlagRest) ? 1 : 0;
    j["rest"] = rest;
    if (r.gyro_calibration) {
      const auto& c = r.gyro_calibration->calibration;
      j["gyro_calibration"] = {{"bias_rps", c.bias_rps},
                               {"scale_error", c.scale_error},
                               {"misalignment_rad", c.misalignment_rad},
                               {"still_periods", r.gyro_calibration->still_periods},
                               {"scale_estimated", r.gyro_calibration->scale_estimated}};
    }
    if (!r.vel_x_mps.empty()) j["max_residual_drift_mps2"] = s.max_residual_drift_mps2;
  } else {
    if (r.static_interval) {
      j["static_interval"] = {{"start_s", r.static_interval->start_s},
                              {"end_s", r.static_interval->end_s},
                              {"automatic", r.static_interval->automatic}};
    }
    j["still_periods"] = r.static_periods.size();
    j["unconstrained"] = s.unconstrained;
    j["axial_field"] = {{"static", s.static_axial_field},
                        {"rms_deviation", s.rms_axial_deviation},
                        {"max_abs_deviation", s.max_abs_axial_deviation},
                        {"max_abs_smoothed_deviation", s.max_abs_smoothed_axial_deviation}};
    j["max_residual_drift_mps2"] = s.max_residual_drift_mps2;
  }
  j["warnings"] = cliTexts(r.warnings);
  return j;
}

}  // namespace

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (parseDouble(text)) return {};
        return "expected a finite number, found " + text;
      },
      "NUMBER");
}

CLI::Validator positiveNumber(const char* unit) {
  const std::string u = unit;
  return CLI::Validator(
      [u](std::string& text) -> std::string {
        if (auto v = parseDouble(text); v && *v > 0.0) return {};
        return "expected a number above 0 " + u + ", found " + text;
      },
      u + " > 0");
}

void addPipelineOptions(CLI::App* c, PipelineCommandOptions& o) {
  addSessionInputOptions(c, o.input);
  c->add_option("--calibration", o.calibration,
                "calibration file (geste calibrate); required for the medallion profile");
  c->add_option("--method", o.method, "attitude solver (dynamic mode: of the static interval)")
      ->check(CLI::IsMember({"triad", "wahba"}))
      ->capture_default_str();
  c->add_option("--inclination", o.inclination_deg,
                "magnetic inclination [deg] (default 64, or the site's); wins over --site")
      ->check(finiteNumber())
      ->check(CLI::Range(-90.0, 90.0));
  c->add_option("--gravity", o.gravity_mps2,
                "gravity [m/s²] (default 9.81, or the site's); wins over --site")
      ->check(positiveNumber("m/s²"));
  c->add_option("--site", o.site,
                "LAT,LON[,ALT_M[,YYYY-MM-DD]]: gravity (WGS 84) and field (WMM2025) of the place");
  c->add_flag("--true-north", o.true_north,
              "yaw from true north (the site's declination) instead of magnetic north");
  c->add_option("--lowpass", o.lowpass_hz,
                "zero-phase Butterworth low-pass of the output [Hz] (static: the angles; "
                "dynamic: the earth-frame acceleration)")
      ->check(positiveNumber("Hz"));
  c->add_option("--prefilter", o.prefilter_hz,
                "low-pass of the input channels before the attitude is computed [Hz]")
      ->check(positiveNumber("Hz"));
  c->add_option("--order", o.order, "Butterworth order of the filters")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  c->add_flag("--causal", o.causal, "filter forwards only (phase delay) instead of zero-phase");
  c->add_flag("--with-quaternion", o.export_options.quaternion,
              "add q_w,q_x,q_y,q_z (sensor to earth)");
  c->add_flag("--with-flags", o.export_options.flags,
              "add the per-sample flag columns (0/1) and confidence numbers");
  c->add_flag("--with-calibrated", o.export_options.calibrated,
              "add the calibrated sensor-frame readings and their norms");
  c->add_flag("--with-metadata", o.with_metadata,
              "write '# key: value' lines (software, calibration, filter, site...) first");
  c->add_flag("--json", o.json, "print a JSON summary of the run on stdout");
  c->add_option("-o,--output", o.output, "output CSV file")->required();
}

Status fillProcessingOptions(const PipelineCommandOptions& o, pipeline::ProcessingOptions& p) {
  auto profile = loadProfile(o.input);
  if (!profile) return profile.error();
  p.profile = *profile;
  auto method = attitude::parseStaticMethod(o.method);
  if (!method) return method.error();
  p.method = *method;
  if (!o.site.empty()) {
    auto spec = earth::parseSiteSpec(o.site);
    if (!spec) return spec.error();
    p.earth.site = *spec;
  }
  p.earth.gravity_mps2 = o.gravity_mps2;
  p.earth.inclination_deg = o.inclination_deg;
  if (o.true_north) {
    if (o.site.empty()) {
      return Error::usage("--true-north needs --site LAT,LON[,ALT_M[,DATE]] (the declination "
                          "comes from the site's magnetic field)");
    }
    p.north = earth::NorthReference::kTrue;
  }
  p.filter.lowpass_hz = o.lowpass_hz;
  p.filter.prefilter_hz = o.prefilter_hz;
  p.filter.order = o.order;
  p.filter.zero_phase = !o.causal;
  p.filter.across_unreliable = o.lowpass_across_unreliable;
  if (p.profile.ratiometric && o.calibration.empty()) {
    return Error::usage("--calibration CALIBRATION.json is required: the " + p.profile.name +
                        " profile's channels are voltages (make one with geste calibrate; "
                        "--profile generic reads physical units)");
  }
  p.contents = pipeline::contentsFor(o.export_options);
  p.threads = o.input.threads;
  return {};
}

int runPipelineCommand(const char* command_name, const PipelineCommandOptions& o,
                       pipeline::ProcessingOptions p) {
  if (Status s = fillProcessingOptions(o, p); !s) return reportError(s.error());
  if (!o.calibration.empty()) {
    auto calibration = readCalibrationFile(o.calibration);
    if (!calibration) return reportError(calibration.error());
    p.calibration = std::move(*calibration);
  }
  auto session = loadSession(o.input);
  if (!session) return reportError(session.error());
  auto result = pipeline::process(*session, p);
  if (!result) return reportError(result.error());
  auto table = pipeline::exportTable(*result, o.export_options);
  if (!table) return reportError(table.error());
  const auto metadata = o.with_metadata
                            ? pipeline::describeRun(*session, p, *result, o.calibration)
                            : std::vector<std::pair<std::string, std::string>>{};
  if (Status s = pipeline::writeResultCsv(o.output, *result, *table, metadata, {},
                                          o.input.threads);
      !s) {
    return reportError(s.error());
  }
  for (const std::string& w : result->warnings) {
    std::cerr << "geste: warning: " << cliText(w) << '\n';
  }
  if (o.json) printJson(summaryJson(command_name, o, *result, *table));
  return kExitOk;
}

}  // namespace geste::cli
