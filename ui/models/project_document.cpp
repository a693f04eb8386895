#include "ui/models/project_document.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/calibration/source_checksum.h"
#include "core/common/version.h"
#include "core/io/atomic_file.h"
#include "core/model/calibration_json.h"

namespace geste::app {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the order written: a file people read

constexpr const char* kFormat = "geste-project";
constexpr int kProjectVersion = 1;

json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json rangeJson(const std::optional<TimeRange>& r) {
  if (!r) return nullptr;
  return {{"begin_s", r->begin_s}, {"end_s", r->end_s}};
}

const char* kindName(CalibrationSource::Kind k) {
  switch (k) {
    case CalibrationSource::Kind::kNone: return "none";
    case CalibrationSource::Kind::kFile: return "file";
    case CalibrationSource::Kind::kComputed: return "computed";
    case CalibrationSource::Kind::kLibrary: return "library";
    case CalibrationSource::Kind::kSample: return "sample";
  }
  return "none";
}

json processingJson(const ProjectDocument& d) {
  const pipeline::ProcessingOptions& o = d.options;
  json j;
  j["profile"] = o.profile.name;
  j["mode"] = std::string(pipeline::modeName(o.mode));
  j["method"] = std::string(attitude::staticMethodName(o.method));
  j["free_axis"] = std::string(attitude::freeAxisName(o.dynamic.axis));
  j["static_until_s"] = optionalNumber(o.dynamic.static_until_s);
  j["zero_velocity_updates"] = o.dynamic.zero_velocity_updates;
  j["kinematics"] = o.dynamic.kinematics;
  if (o.earth.site) {
    const earth::SiteSpec& s = *o.earth.site;
    j["site"] = {{"latitude_deg", s.latitude_deg},
                 {"longitude_deg", s.longitude_deg},
                 {"height_m", s.height_m},
                 {"decimal_year", optionalNumber(s.decimal_year)}};
  } else {
    j["site"] = nullptr;
  }
  j["gravity_mps2"] = optionalNumber(o.earth.gravity_mps2);
  j["inclination_deg"] = optionalNumber(o.earth.inclination_deg);
  j["north"] = o.north == earth::NorthReference::kTrue ? "true" : "magnetic";
  j["filter"] = {{"lowpass_hz", o.filter.lowpass_hz},
                 {"prefilter_hz", o.filter.prefilter_hz},
                 {"order", o.filter.order},
                 {"zero_phase", o.filter.zero_phase}};
  j["mass_kg"] = optionalNumber(o.mass_kg);
  j["uncertainty_bands"] = d.bands_wanted;
  // The 9-axis fusion's choices, in the words of geste orientation's flags.
  j["fusion"] = {{"filter", std::string(fusion::filterName(o.fusion.filter.filter))},
                 {"magnetometer", o.fusion.filter.use_magnetometer},
                 {"gyro_calibration",
                  std::string(pipeline::gyroCalibrationModeName(o.fusion.gyro_calibration))},
                 {"gyr_unit", o.fusion.units.gyr_unit},
                 {"kinematics", o.fusion.kinematics}};
  return j;
}

// Reading with the key path in every message.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  Error bad(const std::string& key, const std::string& expected, const json& found) const {
    std::string text = found.is_null() ? "nothing" : found.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return Error::input(source_ + ": " + key + ": expected " + expected + ", found " + text);
  }
  Result<const json*> object(const json& parent, const char* key, const std::string& path,
                             bool nullable) const {
    const auto it = parent.find(key);
    if (it == parent.end() || it->is_null()) {
      if (nullable) return static_cast<const json*>(nullptr);
      return bad(path, "an object", json(nullptr));
    }
    if (!it->is_object()) return bad(path, "an object", *it);
    return &*it;
  }
  Result<std::optional<double>> number(const json& parent, const char* key,
                                       const std::string& path) const {
    const auto it = parent.find(key);
    if (it == parent.end() || it->is_null()) return std::optional<double>();
    if (!it->is_number()) return bad(path, "a number", *it);
    return std::optional<double>(it->get<double>());
  }
  Result<std::string> string(const json& parent, const char* key, const std::string& path,
                             std::string fallback) const {
    const auto it = parent.find(key);
    if (it == parent.end() || it->is_null()) return fallback;
    if (!it->is_string()) return bad(path, "a string", *it);
    return it->get<std::string>();
  }
  Result<bool> boolean(const json& parent, const char* key, const std::string& path,
                       bool fallback) const {
    const auto it = parent.find(key);
    if (it == parent.end() || it->is_null()) return fallback;
    if (!it->is_boolean()) return bad(path, "true or false", *it);
    return it->get<bool>();
  }
  Result<std::optional<TimeRange>> range(const json& parent, const char* key,
                                         const std::string& path) const {
    auto o = object(parent, key, path, true);
    if (!o) return o.error();
    if (*o == nullptr) return std::optional<TimeRange>();
    auto b = number(**o, "begin_s", path + ".begin_s");
    auto e = number(**o, "end_s", path + ".end_s");
    if (!b) return b.error();
    if (!e) return e.error();
    if (!*b || !*e || !(**e > **b)) return bad(path, "begin_s < end_s", **o);
    return std::optional<TimeRange>(TimeRange{**b, **e});
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

#define GESTE_TRY(var, expr)          \
  auto var##_r = (expr);              \
  if (!var##_r) return var##_r.error(); \
  auto var = std::move(*var##_r)

Status readProcessing(const Reader& rd, const json& j, ProjectDocument& d) {
  pipeline::ProcessingOptions& o = d.options;
  GESTE_TRY(profile, rd.string(j, "profile", "processing.profile", "medallion"));
  if (profile == "medallion") {
    o.profile = SensorProfile::medallion();
  } else if (profile == "generic") {
    o.profile = SensorProfile::generic();
  } else {
    return rd.bad("processing.profile", "\"medallion\" or \"generic\"", json(profile));
  }
  GESTE_TRY(mode, rd.string(j, "mode", "processing.mode", "static"));
  if (mode == "static") {
    o.mode = pipeline::Mode::kStatic;
  } else if (mode == "dynamic") {
    o.mode = pipeline::Mode::kDynamic;
  } else if (mode == "fusion") {
    o.mode = pipeline::Mode::kFusion;
  } else {
    return rd.bad("processing.mode", "\"static\", \"dynamic\" or \"fusion\"", json(mode));
  }
  GESTE_TRY(method, rd.string(j, "method", "processing.method", "triad"));
  auto m = attitude::parseStaticMethod(method);
  if (!m) return rd.bad("processing.method", "\"triad\" or \"wahba\"", json(method));
  o.method = *m;
  GESTE_TRY(axis, rd.string(j, "free_axis", "processing.free_axis", "z"));
  auto a = attitude::parseFreeAxis(axis);
  if (!a) return rd.bad("processing.free_axis", "\"x\", \"y\" or \"z\"", json(axis));
  o.dynamic.axis = *a;
  GESTE_TRY(until, rd.number(j, "static_until_s", "processing.static_until_s"));
  o.dynamic.static_until_s = until;
  GESTE_TRY(zupt, rd.boolean(j, "zero_velocity_updates", "processing.zero_velocity_updates",
                             true));
  o.dynamic.zero_velocity_updates = zupt;
  GESTE_TRY(kin, rd.boolean(j, "kinematics", "processing.kinematics", true));
  o.dynamic.kinematics = kin;
  GESTE_TRY(site, rd.object(j, "site", "processing.site", true));
  if (site != nullptr) {
    earth::SiteSpec s;
    GESTE_TRY(lat, rd.number(*site, "latitude_deg", "processing.site.latitude_deg"));
    GESTE_TRY(lon, rd.number(*site, "longitude_deg", "processing.site.longitude_deg"));
    GESTE_TRY(h, rd.number(*site, "height_m", "processing.site.height_m"));
    GESTE_TRY(year, rd.number(*site, "decimal_year", "processing.site.decimal_year"));
    if (!lat || !lon) return rd.bad("processing.site", "latitude_deg and longitude_deg", *site);
    s.latitude_deg = *lat;
    s.longitude_deg = *lon;
    s.height_m = h.value_or(0.0);
    s.decimal_year = year;
    o.earth.site = s;
  }
  GESTE_TRY(g, rd.number(j, "gravity_mps2", "processing.gravity_mps2"));
  o.earth.gravity_mps2 = g;
  GESTE_TRY(inc, rd.number(j, "inclination_deg", "processing.inclination_deg"));
  o.earth.inclination_deg = inc;
  GESTE_TRY(north, rd.string(j, "north", "processing.north", "magnetic"));
  if (north != "magnetic" && north != "true") {
    return rd.bad("processing.north", "\"magnetic\" or \"true\"", json(north));
  }
  o.north = north == "true" ? earth::NorthReference::kTrue : earth::NorthReference::kMagnetic;
  GESTE_TRY(filter, rd.object(j, "filter", "processing.filter", true));
  if (filter != nullptr) {
    GESTE_TRY(lp, rd.number(*filter, "lowpass_hz", "processing.filter.lowpass_hz"));
    GESTE_TRY(pf, rd.number(*filter, "prefilter_hz", "processing.filter.prefilter_hz"));
    GESTE_TRY(order, rd.number(*filter, "order", "processing.filter.order"));
    GESTE_TRY(zp, rd.boolean(*filter, "zero_phase", "processing.filter.zero_phase", true));
    o.filter.lowpass_hz = lp.value_or(0.0);
    o.filter.prefilter_hz = pf.value_or(0.0);
    o.filter.order = static_cast<int>(order.value_or(5.0));
    o.filter.zero_phase = zp;
  }
  GESTE_TRY(mass, rd.number(j, "mass_kg", "processing.mass_kg"));
  o.mass_kg = mass;
  GESTE_TRY(bands, rd.boolean(j, "uncertainty_bands", "processing.uncertainty_bands", false));
  d.bands_wanted = bands;
  GESTE_TRY(fused, rd.object(j, "fusion", "processing.fusion", true));
  if (fused != nullptr) {
    GESTE_TRY(kind, rd.string(*fused, "filter", "processing.fusion.filter", "vqf"));
    auto parsed = fusion::parseFilterKind(kind);
    if (!parsed) {
      return rd.bad("processing.fusion.filter",
                    "\"vqf\", \"vqf-offline\", \"madgwick\" or \"mahony\"", json(kind));
    }
    o.fusion.filter.filter = *parsed;
    GESTE_TRY(mag, rd.boolean(*fused, "magnetometer", "processing.fusion.magnetometer", true));
    o.fusion.filter.use_magnetometer = mag;
    GESTE_TRY(gyro, rd.string(*fused, "gyro_calibration", "processing.fusion.gyro_calibration",
                              "none"));
    if (gyro == "none") {
      o.fusion.gyro_calibration = pipeline::GyroCalibrationMode::kNone;
    } else if (gyro == "bias") {
      o.fusion.gyro_calibration = pipeline::GyroCalibrationMode::kBias;
    } else if (gyro == "full") {
      o.fusion.gyro_calibration = pipeline::GyroCalibrationMode::kFull;
    } else {
      return rd.bad("processing.fusion.gyro_calibration", "\"none\", \"bias\" or \"full\"",
                    json(gyro));
    }
    GESTE_TRY(unit, rd.string(*fused, "gyr_unit", "processing.fusion.gyr_unit", ""));
    o.fusion.units.gyr_unit = unit;
    GESTE_TRY(fused_kin, rd.boolean(*fused, "kinematics", "processing.fusion.kinematics", false));
    o.fusion.kinematics = fused_kin;
  }
  o.calibration.reset();
  std::string why;
  if (pipeline::ProcessingOptions check = o; !check.filter.isValid(&why) ||
                                             !check.dynamic.isValid(&why) ||
                                             !check.earth.isValid(&why) ||
                                             !check.fusion.isValid(&why)) {
    return Error::input(rd.source() + ": processing: " + why);
  }
  return {};
}

}  // namespace

io::ReadOptions ProjectDocument::readOptions() const {
  io::ReadOptions r;
  r.rate_hz = rate_hz;
  if (column_roles) r.columns = ColumnSpec{*column_roles};
  r.format = parseSessionFormat(read_format);  // "" (and only that, see the reader): detect
  return r;
}

void ProjectDocument::setReadOptions(const io::ReadOptions& r) {
  rate_hz = r.rate_hz;
  column_roles.reset();
  if (r.columns) column_roles = r.columns->roles;
  read_format = r.format ? std::string(toString(*r.format)) : std::string();
}

std::string projectToJson(const ProjectDocument& d, const std::string& project_path) {
  json j;
  j["format"] = kFormat;
  j["version"] = kProjectVersion;
  j["software"] = std::string("geste ") + geste::kVersion;
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(project_path), ec).parent_path();
  std::string relative = fs::path(d.source_path).lexically_relative(folder).generic_string();
  json source;
  source["path"] = d.source_path;
  source["relative_path"] = relative;
  source["size_bytes"] = d.source_size_bytes;
  source["sha256"] = d.source_sha256;
  source["read"] = {{"rate_hz", optionalNumber(d.rate_hz)},
                    {"columns", d.column_roles ? json(*d.column_roles) : json(nullptr)},
                    {"format", d.read_format}};
  j["source"] = source;
  if (d.calibration) {
    j["calibration"] = {{"origin",
                         {{"kind", kindName(d.calibration_source.kind)},
                          {"path", d.calibration_source.path.toStdString()},
                          {"session_path", d.calibration_source.session_path.toStdString()}}},
                        {"data", json::parse(calibrationToJson(*d.calibration))}};
  } else {
    j["calibration"] = nullptr;
  }
  j["processing"] = processingJson(d);
  json markers = json::array();
  for (const Marker& m : d.markers) {
    markers.push_back({{"id", m.id}, {"name", m.name.toStdString()}, {"time_s", m.time_s}});
  }
  j["markers"] = markers;
  j["view"] = rangeJson(d.view);
  j["cursors"] = {{"a_s", optionalNumber(d.cursor_a_s)},
                  {"b_s", optionalNumber(d.cursor_b_s)},
                  {"range", rangeJson(d.range)}};
  return j.dump(2) + "\n";
}

Result<ProjectDocument> parseProjectJson(std::string_view text, std::string_view source_name) {
  const Reader rd{std::string(source_name)};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error::input(rd.source() + ": not a project file (invalid JSON: " + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", "") != kFormat) {
    return rd.bad("format", "\"geste-project\"", j.is_object() ? j.value("format", json()) : j);
  }
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kProjectVersion) {
    return rd.bad("version", "1 (a newer Geste wrote this file?)", j.value("version", json()));
  }
  ProjectDocument d;
  GESTE_TRY(source, rd.object(j, "source", "source", false));
  GESTE_TRY(path, rd.string(*source, "path", "source.path", ""));
  if (path.empty()) return rd.bad("source.path", "the session's path", json(nullptr));
  d.source_path = path;
  GESTE_TRY(relative, rd.string(*source, "relative_path", "source.relative_path", ""));
  d.source_relative_path = relative;
  GESTE_TRY(size, rd.number(*source, "size_bytes", "source.size_bytes"));
  d.source_size_bytes = static_cast<std::uint64_t>(size.value_or(0.0));
  GESTE_TRY(sha, rd.string(*source, "sha256", "source.sha256", ""));
  if (sha.size() != 64) return rd.bad("source.sha256", "64 hex digits", json(sha));
  d.source_sha256 = sha;
  GESTE_TRY(read, rd.object(*source, "read", "source.read", true));
  if (read != nullptr) {
    GESTE_TRY(rate, rd.number(*read, "rate_hz", "source.read.rate_hz"));
    d.rate_hz = rate;
    const auto cols = read->find("columns");
    if (cols != read->end() && !cols->is_null()) {
      if (!cols->is_array()) return rd.bad("source.read.columns", "a list of roles", *cols);
      std::vector<std::string> roles;
      for (const json& r : *cols) {
        if (!r.is_string()) return rd.bad("source.read.columns", "a list of roles", *cols);
        roles.push_back(r.get<std::string>());
      }
      d.column_roles = roles;
    }
    GESTE_TRY(format, rd.string(*read, "format", "source.read.format", ""));
    if (!format.empty() && !parseSessionFormat(format)) {
      return rd.bad("source.read.format", "\"ni-text\", \"lvm\" or \"csv\"", json(format));
    }
    d.read_format = format;
  }
  GESTE_TRY(calibration, rd.object(j, "calibration", "calibration", true));
  if (calibration != nullptr) {
    GESTE_TRY(data, rd.object(*calibration, "data", "calibration.data", false));
    auto c = parseCalibrationJson(data->dump(), rd.source() + ": calibration.data");
    if (!c) return c.error();
    d.calibration = std::move(*c);
    GESTE_TRY(origin, rd.object(*calibration, "origin", "calibration.origin", true));
    if (origin != nullptr) {
      GESTE_TRY(kind, rd.string(*origin, "kind", "calibration.origin.kind", "file"));
      GESTE_TRY(cpath, rd.string(*origin, "path", "calibration.origin.path", ""));
      GESTE_TRY(spath, rd.string(*origin, "session_path", "calibration.origin.session_path", ""));
      using K = CalibrationSource::Kind;
      const std::vector<std::pair<std::string, K>> kinds = {
          {"none", K::kNone}, {"file", K::kFile}, {"computed", K::kComputed},
          {"library", K::kLibrary}, {"sample", K::kSample}};
      bool known = false;
      for (const auto& [name, k] : kinds) {
        if (name == kind) {
          d.calibration_source.kind = k;
          known = true;
        }
      }
      if (!known) return rd.bad("calibration.origin.kind", "file, computed, library or sample", json(kind));
      d.calibration_source.path = QString::fromStdString(cpath);
      d.calibration_source.session_path = QString::fromStdString(spath);
    }
  }
  GESTE_TRY(processing, rd.object(j, "processing", "processing", true));
  if (processing != nullptr) {
    if (Status s = readProcessing(rd, *processing, d); !s) return s.error();
  }
  const auto markers = j.find("markers");
  if (markers != j.end() && !markers->is_null()) {
    if (!markers->is_array()) return rd.bad("markers", "a list", *markers);
    for (std::size_t i = 0; i < markers->size(); ++i) {
      const json& m = (*markers)[i];
      const std::string key = "markers[" + std::to_string(i) + "]";
      if (!m.is_object()) return rd.bad(key, "an object", m);
      GESTE_TRY(id, rd.number(m, "id", key + ".id"));
      GESTE_TRY(name, rd.string(m, "name", key + ".name", ""));
      GESTE_TRY(t, rd.number(m, "time_s", key + ".time_s"));
      if (!t) return rd.bad(key + ".time_s", "a number", json(nullptr));
      if (name.empty()) return rd.bad(key + ".name", "a name", json(name));
      d.markers.push_back({static_cast<int>(id.value_or(static_cast<double>(i + 1))),
                           QString::fromStdString(name), *t});
    }
  }
  GESTE_TRY(view, rd.range(j, "view", "view"));
  d.view = view;
  GESTE_TRY(cursors, rd.object(j, "cursors", "cursors", true));
  if (cursors != nullptr) {
    GESTE_TRY(a, rd.number(*cursors, "a_s", "cursors.a_s"));
    GESTE_TRY(b, rd.number(*cursors, "b_s", "cursors.b_s"));
    GESTE_TRY(r, rd.range(*cursors, "range", "cursors.range"));
    d.cursor_a_s = a;
    d.cursor_b_s = b;
    d.range = r;
  }
  return d;
}

