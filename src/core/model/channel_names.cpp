#include "core/model/channel_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>

#include "core/model/session.h"

namespace geste {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Drops a trailing "(unit)" or "[unit]".
std::string_view withoutUnit(std::string_view s) {
  s = trim(s);
  if (!s.empty() && (s.back() == ')' || s.back() == ']')) {
    const char open = s.back() == ')' ? '(' : '[';
    const auto pos = s.rfind(open);
    if (pos != std::string_view::npos && pos > 0) s = trim(s.substr(0, pos));
  }
  return s;
}

// Lower-case ASCII letters and digits only: "Acc_X" -> "accx", "Dev1/ai0" -> "dev1ai0".
std::string squeeze(std::string_view s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) && u < 0x80) out += static_cast<char>(std::tolower(u));
  }
  return out;
}

}  // namespace

std::string unitInHeader(std::string_view header) {
  std::string_view s = trim(header);
  if (s.empty() || (s.back() != ')' && s.back() != ']')) return {};
  const char open = s.back() == ')' ? '(' : '[';
  const auto pos = s.rfind(open);
  if (pos == std::string_view::npos || pos == 0) return {};
  return std::string(trim(s.substr(pos + 1, s.size() - pos - 2)));
}

std::optional<std::string> recogniseChannelName(std::string_view header) {
  std::string_view base = withoutUnit(header);
  // "Dev1/Ax" -> "Ax": the part after the last '/' names the channel. A bare "ai0" stays
  // unrecognised, as it should (it says which input, not which axis).
  if (const auto slash = base.rfind('/'); slash != std::string_view::npos) {
    base = base.substr(slash + 1);
  }
  const std::string s = squeeze(base);
  if (s.empty()) return std::nullopt;

  static const std::array<std::string_view, 8> kVccNames = {
      "vcc", "vdd", "supply", "vsupply", "supplyvoltage", "alim", "alimentation", "vs"};
  if (std::find(kVccNames.begin(), kVccNames.end(), s) != kVccNames.end()) return "vcc";

  const char axis = s.back();
  if (axis != 'x' && axis != 'y' && axis != 'z') return std::nullopt;
  const std::string_view stem = std::string_view(s).substr(0, s.size() - 1);
  // Not "g" for the accelerometer: gx/gy/gz are a gyroscope's channels in most IMU logs.
  static const std::array<std::string_view, 7> kAccStems = {
      "a", "acc", "accel", "accelero", "accelerometer", "acceleration", "ac"};
  static const std::array<std::string_view, 9> kMagStems = {
      "h", "m", "b", "mag", "magn", "magneto", "magnetometer", "field", "hc"};
  if (std::find(kAccStems.begin(), kAccStems.end(), stem) != kAccStems.end()) {
    return std::string("a") + axis;
  }
  if (std::find(kMagStems.begin(), kMagStems.end(), stem) != kMagStems.end()) {
    return std::string("h") + axis;
  }
  static const std::array<std::string_view, 8> kGyroStems = {
      "g", "gyr", "gyro", "gyroscope", "omega", "w", "angvel", "angularrate"};
  if (std::find(kGyroStems.begin(), kGyroStems.end(), stem) != kGyroStems.end()) {
    return std::string("g") + axis;
  }
  return std::nullopt;
}

bool isTimeHeader(std::string_view header) {
  const std::string s = squeeze(withoutUnit(header));
  static const std::array<std::string_view, 10> kTimeNames = {
      "t", "time", "times", "temps", "xvalue", "timestamp", "date", "datetime", "horodatage",
      "timesec"};
  return std::find(kTimeNames.begin(), kTimeNames.end(), s) != kTimeNames.end();
}

bool ColumnSpec::hasTime() const {
  return std::find(roles.begin(), roles.end(), "time") != roles.end();
}

std::size_t ColumnSpec::channelCount() const {
  return static_cast<std::size_t>(std::count_if(
      roles.begin(), roles.end(), [](const std::string& r) { return r != "time" && r != "-"; }));
}

Result<ColumnSpec> parseColumnSpec(std::string_view spec) {
  ColumnSpec out;
  std::set<std::string> seen;
  std::size_t position = 0;
  std::size_t begin = 0;
  while (true) {
    const auto end = spec.find(',', begin);
    const std::string_view item =
        trim(spec.substr(begin, end == std::string_view::npos ? spec.npos : end - begin));
    ++position;
    if (item.empty()) {
      return Error::usage("{columns}: item " + std::to_string(position) +
                          " is empty; expected a channel name, 'time' or '-'");
    }
    std::string role(item);
    if (role != "-") {
      if (!seen.insert(role).second) {
        return Error::usage("{columns}: item " + std::to_string(position) + " repeats '" + role +
                            "'; each channel (and 'time') may appear once");
      }
    }
    out.roles.push_back(std::move(role));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  if (out.channelCount() == 0) {
    return Error::usage("{columns}: '" + std::string(spec) + "' names no channel");
  }
  return out;
}

ChannelNaming nameChannels(const std::vector<std::string>& headers) {
  ChannelNaming out;
  const std::size_t n = headers.size();
  std::vector<std::optional<std::string>> recognised(n);
  std::size_t recognised_count = 0;
  bool any_header = false;
  for (std::size_t i = 0; i < n; ++i) {
    recognised[i] = recogniseChannelName(headers[i]);
    if (recognised[i]) ++recognised_count;
    if (!trim(headers[i]).empty()) any_header = true;
  }

  if (recognised_count == 0 && (n == 6 || n == 7)) {
    for (std::size_t i = 0; i < n; ++i) out.names.emplace_back(kMedallionChannels[i]);
    std::string order = "ax ay az hx hy hz";
    if (n == 7) order += " vcc";
    out.warnings.push_back(
        std::string(any_header ? "channel names not recognised" : "no channel names") +
        "; columns read in the medallion order " + order +
        " (use {columns} to say otherwise)");
    return out;
  }

  std::set<std::string> used;
  for (std::size_t i = 0; i < n; ++i) {
    std::string name;
    if (recognised[i] && !used.count(*recognised[i])) {
      name = *recognised[i];
    } else {
      const std::string_view own = trim(headers[i]);
      name = own.empty() ? "ch" + std::to_string(i + 1) : std::string(own);
    }
    if (used.count(name)) {
      std::string base = name;
      for (int k = 2; used.count(name); ++k) name = base + " " + std::to_string(k);
    }
    used.insert(name);
    out.names.push_back(std::move(name));
  }
  if (recognised_count > 0 && recognised_count < n) {
    out.warnings.push_back(std::to_string(n - recognised_count) + " of " + std::to_string(n) +
                           " channel names not recognised; kept as written");
  }
  return out;
}

}  // namespace geste
