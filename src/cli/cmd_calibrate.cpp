// geste calibrate FILE --method extremum|ellipsoid|full [--sensor accel|mag|both]
//                 [--gravity MPS2] [--site LAT,LON[,ALT_M[,DATE]]] [--inclination DEG]
//                 [--field-norm N] [--lowpass HZ] [--order N] [--force] [--json] -o CAL.json
// geste calibrate --repeatability FILES|FOLDERS... [--method LIST] [--json|--csv] [-o OUT]
// A session's calibration (docs/cli.md, "Calibration file"), judged good / usable / refuse
// with its reasons and what to do (docs/calibration.md); or the report's repeatability table
// over N calibrations, with the drift of each parameter over time.

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/calibration/calibrate.h"
#include "core/calibration/repeatability.h"
#include "core/calibration/report_json.h"
#include "core/calibration/source_checksum.h"
#include "core/earth/site.h"
#include "core/io/atomic_file.h"
#include "core/io/datetime_parse.h"
#include "core/model/calibration_json.h"

namespace geste::cli {
namespace {

namespace fs = std::filesystem;

struct CalibrateCommandOptions {
  SessionInput input;
  std::string method = "ellipsoid";         // --method (a comma list with --repeatability)
  std::string sensor = "both";              // --sensor accel|mag|both
  std::optional<double> gravity_mps2;       // --gravity [m/s²]
  std::string site;                         // --site LAT,LON[,ALT_M[,DATE]]
  std::optional<double> inclination_deg;    // --inclination [deg]
  double field_norm = 1.0;                  // --field-norm [field unit]
  double lowpass_hz = 2.0;                  // --lowpass: the extremum low-pass [Hz]
  int order = 5;                            // --order
  std::string output;                       // -o
  bool json = false;                        // --json
  bool csv = false;                         // --csv (repeatability)
  bool force = false;                       // --force: write a refused calibration anyway
  std::vector<std::string> repeatability;   // --repeatability FILES...
};

// The session's start as ISO 8601: the reader's start_datetime, the header's Date with its
// Time (LVM) or Start Time (NI MAX), else the file's modification time (UTC).
std::optional<std::string> sessionDate(const Session& session, const std::string& path) {
  std::string date, time;
  for (const auto& [key, value] : session.metadata) {
    if (key == "start_datetime" && !value.empty()) return value;
    if (key == "Date" && date.empty()) date = value;
    if ((key == "Time" || key == "Start Time") && time.empty()) time = value;
  }
  if (date.size() >= 10 && date[4] == '/' && date[7] == '/') {  // LabVIEW's 2007/04/24
    date[4] = '-';
    date[7] = '-';
  }
  if (!date.empty()) {
    const std::string text = time.empty() ? date : date + " " + time;
    io::DateTimeValue v;
    const char* end = io::parseDateTime(text.data(), text.data() + text.size(), ".,", v);
    if (end != nullptr && v.has_date) return io::formatDateTime(v);
    return text;
  }
  std::error_code ec;
  const auto stamp = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  const std::time_t t =
      std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(stamp));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return std::string(buf);
}

// Seconds since 1970 of a date-time (or of a date's midnight); nullopt when unreadable.
std::optional<double> unixSeconds(const std::optional<std::string>& iso) {
  if (!iso) return std::nullopt;
  std::string text = *iso;
  if (io::isDateOnly(text.data(), text.data() + text.size())) text += " 00:00:00";
  io::DateTimeValue v;
  const char* end = io::parseDateTime(text.data(), text.data() + text.size(), ".,", v);
  if (end == nullptr || !v.has_date) return std::nullopt;
  return static_cast<double>(v.ns) * 1e-9;
}

Result<calib::CalibrationOptions> makeOptions(const CalibrateCommandOptions& o,
                                              std::string* site_json) {
  calib::CalibrationOptions options;
  const auto sensors = calib::SensorSelection::parse(o.sensor);
  if (!sensors) return Error::usage("--sensor: expected accel, mag or both, found " + o.sensor);
  options.sensors = *sensors;
  auto profile = loadProfile(o.input);
  if (!profile) return profile.error();
  options.profile = *profile;
  if (!options.profile.ratiometric) options.nominal_field_S.reset();
  earth::EarthReferenceOptions earth_options;
  if (!o.site.empty()) {
    auto spec = earth::parseSiteSpec(o.site);
    if (!spec) return spec.error();
    earth_options.site = *spec;
  }
  earth_options.gravity_mps2 = o.gravity_mps2;
  earth_options.inclination_deg = o.inclination_deg;
  std::string why;
  if (!earth_options.isValid(&why)) return Error::usage(why);
  auto references = earth::resolveEarthReferences(earth_options);
  if (!references) return references.error();
  options.gravity_mps2 = references->gravity_mps2;
  options.inclination_deg = references->inclination_deg;
  options.field_norm = o.field_norm;
  options.extremum.order = o.order;
  options.extremum.cutoff_hz = o.lowpass_hz;
  nlohmann::ordered_json refs;
  refs["gravity_mps2"] = references->gravity_mps2;
  refs["inclination_deg"] = references->inclination_deg;
  refs["field_norm"] = o.field_norm;
  refs["from_site"] = !o.site.empty();
  if (!o.site.empty()) refs["site"] = o.site;
  *site_json = refs.dump();
  if (!options.isValid(&why)) return Error::usage(why);
  return options;
}

int runCalibrate(const CalibrateCommandOptions& o) {
  const auto method = calib::parseMethod(o.method);
  if (!method) {
    return reportError(
        Error::usage("--method: expected extremum, ellipsoid or full, found " + o.method));
  }
  std::string references_json;
  auto options = makeOptions(o, &references_json);
  if (!options) return reportError(options.error());
  options->method = *method;
  auto session = loadSession(o.input);
  if (!session) return reportError(session.error());
  auto report = calib::calibrateSession(*session, *options);
  if (!report) return reportError(report.error());
  auto digest = calib::fileSha256Hex(o.input.file);
  if (!digest) return reportError(digest.error());

  calib::ReportContext context;
  context.source_file = o.input.file;
  context.source_sha256 = *digest;
  context.session_date = sessionDate(*session, o.input.file);
  context.created_utc = calib::utcNowIso8601();
  context.additional.emplace_back("references", references_json);
  calib::attachExtras(*report, context);

  const bool refused = report->verdict == calib::Verdict::kRefuse;
  if (o.json) {
    std::cout << calibrationToJson(report->calibration);
  } else {
    std::cout << calib::formatSummary(*report);
  }
  if (refused && !o.force) {
    return reportError(Error::processing(
        "the calibration is refused (see the reasons above); " +
        std::string(o.output.empty() ? "" : "nothing written to " + o.output + "; ") +
        "record a new tumble, or use --force to write it anyway"));
  }
  if (!o.output.empty()) {
    if (Status s = writeCalibrationFile(o.output, report->calibration); !s) {
      return reportError(s.error());
    }
    if (!o.json) std::cout << "written: " << o.output << '\n';
  }
  return kExitOk;
}

bool isSessionFile(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".txt" || ext == ".lvm" || ext == ".csv" || ext == ".json";
}

// The files to read: each argument, or a folder's session and calibration files (sorted).
Result<std::vector<std::string>> expandInputs(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  for (const std::string& a : arguments) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> inside;
      for (const auto& entry : fs::directory_iterator(a, ec)) {
        if (entry.is_regular_file() && isSessionFile(entry.path())) {
          inside.push_back(entry.path().string());
        }
      }
      std::sort(inside.begin(), inside.end());
      files.insert(files.end(), inside.begin(), inside.end());
    } else {
      files.push_back(a);
    }
  }
  if (files.size() < 2) {
    return Error::usage("--repeatability needs at least 2 sessions or calibration files");
  }
  return files;
}

