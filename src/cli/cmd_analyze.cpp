// geste analyze FILE --calibration CAL [--static-periods] [--cadence] [--trigger S] [--json]
//               [--gravity MPS2] [--inclination DEG | --site LAT,LON[,ALT_M[,DATE]]]
//               [--rate HZ] [--columns SPEC] [--profile medallion|generic] [thresholds...]
// What a session holds beyond its attitude (docs/analysis.md): magnetic disturbance and the
// per-axis Eq. 8–9 uncertainty always; the static periods, the cadence and the reaction time
// after a trigger on request. A summary on stdout, or one JSON object with --json.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/analysis/cadence.h"
#include "core/analysis/calibrated_series.h"
#include "core/analysis/disturbance.h"
#include "core/analysis/onset.h"
#include "core/analysis/static_periods.h"
#include "core/analysis/uncertainty.h"
#include "core/attitude/references.h"
#include "core/earth/site.h"
#include "core/model/calibration_json.h"
#include "core/common/number_text.h"

namespace geste::cli {
namespace {

using Json = nlohmann::ordered_json;

struct AnalyzeCommandOptions {
  SessionInput input;
  std::string calibration;                 // --calibration
  bool static_periods = false;             // --static-periods
  bool cadence = false;                    // --cadence
  std::optional<double> trigger_s;         // --trigger [s]
  bool json = false;                       // --json
  std::optional<double> gravity_mps2;      // --gravity
  std::optional<double> inclination_deg;   // --inclination
  std::string site;                        // --site
  analysis::StaticPeriodOptions still;     // --static-window, --static-min, thresholds
  bool still_acc_only = false;             // --static-acc-only
  analysis::CadenceOptions cadence_options;  // --cadence-min, --cadence-max
  std::string cadence_signal = "principal-axis";  // --cadence-signal
  analysis::DisturbanceOptions disturbance;  // --norm-threshold, --dip-threshold
  double delta_v_mV = 1.0;                 // --delta-v [mV]
  double delta_vcc_mV = 0.2;               // --delta-vcc [mV]
};

// "expected a number above 0 Hz, found -3" rather than CLI11's range of every double.
CLI::Validator positive(const std::string& unit, bool zero_allowed = false) {
  return CLI::Validator(
      [unit, zero_allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) &&
                        (zero_allowed ? v >= 0.0 : v > 0.0);
        if (ok) return {};
        return std::string("expected a number ") + (zero_allowed ? ">= 0" : "above 0") +
               (unit.empty() ? "" : " " + unit) + ", found " + text;
      },
      zero_allowed ? "NUMBER >= 0" : "NUMBER > 0");
}

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::string fmt(double v, int precision = 4) { return formatSignificant(v, precision); }

std::string fmt3(const Vec3& v, int precision = 4) {
  return "(" + fmt(v.x(), precision) + ", " + fmt(v.y(), precision) + ", " + fmt(v.z(), precision) + ")";
}

// The Earth references of docs/cli.md: --inclination and --gravity win over --site.
Result<earth::EarthReferences> earthReferences(const AnalyzeCommandOptions& o) {
  earth::EarthReferenceOptions options;
  if (!o.site.empty()) {
    auto spec = earth::parseSiteSpec(o.site);
    if (!spec) return spec.error();
    options.site = *spec;
  }
  options.gravity_mps2 = o.gravity_mps2;
  options.inclination_deg = o.inclination_deg;
  return earth::resolveEarthReferences(options);
}

struct Analysis {
  Json json;
  std::vector<std::string> text;  // the summary's lines
  std::vector<std::string> warnings;
};

Status analyzeDisturbance(const analysis::CalibratedSeries& series,
                          const attitude::AttitudeReferences& refs,
                          const AnalyzeCommandOptions& o, Analysis& out) {
  auto d = analysis::flagDisturbances(series.acc_sensor_mps2, series.field_sensor_unit,
                                      series.time, refs, o.disturbance);
  if (!d) return d.error();
  std::size_t norm = 0, dip = 0, unjudged = 0;
  for (std::uint8_t f : d->flags) {
    norm += (f & analysis::kNormFlag) != 0;
    dip += (f & analysis::kDipFlag) != 0;
    unjudged += (f & analysis::kDipUnjudged) != 0;
  }
  double max_ratio = 0.0, min_ratio = 0.0;
  if (!d->norm_ratio.empty()) {
    max_ratio = *std::max_element(d->norm_ratio.begin(), d->norm_ratio.end());
    min_ratio = *std::min_element(d->norm_ratio.begin(), d->norm_ratio.end());
  }
  Json intervals = Json::array();
  for (const auto& i : d->intervals) {
    intervals.push_back({{"start_s", i.start_s}, {"end_s", i.end_s},
                         {"duration_s", i.end_s - i.start_s},
                         {"max_norm_ratio", i.max_norm_ratio},
                         {"min_norm_ratio", i.min_norm_ratio},
                         {"max_abs_dip_error_deg", i.max_abs_dip_error_deg}});
  }
  out.json["disturbance"] = {{"norm_threshold_pct", o.disturbance.norm_threshold_pct},
                             {"dip_threshold_deg", o.disturbance.dip_threshold_deg},
                             {"reference_dip_deg", d->reference_dip_deg},
                             {"samples_flagged", d->flagged_samples},
                             {"fraction_flagged", d->fraction_flagged},
                             {"norm_flagged", norm},
                             {"dip_flagged", dip},
                             {"dip_unjudged", unjudged},
                             {"max_norm_ratio", max_ratio},
                             {"min_norm_ratio", min_ratio},
                             {"intervals", intervals}};
  out.text.push_back("Disturbance   " + fmt(100.0 * d->fraction_flagged, 3) +
                     " % of samples flagged (field norm " + fmt(min_ratio, 3) + "–" +
                     fmt(max_ratio, 3) + " × reference; thresholds " +
                     fmt(o.disturbance.norm_threshold_pct) + " %, " +
                     fmt(o.disturbance.dip_threshold_deg) + "° of dip)");
  for (const auto& i : d->intervals) {
    out.text.push_back("  " + fmt(i.start_s, 6) + " – " + fmt(i.end_s, 6) + " s  |H| up to " +
                       fmt(i.max_norm_ratio, 3) + " ×, dip off by up to " +
                       fmt(i.max_abs_dip_error_deg, 3) + "°");
  }
  if (!d->intervals.empty()) {
    out.warnings.push_back("the magnetic field is disturbed (metal nearby?) in " +
                           std::to_string(d->intervals.size()) +
                           " interval(s): headings there are not trustworthy");
  }
  return {};
}

void analyzeUncertainty(const Session& session, const Calibration& calibration,
                        const SensorProfile& profile, const AnalyzeCommandOptions& o,
                        Analysis& out) {
  auto skip = [&](const std::string& why) {
    out.json["uncertainty"] = nullptr;
    out.warnings.push_back("no Eq. 8-9 uncertainty: " + why);
  };
  if (!profile.ratiometric) return skip("the " + profile.name + " profile reads physical units");
  analysis::UncertaintyOptions options;
  options.voltage_uncertainty_V = o.delta_v_mV * 1e-3;
  options.vcc_uncertainty_V = o.delta_vcc_mV * 1e-3;
  auto acc_sigma =
      analysis::parameterSigma(*calibration.accelerometer, SensorKind::kAccelerometer);
  auto field_sigma = analysis::parameterSigma(*calibration.magnetometer, SensorKind::kMagnetometer);
  if (!acc_sigma) return skip(acc_sigma.error().message);
  if (!field_sigma) return skip(field_sigma.error().message);
  options.accelerometer = acc_sigma->sigma;
  options.magnetometer = field_sigma->sigma;
  auto u = analysis::computeUncertainty(session, calibration, profile, options);
  if (!u) return skip(u.error().message);
  out.json["uncertainty"] = {{"delta_v_V", options.voltage_uncertainty_V},
                             {"delta_vcc_V", options.vcc_uncertainty_V},
                             {"accelerometer_sigma_source", std::string(toString(acc_sigma->source))},
                             {"magnetometer_sigma_source", std::string(toString(field_sigma->source))},
                             {"acc_mean_mps2", vec(u->mean_acc_mps2)},
                             {"acc_max_mps2", vec(u->max_acc_mps2)},
                             {"field_mean", vec(u->mean_field_unit)},
                             {"field_max", vec(u->max_field_unit)}};
  out.text.push_back("Uncertainty   ΔA mean " + fmt3(u->mean_acc_mps2, 3) + " m/s², max " +
                     fmt3(u->max_acc_mps2, 3) + "; ΔH mean " + fmt3(u->mean_field_unit, 3) +
                     " (Eq. 8-9; ΔO, ΔS from " + std::string(toString(acc_sigma->source)) + ")");
}

Status analyzeStaticPeriods(const analysis::CalibratedSeries& series,
                            const AnalyzeCommandOptions& o, Analysis& out) {
  analysis::StaticPeriodOptions options = o.still;
  options.use_field = !o.still_acc_only;
  const std::span<const Vec3> field =
      options.use_field ? std::span<const Vec3>(series.field_sensor_unit) : std::span<const Vec3>();
  auto periods =
      analysis::detectStaticPeriods(series.acc_sensor_mps2, field, series.time, options);
  if (!periods) return periods.error();
  Json list = Json::array();
  out.text.push_back("Static        " + std::to_string(periods->size()) + " period(s) of at least " +
                     fmt(options.min_duration_s) + " s");
  for (const auto& p : *periods) {
    Json entry = {{"start_s", p.start_s}, {"end_s", p.end_s}, {"duration_s", p.duration_s},
                  {"samples", p.samples.size()}, {"mean_acc_mps2", vec(p.mean_acc_sensor_mps2)},
                  {"std_acc_mps2", vec(p.std_acc_sensor_mps2)}};
    if (options.use_field) {
      entry["mean_field"] = vec(p.mean_field_sensor_unit);
      entry["std_field"] = vec(p.std_field_sensor_unit);
    } else {
      entry["mean_field"] = nullptr;
      entry["std_field"] = nullptr;
    }
    list.push_back(entry);
    out.text.push_back("  " + fmt(p.start_s, 6) + " – " + fmt(p.end_s, 6) + " s (" +
                       fmt(p.duration_s, 4) + " s)  acc " + fmt3(p.mean_acc_sensor_mps2) +
                       " m/s²" + (options.use_field ? "  field " + fmt3(p.mean_field_sensor_unit) : ""));
  }
  out.json["static_periods"] = list;
  return {};
}

Status analyzeCadence(const analysis::CalibratedSeries& series, const AnalyzeCommandOptions& o,
                      Analysis& out) {
  const auto rate = series.time.rateHz();
  if (!rate) {
    return Error::input("--cadence needs a constant sample rate (the time column is irregular)");
  }
  auto signal = analysis::parseCadenceSignal(o.cadence_signal);
  if (!signal) return signal.error();
  const auto x = analysis::cadenceSignal(series.acc_sensor_mps2, *signal);
  auto c = analysis::analyzeCadence(x, *rate, o.cadence_options);
  if (!c) return c.error();
  Json starts = Json::array();
  for (double s : c->cycle_starts_s) starts.push_back(series.time.startS() + s);
  out.json["cadence"] = {{"signal", o.cadence_signal},
                         {"dominant_frequency_hz", c->dominant_frequency_hz},
                         {"cycle_frequency_hz", c->cycle_frequency_hz},
                         {"autocorrelation_period_s", c->autocorrelation_period_s},
                         {"autocorrelation_peak", c->autocorrelation_peak},
                         {"cycles", c->cycle_durations_s.size()},
                         {"cycle_durations_s", c->cycle_durations_s},
                         {"cycle_starts_s", starts},
                         {"mean_cycle_s", c->mean_cycle_s},
                         {"std_cycle_s", c->std_cycle_s},
                         {"rejected_cycles", c->rejected_cycles}};
  out.text.push_back("Cadence       " + fmt(c->cycle_frequency_hz, 5) + " Hz (" +
                     std::to_string(c->cycle_durations_s.size()) + " cycles of " +
                     fmt(c->mean_cycle_s, 4) + " ± " + fmt(c->std_cycle_s, 2) +
                     " s; strongest spectral line " + fmt(c->dominant_frequency_hz, 4) + " Hz)");
  return {};
}

Status analyzeOnset(const analysis::CalibratedSeries& series, double trigger_s, Analysis& out) {
  std::vector<double> norm(series.size());
  for (std::size_t i = 0; i < norm.size(); ++i) norm[i] = series.acc_sensor_mps2[i].norm();
  auto onset = analysis::detectOnset(norm, series.time, trigger_s);
  if (!onset) return onset.error();
  if (!onset->has_value()) {
    out.json["onset"] = {{"trigger_s", trigger_s}, {"onset_s", nullptr}, {"reaction_time_s", nullptr}};
    out.text.push_back("Onset         none after the trigger at " + fmt(trigger_s, 6) + " s");
    return {};
  }
  const analysis::Onset& on = **onset;
  out.json["onset"] = {{"trigger_s", trigger_s}, {"onset_s", on.time_s},
                       {"reaction_time_s", on.reaction_time_s},
                       {"baseline_mean_mps2", on.baseline_mean},
                       {"baseline_sigma_mps2", on.baseline_sigma}};
  out.text.push_back("Onset         " + fmt(on.time_s, 6) + " s: reaction time " +
                     fmt(1000.0 * on.reaction_time_s, 4) + " ms after the trigger");
  return {};
}

int runAnalyze(const AnalyzeCommandOptions& o) {
  auto profile = loadProfile(o.input);
  if (!profile) return reportError(profile.error());
  if (profile->ratiometric && o.calibration.empty()) {
    return reportError(Error::usage(
        "--calibration CALIBRATION.json is required: the " + profile->name +
        " profile's channels are voltages (make one with geste calibrate; --profile generic "
        "reads physical units)"));
  }
  auto references = earthReferences(o);
  if (!references) return reportError(references.error());
  Calibration calibration;
  if (!o.calibration.empty()) {
    auto read = readCalibrationFile(o.calibration);
    if (!read) return reportError(read.error());
    calibration = std::move(*read);
  }
  auto session = loadSession(o.input);
  if (!session) return reportError(session.error());
  auto series = analysis::applyCalibration(*session, calibration, *profile);
  if (!series) return reportError(series.error());

  attitude::AttitudeReferences refs;
  refs.gravity_earth_mps2 = earth::gravityReferenceNWU(*references);
  refs.field_earth_unit = earth::fieldReferenceNWU(*references, *profile);

  Analysis out;
  out.json["file"] = session->source_path;
  out.json["rows"] = session->rows();
  if (const auto rate = session->time.rateHz()) {
    out.json["sample_rate_hz"] = *rate;
  } else {
    out.json["sample_rate_hz"] = nullptr;
  }
  out.json["duration_s"] = session->time.durationS();
  out.json["references"] = {{"gravity_mps2", references->gravity_mps2},
                            {"inclination_deg", references->inclination_deg},
                            {"dip_deg", refs.dipAngleDeg()},
                            {"from_site", !o.site.empty()}};
  out.json["vcc"] = series->vcc_from_channel ? "channel" : profile->ratiometric ? "calibration" : "none";
  for (const std::string& w : series->warnings) out.warnings.push_back(w);
  out.text.push_back("File          " + session->source_path + " (" +
                     std::to_string(session->rows()) + " rows, " +
                     fmt(session->time.durationS(), 6) + " s)");

  if (Status s = analyzeDisturbance(*series, refs, o, out); !s) return reportError(s.error());
  analyzeUncertainty(*session, calibration, *profile, o, out);
  if (o.static_periods) {
    if (Status s = analyzeStaticPeriods(*series, o, out); !s) return reportError(s.error());
  }
  if (o.cadence) {
    if (Status s = analyzeCadence(*series, o, out); !s) return reportError(s.error());
  }
  if (o.trigger_s) {
    if (Status s = analyzeOnset(*series, *o.trigger_s, out); !s) return reportError(s.error());
  }
  out.warnings = cliTexts(out.warnings);
  out.json["warnings"] = out.warnings;
  if (o.json) {
    std::cout << out.json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  } else {
    for (const std::string& line : out.text) std::cout << line << '\n';
    for (const std::string& w : out.warnings) std::cout << "Warning       " << w << '\n';
  }
  return kExitOk;
}

}  // namespace

