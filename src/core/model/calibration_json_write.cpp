// Writing the geste-calibration JSON (docs/cli.md, "Calibration file"); reading is in
// calibration_json.cpp.
//
// The text is emitted by a small printer of our own over nlohmann values rather than by
// nlohmann's dump(2), which puts every number of an array on its own line: a K matrix should
// read as three rows, and O/S as one line each, as in docs/cli.md. Each scalar is still
// nlohmann's dump (shortest round-trip doubles, correct string escaping).

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "core/model/calibration_json.h"

namespace geste {
namespace {

using Json = nlohmann::ordered_json;

std::string dumpScalar(const Json& v) {
  // replace, not strict: a method name with invalid UTF-8 must not throw out of a writer.
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool isContainer(const Json& v) { return v.is_object() || v.is_array(); }

void emit(const Json& v, std::size_t indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      out += pad + dumpScalar(Json(key)) + ": ";
      emit(value, indent + 2, out);
      out += ++i < v.size() ? ",\n" : "\n";
    }
    out.append(indent, ' ');
    out += '}';
  } else if (v.is_array()) {
    if (v.empty()) {
      out += "[]";
      return;
    }
    const bool flat = std::none_of(v.begin(), v.end(), isContainer);
    out += flat ? "[" : "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!flat) out += pad;
      emit(v[i], indent + 2, out);
      if (i + 1 < v.size()) out += flat ? ", " : ",\n";
    }
    if (!flat) {
      out += '\n';
      out.append(indent, ' ');
    }
    out += ']';
  } else {
    out += dumpScalar(v);
  }
}

Json vec3Json(const Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

Json mat3Json(const Mat3& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(vec3Json(m.row(r).transpose()));
  return rows;
}

// Extra values are raw JSON text; text that is not JSON (a caller's mistake) is kept as a
// JSON string rather than lost or allowed to corrupt the file.
Json extraJson(const std::string& raw) {
  Json v = Json::parse(raw, nullptr, /*allow_exceptions=*/false);
  return v.is_discarded() ? Json(raw) : v;
}

bool sameModel(const LinearModel& a, const LinearModel& b) { return a.K == b.K && a.b == b.b; }

Json sensorJson(const SensorCalibration& sensor) {
  // Which keys: a reader must get back the same model and the same eq3, bit for bit.
  // - eq3 is the model's own O/S (the usual case, read from O/S): O and S only, the form of the
  //   report's tables that users compare against.
  // - eq3 present but different from the model (a file that had all four): all four, K/b win.
  // - no eq3 but a diagonal model: O = 1/b is not always exact in reverse, so O and S, plus K
  //   and b when O/S alone would not give back the same b. Rejected alternative: always both,
  //   which doubles every file for the common case where nothing is gained.
  // - a non-diagonal model: K and b only.
  bool write_os = false;
  bool write_kb = false;
  std::optional<DiagonalModel> os = sensor.eq3;
  if (sensor.eq3) {
    write_os = true;
    write_kb = !sameModel(toLinear(*sensor.eq3), sensor.model);
  } else if (auto d = toDiagonal(sensor.model); d.ok() && d->isValid(nullptr)) {
    os = *d;
    write_os = true;
    write_kb = !sameModel(toLinear(*d), sensor.model);
  } else {
    write_kb = true;
  }
  Json o = Json::object();
  if (write_os) {
    o["O"] = vec3Json(os->O);
    o["S"] = vec3Json(os->S);
  }
  if (write_kb) {
    o["K"] = mat3Json(sensor.model.K);
    o["b"] = vec3Json(sensor.model.b);
  }
  if (sensor.reference_norm != 0.0) o["reference_norm"] = sensor.reference_norm;
  if (const std::string method = methodWord(sensor); !method.empty()) o["method"] = method;
  for (const auto& [key, raw] : sensor.extra) {
    // Known keys are the struct's; an extra with the same name would contradict it.
    if (key == "O" || key == "S" || key == "K" || key == "b" || key == "reference_norm" ||
        key == "method" || o.contains(key)) {
      continue;
    }
    o[key] = extraJson(raw);
  }
  return o;
}

Error invalid(std::string key, std::string message) {
  return Error::processing(std::move(key) + ": " + std::move(message));
}

Status validateSensor(const SensorCalibration& sensor, const std::string& name) {
  std::string why;
  if (!sensor.model.K.allFinite()) return invalid(name + ".K", "expected finite numbers");
  if (!sensor.model.b.allFinite()) return invalid(name + ".b", "expected finite numbers");
  if (!sensor.model.isValid(&why)) return invalid(name + ".K", "the matrix is not invertible");
  if (sensor.eq3 && !sensor.eq3->isValid(&why)) return invalid(name + ".O/S", why);
  if (!std::isfinite(sensor.reference_norm) || sensor.reference_norm < 0.0) {
    return invalid(name + ".reference_norm", "expected a positive finite number (0 = unknown)");
  }
  return {};
}

}  // namespace