Result<std::vector<calib::Method>> parseMethods(const std::string& list) {
  std::vector<calib::Method> methods;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    const auto m = calib::parseMethod(item);
    if (!m) return Error::usage("--method: expected extremum, ellipsoid or full, found " + item);
    methods.push_back(*m);
    start = comma + 1;
  }
  return methods;
}

int runRepeatability(const CalibrateCommandOptions& o, bool method_given) {
  auto files = expandInputs(o.repeatability);
  if (!files) return reportError(files.error());
  auto methods = parseMethods(method_given ? o.method : "extremum,ellipsoid");
  if (!methods) return reportError(methods.error());
  std::string references_json;
  auto options = makeOptions(o, &references_json);
  if (!options) return reportError(options.error());

  std::vector<calib::RepeatabilityEntry> entries;
  for (const std::string& file : *files) {
    if (fs::path(file).extension() == ".json") {
      auto cal = readCalibrationFile(file);
      if (!cal) return reportError(cal.error());
      calib::RepeatabilityEntry e;
      e.label = fs::path(file).filename().string();
      const SensorCalibration* any = cal->accelerometer ? &*cal->accelerometer
                                     : cal->magnetometer ? &*cal->magnetometer
                                                         : nullptr;
      const std::string word = any != nullptr ? methodWord(*any) : std::string();
      e.method = word.empty() ? "file" : word;
      e.accelerometer = cal->accelerometer;
      e.magnetometer = cal->magnetometer;
      for (const auto& [key, raw] : cal->extra) {
        if (key == "session_date") e.time_unix_s = unixSeconds(nlohmann::json::parse(raw).get<std::string>());
      }
      entries.push_back(std::move(e));
      continue;
    }
    SessionInput input = o.input;
    input.file = file;
    auto session = loadSession(input);
    if (!session) return reportError(session.error());
    const std::optional<double> when = unixSeconds(sessionDate(*session, file));
    for (calib::Method m : *methods) {
      calib::CalibrationOptions per = *options;
      per.method = m;
      auto report = calib::calibrateSession(*session, per);
      if (!report) return reportError(report.error());
      if (report->verdict == calib::Verdict::kRefuse) {
        std::cerr << "geste: warning: " << file << " (" << calib::toString(m)
                  << "): the calibration is refused; it is kept in the table\n";
      }
      calib::RepeatabilityEntry e;
      e.label = fs::path(file).filename().string();
      e.time_unix_s = when;
      e.method = std::string(calib::toString(m));
      e.accelerometer = report->calibration.accelerometer;
      e.magnetometer = report->calibration.magnetometer;
      entries.push_back(std::move(e));
    }
  }
  const calib::RepeatabilityTable table = calib::computeRepeatability(entries);
  const bool csv = o.csv || (!o.output.empty() && fs::path(o.output).extension() == ".csv");
  const std::string text = o.json ? calib::repeatabilityJson(table)
                           : csv  ? calib::repeatabilityCsv(table)
                                  : calib::repeatabilityText(table);
  if (o.output.empty()) {
    std::cout << text;
    return kExitOk;
  }
  auto file = io::AtomicFile::create(o.output);
  if (!file) return reportError(file.error());
  if (Status s = (*file)->write(text); !s) return reportError(s.error());
  if (Status s = (*file)->commit(); !s) return reportError(s.error());
  return kExitOk;
}

}  // namespace