void registerAnalyzeCommand(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<AnalyzeCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "analyze", "Magnetic disturbance, Eq. 8-9 uncertainty, and on request static periods, "
                 "cadence and reaction time of a session");
  addSessionInputOptions(c, o->input);
  c->add_option("--calibration", o->calibration,
                "calibration file (geste calibrate); required for the medallion profile");
  c->add_flag("--static-periods", o->static_periods, "list the static periods");
  c->add_flag("--cadence", o->cadence, "cadence of a cyclic motion, cycle by cycle");
  c->add_option("--trigger", o->trigger_s,
                "trigger time [s]: report the motion onset and reaction time after it");
  c->add_flag("--json", o->json, "print one JSON object (docs/analysis.md)");
  c->add_option("--gravity", o->gravity_mps2, "gravity [m/s²] (default 9.81); wins over --site")
      ->check(positive("m/s²"));
  c->add_option("--inclination", o->inclination_deg,
                "magnetic inclination [deg] (default 64); wins over --site")
      ->check(CLI::Range(-90.0, 90.0));
  c->add_option("--site", o->site, "LAT,LON[,ALT_M[,YYYY-MM-DD]]: the site's gravity and field");
  c->add_option("--static-window", o->still.window_s, "static periods: variance window [s]")
      ->check(positive("s"))->capture_default_str();
  c->add_option("--static-min", o->still.min_duration_s, "static periods: minimum duration [s]")
      ->check(positive("s", true))->capture_default_str();
  c->add_option("--static-acc-threshold", o->still.acc_threshold_mps2,
                "static periods: std of the acceleration vector [m/s²]")
      ->check(positive("m/s²"))->capture_default_str();
  c->add_option("--static-field-threshold", o->still.field_threshold,
                "static periods: std of the field vector [field unit]")
      ->check(positive(""))->capture_default_str();
  c->add_flag("--static-acc-only", o->still_acc_only,
              "static periods judged on the accelerometer alone (a changing disturbance does "
              "not end them; a turn about the vertical is not seen)");
  c->add_option("--cadence-signal", o->cadence_signal, "cadence: which scalar of the acceleration")
      ->check(CLI::IsMember({"principal-axis", "norm", "x", "y", "z"}))->capture_default_str();
  c->add_option("--cadence-min", o->cadence_options.min_frequency_hz, "cadence: slowest [Hz]")
      ->check(positive("Hz"))->capture_default_str();
  c->add_option("--cadence-max", o->cadence_options.max_frequency_hz, "cadence: fastest [Hz]")
      ->check(positive("Hz"))->capture_default_str();
  c->add_option("--norm-threshold", o->disturbance.norm_threshold_pct,
                "disturbance: field norm off its reference by more than [%]")
      ->check(positive("%"))->capture_default_str();
  c->add_option("--dip-threshold", o->disturbance.dip_threshold_deg,
                "disturbance: dip angle off its reference by more than [deg]")
      ->check(positive("deg"))->capture_default_str();
  c->add_option("--delta-v", o->delta_v_mV, "uncertainty: ΔV of the channels [mV]")
      ->check(positive("mV", true))->capture_default_str();
  c->add_option("--delta-vcc", o->delta_vcc_mV, "uncertainty: ΔVcc of the supply [mV]")
      ->check(positive("mV", true))->capture_default_str();
  c->callback([o, &exit_status] { exit_status = runAnalyze(*o); });
}

}  // namespace geste::cli
