#include "core/calibration/report_json.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/common/version.h"

namespace geste::calib {

namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

Json mat(const Mat3& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(Json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

// A finite number, or null (JSON has no infinity).
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json sigmaJson(const SensorReport& r) {
  if (r.sigma_eq3) return Json{{"O", vec(r.sigma_eq3->O)}, {"S", vec(r.sigma_eq3->S)}};
  if (r.sigma_b && r.sigma_K) return Json{{"b", vec(*r.sigma_b)}, {"K", mat(*r.sigma_K)}};
  return nullptr;
}

Json sensorJson(const SensorReport& r, const std::optional<FrameAlignment>& alignment) {
  Json j;
  j["verdict"] = toString(r.verdict);
  j["reasons"] = r.reasons;
  j["sigma"] = sigmaJson(r);
  j["residual_rms_percent"] = {{"before", r.residuals.before_percent},
                               {"after", r.residuals.after_percent},
                               {"all_samples", r.residuals.all_samples_percent}};
  j["max_residual_percent"] = r.residuals.max_abs_percent;
  j["residual_sigma_ratio"] = r.residual_sigma_ratio;
  j["condition_number"] = number(r.condition_number);
  Json missing = Json::array();
  for (const MissingRegion& m : r.coverage.missing) {
    missing.push_back({{"direction", vec(m.direction)}, {"axes", m.axes}, {"cells", m.cells},
                       {"advice", m.advice}});
  }
  j["coverage"] = {{"fraction", r.coverage.fraction}, {"cells", r.coverage.cells},
                   {"covered", r.coverage.covered}, {"missing", missing}};
  j["samples"] = {{"total", r.counts.total}, {"used", r.counts.used},
                  {"rejected_motion", r.counts.rejected_motion},
                  {"rejected_norm", r.counts.rejected_norm}};
  if (r.extremum) {
    j["extremum"] = {{"ratio_max", vec(r.extremum->ratio_max)},
                     {"ratio_min", vec(r.extremum->ratio_min)}};
  }
  if (r.kind == SensorKind::kMagnetometer && alignment) {
    j["frame_alignment"] = {{"angle_deg", alignment->angle_deg},
                            {"rotation", mat(alignment->rotation)},
                            {"dip_angle_deg", alignment->dip_angle_deg}};
  }
  return j;
}

void setExtras(ExtraJson& extra, const Json& object) {
  extra.clear();
  for (auto it = object.begin(); it != object.end(); ++it) {
    extra.emplace_back(it.key(), it.value().dump());
  }
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string sensorSummary(const SensorReport& r) {
  std::string out = std::string(toString(r.kind)) + " (" + std::string(toString(r.method)) +
                    "): " + std::string(toString(r.verdict)) + "\n";
  out += "  norm residual " + fixed(r.residuals.before_percent, 3) + " % before, " +
         fixed(r.residuals.after_percent, 3) + " % after (RMS of the reference)\n";
  out += "  coverage " + fixed(100.0 * r.coverage.fraction, 0) + " % of the directions, " +
         std::to_string(r.counts.used) + " of " + std::to_string(r.counts.total) +
         " samples used\n";
  if (r.calibration.eq3) {
    const DiagonalModel& d = *r.calibration.eq3;
    out += "  S " + fixed(d.S[0], 4) + " " + fixed(d.S[1], 4) + " " + fixed(d.S[2], 4) + "   O " +
           fixed(d.O[0], 5) + " " + fixed(d.O[1], 5) + " " + fixed(d.O[2], 5) + "\n";
  }
  std::size_t shown = 0;
  for (const MissingRegion& m : r.coverage.missing) {
    if (shown == 3 || (m.cells < 2 && shown > 0)) break;
    out += "  missing " + m.axes + ": " + m.advice + "\n";
    ++shown;
  }
  for (const std::string& reason : r.reasons) out += "  - " + reason + "\n";
  return out;
}

}  // namespace

void attachExtras(CalibrationReport& report, const ReportContext& context) {
  Json top;
  top["verdict"] = toString(report.verdict);
  top["reasons"] = report.reasons;
  const std::optional<SensorReport>& first =
      report.accelerometer ? report.accelerometer : report.magnetometer;
  if (first) top["method"] = toString(first->method);
  top["source_file"] = context.source_file;
  if (context.source_sha256) top["source_sha256"] = *context.source_sha256;
  if (context.session_date) top["session_date"] = *context.session_date;
  top["date"] = context.created_utc;
  top["software"] = std::string("geste ") + kVersion;
  top["samples"] = report.samples;
  top["sample_rate_hz"] = report.rate_hz;
  top["duration_s"] = report.duration_s;
  top["vcc_source"] = report.vcc_measured ? "channel" : "nominal";
  const CrossChecks& x = report.cross;
  Json checks;
  checks["dip_angle_deg"] = x.dip_angle_deg ? Json(*x.dip_angle_deg) : Json(nullptr);
  checks["dip_spread_deg"] = x.dip_spread_deg ? Json(*x.dip_spread_deg) : Json(nullptr);
  checks["expected_dip_angle_deg"] = x.expected_dip_angle_deg;
  checks["still_field_change"] =
      x.still_field_change ? Json(*x.still_field_change) : Json(nullptr);
  checks["still_runs"] = x.still_runs;
  top["checks"] = checks;
  Json all = top;
  for (const auto& [key, raw] : context.additional) all[key] = Json::parse(raw);
  setExtras(report.calibration.extra, all);
  if (report.accelerometer && report.calibration.accelerometer) {
    setExtras(report.calibration.accelerometer->extra,
              sensorJson(*report.accelerometer, report.field_alignment));
  }
  if (report.magnetometer && report.calibration.magnetometer) {
    setExtras(report.calibration.magnetometer->extra,
              sensorJson(*report.magnetometer, report.field_alignment));
  }
}

std::string formatSummary(const CalibrationReport& report) {
  std::string out = "verdict: " + std::string(toString(report.verdict)) + "\n";
  for (const std::optional<SensorReport>* s : {&report.accelerometer, &report.magnetometer}) {
    if (*s) out += sensorSummary(**s);
  }
  const CrossChecks& x = report.cross;
  if (x.dip_angle_deg) {
    out += "angle between gravity and field " + fixed(*x.dip_angle_deg, 2) + "° (site: " +
           fixed(x.expected_dip_angle_deg, 2) + "°)\n";
  }
  return out;
}

std::string utcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace geste::calib