void registerCalibrateCommand(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<CalibrateCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "calibrate", "Calibrate the accelerometer and magnetometer from a tumble session "
                   "(extremum, ellipsoid or full model), with a verdict; or the repeatability "
                   "table of N calibrations");
  addSessionInputOptions(command, o->input);
  command->get_option("FILE")->required(false);
  auto* method = command->add_option("--method", o->method,
                                     "extremum | ellipsoid | full (default ellipsoid); with "
                                     "--repeatability a comma list (default extremum,ellipsoid)");
  command->add_option("--sensor", o->sensor, "accel | mag | both")
      ->check(CLI::IsMember({"accel", "mag", "both"}))
      ->capture_default_str();
  command->add_option("--gravity", o->gravity_mps2,
                      "|g| the accelerometer is fitted to [m/s²] (default 9.81, or the site's)")
      ->check(CLI::PositiveNumber);
  command->add_option("--site", o->site,
                      "LAT,LON[,ALT_M[,YYYY-MM-DD]]: normal gravity and the field's inclination "
                      "at the site (WGS 84, WMM2025)");
  command->add_option("--inclination", o->inclination_deg,
                      "magnetic inclination [deg] for the dip check and the guidance (default 64)")
      ->check(CLI::Range(-90.0, 90.0));
  command->add_option("--field-norm", o->field_norm,
                      "|H| the magnetometer is fitted to (default 1: the normalised field)")
      ->check(CLI::PositiveNumber);
  command->add_option("--lowpass", o->lowpass_hz,
                      "extremum method: Butterworth low-pass cut-off [Hz] (default 2)")
      ->check(CLI::PositiveNumber);
  command->add_option("--order", o->order, "extremum method: Butterworth order (default 5)")
      ->check(CLI::Range(1, 10));
  command->add_option("-o,--output", o->output,
                      "calibration file to write (atomically); with --repeatability the table "
                      "(.csv for CSV)");
  command->add_flag("--json", o->json, "print one JSON object on stdout");
  command->add_flag("--csv", o->csv, "--repeatability: the table as CSV");
  command->add_flag("--force", o->force, "write the calibration even when it is refused");
  command->add_option("--repeatability", o->repeatability,
                      "session files, folders or calibration files: the mean / standard "
                      "deviation table per method and the drift over time");
  command->callback([o, method, &exit_status] {
    if (!o->repeatability.empty()) {
      if (!o->input.file.empty()) o->repeatability.insert(o->repeatability.begin(), o->input.file);
      exit_status = runRepeatability(*o, method->count() > 0);
      return;
    }
    if (o->input.file.empty()) {
      exit_status = reportError(Error::usage("calibrate: a session FILE is required"));
      return;
    }
    exit_status = runCalibrate(*o);
  });
}

}  // namespace geste::cli