Status writeProjectFile(const std::string& path, const ProjectDocument& document) {
  auto created = io::AtomicFile::create(path);
  if (!created) return created.error();
  if (Status s = (*created)->write(projectToJson(document, path)); !s) return s;
  return (*created)->commit();
}

Result<ProjectDocument> readProjectFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path, "cannot open the project file (does it exist?)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error::io(path, "cannot read the project file");
  return parseProjectJson(text.str(), path);
}

Status fingerprintSource(ProjectDocument& document, const std::string& source_path,
                         const ProgressCallback& progress) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(source_path), ec);
  const auto size = fs::file_size(absolute, ec);
  if (ec) return Error::io(source_path, "cannot read the session file: " + ec.message());
  auto sha = calib::fileSha256Hex(absolute.string(), progress);
  if (!sha) return sha.error();
  document.source_path = absolute.lexically_normal().string();
  document.source_size_bytes = size;
  document.source_sha256 = *sha;
  return {};
}

Result<SourceCheck> checkSource(const ProjectDocument& document, const std::string& project_path,
                                const ProgressCallback& progress) {
  std::vector<std::string> candidates = {document.source_path};
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(project_path), ec).parent_path();
  if (!document.source_relative_path.empty()) {
    candidates.push_back((folder / document.source_relative_path).lexically_normal().string());
  }
  // Both moved together without the same layout: the file's name next to the project.
  candidates.push_back((folder / fs::path(document.source_path).filename()).string());
  SourceCheck check;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!fs::is_regular_file(candidates[i], ec)) continue;
    auto sha = calib::fileSha256Hex(candidates[i], progress);
    if (!sha) {
      if (sha.error().kind == ErrorKind::kCancelled) return sha.error();
      continue;
    }
    const bool same = *sha == document.source_sha256;
    if (!same && check.state == SourceCheck::State::kChanged) continue;  // keep the first
    check.path = candidates[i];
    check.sha256 = *sha;
    if (same) {
      check.state = i == 0 ? SourceCheck::State::kSame : SourceCheck::State::kMoved;
      return check;
    }
    check.state = SourceCheck::State::kChanged;
  }
  return check;
}

}  // namespace geste::app