Status validateCalibration(const Calibration& calibration) {
  if (!std::isfinite(calibration.vcc_V) || calibration.vcc_V <= 0.0) {
    return invalid("vcc", "expected a positive finite number of volts");
  }
  if (!calibration.accelerometer && !calibration.magnetometer) {
    return Error::processing("the calibration has neither an accelerometer nor a magnetometer");
  }
  if (calibration.accelerometer) {
    if (auto s = validateSensor(*calibration.accelerometer, "accelerometer"); !s) return s;
  }
  if (calibration.magnetometer) {
    if (auto s = validateSensor(*calibration.magnetometer, "magnetometer"); !s) return s;
  }
  return {};
}

std::string calibrationToJson(const Calibration& calibration) {
  Json root = Json::object();
  root["format"] = "geste-calibration";
  root["version"] = 1;
  root["vcc"] = calibration.vcc_V;
  if (calibration.accelerometer) root["accelerometer"] = sensorJson(*calibration.accelerometer);
  if (calibration.magnetometer) root["magnetometer"] = sensorJson(*calibration.magnetometer);
  for (const auto& [key, raw] : calibration.extra) {
    if (key == "accelerometer" || key == "magnetometer" || root.contains(key)) continue;
    root[key] = extraJson(raw);
  }
  std::string out;
  emit(root, 0, out);
  out += '\n';
  return out;
}

namespace {

// Write to a fresh temporary in the target's folder (same file system, so the rename is
// atomic), flush it to disk, then rename over the target. Rejected: writing in place (a crash
// or full disk leaves half a file), a temporary in /tmp (rename across file systems fails).
Status writeTextAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device entropy;
  fs::path temporary;
  std::FILE* file = nullptr;
  for (int attempt = 0; attempt < 16 && file == nullptr; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x", static_cast<unsigned>(entropy()));
    std::string name = ".";
    name += target.filename().string();
    name += suffix;
    temporary = folder / name;
    file = std::fopen(temporary.string().c_str(), "wbx");  // x: never reuse an existing file
    if (file == nullptr && errno != EEXIST) break;
  }
  if (file == nullptr) {
    return Error::io(path, std::string("cannot create a temporary file next to it: ") +
                               std::strerror(errno));
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  ok = std::fflush(file) == 0 && ok;
#if defined(__unix__) || defined(__APPLE__)
  ok = ::fsync(::fileno(file)) == 0 && ok;
#endif
  int write_errno = errno;
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    write_errno = errno;
  }
  std::error_code ec;
  if (!ok) {
    fs::remove(temporary, ec);
    return Error::io(path, std::string("cannot write: ") + std::strerror(write_errno));
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return Error::io(path, "cannot replace the file: " + ec.message());
  }
  return {};
}

}  // namespace

Status writeCalibrationFile(const std::string& path, const Calibration& calibration) {
  if (auto valid = validateCalibration(calibration); !valid) {
    Error e = valid.error();
    e.file = path;
    return e;
  }
  return writeTextAtomically(path, calibrationToJson(calibration));
}

}  // namespace geste
