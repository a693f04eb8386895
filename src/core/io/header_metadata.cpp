#include "core/io/header_metadata.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/io/number_parse.h"
#include "core/model/channel_names.h"

namespace geste::io {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == ';' || s.back() == ','))
    s.remove_suffix(1);
  return s;
}

std::string_view trimKey(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

enum class RateKind { kNone, kRate, kInterval };

// What a key names, from its folded letters: "Sample Rate (Hz)" -> samplerate(hz) -> a rate.
RateKind rateKind(std::string_view key_utf8) {
  static const std::array<std::string_view, 14> kRateKeys = {"samplerate",
                                                             "samplingrate",
                                                             "samplingfrequency",
                                                             "samplefrequency",
                                                             "rate",
                                                             "fs",
                                                             "samplespersecond",
                                                             "scanrate",
                                                             "frequencedechantillonnage",
                                                             "tauxdechantillonnage",
                                                             "cadencedechantillonnage",
                                                             "frequence",
                                                             "abtastrate",
                                                             "abtastfrequenz"};
  static const std::array<std::string_view, 10> kIntervalKeys = {"dt",
                                                                 "deltax",
                                                                 "deltat",
                                                                 "sampleinterval",
                                                                 "samplinginterval",
                                                                 "samplingperiod",
                                                                 "sampleperiod",
                                                                 "periodedechantillonnage",
                                                                 "intervalledechantillonnage",
                                                                 "pas"};
  // Compared without the unit: "Sample Rate (Hz)" -> "samplerate".
  const std::string base = foldKey(key_utf8.substr(0, key_utf8.find_first_of("([")));
  if (std::find(kRateKeys.begin(), kRateKeys.end(), base) != kRateKeys.end())
    return RateKind::kRate;
  if (std::find(kIntervalKeys.begin(), kIntervalKeys.end(), base) != kIntervalKeys.end()) {
    return RateKind::kInterval;
  }
  return RateKind::kNone;
}

// Seconds per unit of an interval, or rate units in Hz per unit.
std::optional<double> rateUnitHz(std::string_view unit) {
  const std::string u = foldKey(unit);
  if (u.empty() || u == "hz" || u == "ss" || u == "sampless" || u == "echs") return 1.0;
  if (u == "khz" || u == "kss") return 1e3;
  if (u == "mhz" && unit.find('M') != std::string_view::npos) return 1e6;
  return std::nullopt;
}

std::optional<double> parseValue(std::string_view text, char decimal) {
  text = trimKey(text);
  // The first field only: "0.005\t0.005" (one per channel) or "200 Hz".
  const auto end = text.find_first_of(" \t;");
  std::string_view number = text.substr(0, end);
  for (const char sep : {decimal, decimal == '.' ? ',' : '.'}) {
    const ParsedNumber p = parseNumber(number, sep);
    if (p.status == NumberStatus::kOk) return p.value;
  }
  return std::nullopt;
}

std::string_view unitAfterValue(std::string_view text) {
  text = trimKey(text);
  const auto space = text.find(' ');
  if (space == std::string_view::npos) return {};
  return trimKey(text.substr(space + 1));
}

}  // namespace

std::pair<std::string, std::string> parseMetadataLine(std::string_view line, char delimiter,
                                                      TextEncoding encoding) {
  std::string_view s = trimKey(line);
  bool comment = false;
  if (!s.empty() && s.front() == '#') {
    comment = true;
    s = trimKey(s.substr(1));
  }
  std::size_t split = std::string_view::npos;
  std::size_t split_len = 1;
  if (!comment && delimiter != ' ') split = s.find(delimiter);
  if (split == std::string_view::npos) split = s.find('\t');
  if (split == std::string_view::npos) split = s.find(':');
  if (split == std::string_view::npos) split = s.find('=');
  if (split == std::string_view::npos && delimiter != ' ' && comment) split = s.find(delimiter);
  if (split == std::string_view::npos && delimiter == ' ') {
    // A space-aligned header: "Sample Rate (Hz)    200".
    if (const auto run = s.find("  "); run != std::string_view::npos) {
      split = run;
      split_len = s.find_first_not_of(' ', run) - run;
    }
  }
  if (split == std::string_view::npos) return {toUtf8(trim(s), encoding), std::string()};
  std::string_view key = trimKey(s.substr(0, split));
  std::string_view value = trim(s.substr(split + split_len));
  // "Start Time: 10:31:12" keeps its colons; a key/value split on ':' stops at the first.
  if (key.size() >= 2 && key.front() == '"' && key.back() == '"')
    key = key.substr(1, key.size() - 2);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
    value = value.substr(1, value.size() - 2);
  return {toUtf8(key, encoding), toUtf8(value, encoding)};
}

std::optional<HeaderRate> headerSampleRate(
    const std::vector<std::pair<std::string, std::string>>& metadata, char decimal) {
  for (const auto& [whole_key, whole_value] : metadata) {
    std::string_view key = whole_key;
    std::string_view value = whole_value;
    if (value.empty()) {
      // "Sample Rate 200": the number is the key's last word.
      const auto space = key.rfind(' ');
      if (space == std::string_view::npos) continue;
      value = key.substr(space + 1);
      key = trimKey(key.substr(0, space));
    }
    const RateKind kind = rateKind(key);
    if (kind == RateKind::kNone) continue;
    const auto number = parseValue(value, decimal);
    if (!number || !(*number > 0.0) || !std::isfinite(*number)) continue;
    std::string unit = unitInHeader(key);
    if (unit.empty()) unit = std::string(unitAfterValue(value));
    double rate = 0.0;
    if (kind == RateKind::kRate) {
      const auto scale = rateUnitHz(unit);
      if (!scale) continue;
      rate = *number * *scale;
    } else {
      const auto seconds = unit.empty() ? std::optional<double>(1.0) : timeUnitSeconds(unit);
      if (!seconds) continue;
      rate = 1.0 / (*number * *seconds);
    }
    // Outside this range a "rate" is not one a logger was set to (and 1/rate may overflow).
    if (rate >= kMinRateHz && rate <= kMaxRateHz) return HeaderRate{rate, whole_key};
  }
  return std::nullopt;
}

std::optional<double> timeUnitSeconds(std::string_view unit) {
  if (unit == "s" || unit == "sec" || unit == "secs" || unit == "seconds" || unit == "second" ||
      unit == "S")
    return 1.0;
  if (unit == "ms" || unit == "msec") return 1e-3;
  if (unit == "us" || unit == "\xC2\xB5s" || unit == "\xCE\xBCs" || unit == "usec") return 1e-6;
  if (unit == "ns") return 1e-9;
  if (unit == "min" || unit == "mn") return 60.0;
  if (unit == "h") return 3600.0;
  return std::nullopt;
}

}  // namespace geste::io
