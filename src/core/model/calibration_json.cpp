// Reading the geste-calibration JSON (docs/cli.md, "Calibration file"). The writer is in
// calibration_json_write.cpp.
//
// nlohmann::ordered_json, not nlohmann::json: unknown keys are kept in the file's order, so a
// program that reads, changes one number and writes back gives a diff of one line.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/model/calibration_json.h"

namespace geste {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kFormat = "geste-calibration";
constexpr int kVersion = 1;
// A calibration file is a few kilobytes; anything this large is not one, and reading it all
// into memory to say so would be unkind.
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

// "SOURCE: KEY: MESSAGE", an input error naming the key.
Error keyError(std::string_view source, std::string_view key, std::string message) {
  Error e = Error::input(std::string(key) + ": " + std::move(message));
  e.file = std::string(source);
  return e;
}

// "found ..." text for a JSON value that is not what was expected.
std::string describe(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case Json::value_t::string: return "the text " + quoteFound(v.get_ref<const std::string&>());
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return v.dump();
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "a list of " + std::to_string(v.size()) + " values";
    default: return "an unexpected value";
  }
}

// Printable, bounded copy of a library message (it may quote the offending bytes).
std::string sanitize(std::string_view text, std::size_t max_chars = 200) {
  std::string out;
  for (char ch : text) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 3, column 5:
// syntax error while parsing ..."; keep only the part after the last "]" and position prefix,
// since the position is reported in the Error's own fields.
std::string libraryReason(std::string_view what) {
  if (auto p = what.find("] "); p != std::string_view::npos) what.remove_prefix(p + 2);
  if (what.starts_with("parse error")) {
    if (auto p = what.find(": "); p != std::string_view::npos) what.remove_prefix(p + 2);
  }
  return sanitize(what);
}

// nlohmann reports the 1-based byte position of the last character it read; turn it into a
// 1-based line and a column counted in UTF-8 characters (Error's convention).
void lineAndColumn(std::string_view text, std::size_t byte_position, std::size_t* line,
                   std::size_t* column) {
  const std::size_t end = std::min(byte_position > 0 ? byte_position - 1 : 0, text.size());
  *line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++*line;
      line_start = i + 1;
    }
  }
  *column = 1;
  for (std::size_t i = line_start; i < end; ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++*column;
  }
}

// A SAX handler that only remembers where parsing failed: nlohmann's DOM parser throws
// out_of_range (number overflow, "1e999") without a position, the SAX interface gives one.
struct ErrorPositionSax : nlohmann::json_sax<Json> {
  std::size_t position = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t pos, const std::string&,
                   const nlohmann::detail::exception&) override {
    position = pos;
    return false;
  }
};

Error syntaxError(std::string_view text, std::string_view source, std::size_t byte_position,
                  std::string_view what) {
  Error e = Error::input("invalid JSON: " + libraryReason(what));
  e.file = std::string(source);
  lineAndColumn(text, byte_position, &e.line, &e.column);
  return e;
}

Result<Json> parseJsonText(std::string_view text, std::string_view source) {
  // Exceptions are nlohmann's way of reporting; they are caught here and never leave the module.
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    return syntaxError(text, source, e.byte, e.what());
  } catch (const Json::exception& e) {
    ErrorPositionSax sax;
    (void)Json::sax_parse(text.begin(), text.end(), &sax);
    return syntaxError(text, source, sax.position, e.what());
  }
}

constexpr std::string_view kThreeNumbers = "expected 3 finite numbers, found ";

Result<Vec3> readVec3(const Json& v, std::string_view source, const std::string& key) {
  if (!v.is_array()) {
    // "found 2" would read as a count of 2 numbers.
    const std::string found = v.is_number() ? "one number, " + v.dump() : describe(v);
    return keyError(source, key, std::string(kThreeNumbers) + found);
  }
  if (v.size() != 3) {
    return keyError(source, key, std::string(kThreeNumbers) + std::to_string(v.size()));
  }
  Vec3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& item = v[i];
    const std::string where = " at index " + std::to_string(i);
    if (!item.is_number()) {
      return keyError(source, key, std::string(kThreeNumbers) + describe(item) + where);
    }
    out[static_cast<int>(i)] = item.get<double>();
    if (!std::isfinite(out[static_cast<int>(i)])) {
      return keyError(source, key, std::string(kThreeNumbers) + describe(item) + where);
    }
  }
  return out;
}

Result<Mat3> readMat3(const Json& v, std::string_view source, const std::string& key) {
  constexpr std::string_view kRows = "expected 3 rows of 3 finite numbers, found ";
  if (!v.is_array()) return keyError(source, key, std::string(kRows) + describe(v));
  if (v.size() != 3) {
    return keyError(source, key, std::string(kRows) + std::to_string(v.size()) +
                                        (v.size() == 1 ? " row" : " rows"));
  }
  Mat3 out;
  for (std::size_t r = 0; r < 3; ++r) {
    auto row = readVec3(v[r], source, key + "[" + std::to_string(r) + "]");
    if (!row) return row.error();
    out.row(static_cast<int>(r)) = row->transpose();
  }
  return out;
}

Result<double> readFiniteNumber(const Json& v, std::string_view source, const std::string& key,
                                std::string_view what) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0.0) {
    return keyError(source, key, "expected " + std::string(what) + ", found " + describe(v));
  }
  return v.get<double>();
}

Result<SensorCalibration> readSensor(const Json& entry, std::string_view source,
                                     const std::string& name) {
  constexpr std::string_view kPairs = R"(expected "O" and "S", or "K" and "b")";
  if (!entry.is_object()) {
    return keyError(source, name,
                    R"(expected an object with "O" and "S", or "K" and "b", found )" +
                        describe(entry));
  }
  SensorCalibration sensor;
  std::optional<Vec3> O, S, b;
  std::optional<Mat3> K;
  for (const auto& [key, value] : entry.items()) {
    const std::string path = name + "." + key;
    if (key == "O" || key == "S" || key == "b") {
      auto v = readVec3(value, source, path);
      if (!v) return v.error();
      for (int k = 0; k < 3; ++k) {
        if ((*v)[k] != 0.0) continue;
        if (key == "O") {
          return keyError(source, path,
                          "expected non-zero numbers (Vcc/O is the zero-level voltage), found 0 "
                          "at index " + std::to_string(k));
        }
        if (key == "S") {
          return keyError(source, path,
                          "the model is not invertible: S is 0 at index " + std::to_string(k));
        }
      }
      (key == "O" ? O : key == "S" ? S : b) = *v;
    } else if (key == "K") {
      auto m = readMat3(value, source, path);
      if (!m) return m.error();
      K = *m;
    } else if (key == "reference_norm") {
      auto r = readFiniteNumber(value, source, path, "a positive finite number");
      if (!r) return r.error();
      sensor.reference_norm = *r;
    } else if (key == "method") {
      if (!value.is_string()) {
        return keyError(source, path, "expected a text, found " + describe(value));
      }
      const std::string word = value.get<std::string>();
      sensor.method = parseCalibrationMethod(word);
      if (!sensor.method) sensor.other_method = word;
    } else {
      sensor.extra.emplace_back(key, value.dump());
    }
  }
  const bool has_eq3 = O && S;
  const bool has_linear = K && b;
  if (!has_eq3 && !has_linear) {
    std::string found;
    for (const char* k : {"O", "S", "K", "b"}) {
      if (entry.contains(k)) found += std::string(found.empty() ? "" : " and ") + '"' + k + '"';
    }
    return keyError(source, name, std::string(kPairs) + ", found " +
                                      (found.empty() ? "none of them" : "only " + found));
  }
  // A lone half of the pair that is not used is kept verbatim rather than dropped.
  for (const char* k : {"O", "S", "K", "b"}) {
    const bool used = (k[0] == 'O' || k[0] == 'S') ? has_eq3 : has_linear;
    if (!used && entry.contains(k)) sensor.extra.emplace_back(k, entry.at(k).dump());
  }
  if (has_eq3) {
    DiagonalModel d;
    d.O = *O;
    d.S = *S;
    sensor.eq3 = d;
  }
  if (has_linear) {
    sensor.model.K = *K;
    sensor.model.b = *b;
    std::string why;
    if (!sensor.model.isValid(&why)) {
      return keyError(source, name + ".K", "the matrix is not invertible");
    }
  } else {
    sensor.model = toLinear(*sensor.eq3);
  }
  return sensor;
}

Result<Calibration> calibrationFromJson(const Json& root, std::string_view source) {
  if (!root.is_object()) {
    Error e = Error::input("expected a JSON object (a geste-calibration file), found " +
                           describe(root));
    e.file = std::string(source);
    return e;
  }
  // format and version first, whatever their place in the file: a wrong file should be told
  // it is not a calibration, not that its first key is odd.
  const auto format = root.find("format");
  if (format == root.end()) {
    return keyError(source, "format", R"(expected "geste-calibration", found no "format" key )"
                                      "(not a calibration file?)");
  }
  if (!format->is_string() || format->get_ref<const std::string&>() != kFormat) {
    return keyError(source, "format",
                    R"(expected "geste-calibration", found )" + describe(*format));
  }
  const auto version = root.find("version");
  if (version == root.end()) {
    return keyError(source, "version", R"(expected 1, found no "version" key)");
  }
  if (!version->is_number() || version->get<double>() != kVersion) {
    std::string found = describe(*version);
    if (version->is_number() && version->get<double>() > kVersion) {
      found += " (written by a newer version of Geste?)";
    }
    return keyError(source, "version", "expected 1, found " + found);
  }

  Calibration calibration;
  for (const auto& [key, value] : root.items()) {
    if (key == "format" || key == "version") continue;
    if (key == "vcc") {
      auto v = readFiniteNumber(value, source, key, "a positive finite number of volts");
      if (!v) return v.error();
      calibration.vcc_V = *v;
    } else if (key == "accelerometer" || key == "magnetometer") {
      auto sensor = readSensor(value, source, key);
      if (!sensor) return sensor.error();
      (key == "accelerometer" ? calibration.accelerometer : calibration.magnetometer) =
          std::move(*sensor);
    } else {
      calibration.extra.emplace_back(key, value.dump());
    }
  }
  if (!calibration.accelerometer && !calibration.magnetometer) {
    Error e = Error::input(
        R"(expected an "accelerometer" or a "magnetometer" entry, found neither)");
    e.file = std::string(source);
    return e;
  }
  return calibration;
}

}  // namespace

Result<Calibration> parseCalibrationJson(std::string_view text, std::string_view source_name) {
  auto root = parseJsonText(text, source_name);
  if (!root) return root.error();
  return calibrationFromJson(*root, source_name);
}

Result<Calibration> readCalibrationFile(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    return Error::io(path, "is " + std::to_string(size) +
                               " bytes: too large for a calibration file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error::io(path, std::string("cannot read: ") + std::strerror(errno));
  return parseCalibrationJson(text, path);
}

std::string extraString(const ExtraJson& extra, std::string_view key) {
  for (const auto& [k, raw] : extra) {
    if (k != key) continue;
    const Json j = Json::parse(raw, nullptr, /*allow_exceptions=*/false);
    if (j.is_string()) return j.get<std::string>();
  }
  return {};
}

}  // namespace geste
