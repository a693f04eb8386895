#include "core/io/ni_text_writer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/write_stamp.h"

namespace geste::io {

bool NiTextWriteOptions::isValid(std::string* why) const { return writeStampIsValid(*this, why); }

namespace {

// Code points of Windows-1252 bytes 0x80..0x9F (0 = unassigned).
constexpr std::array<char32_t, 32> kCp1252High = {
    0x20AC, 0, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160,
    0x2039, 0x0152, 0, 0x017D, 0, 0, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022,
    0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0, 0x017E, 0x0178};

char encodeCp1252(char32_t cp) {
  if (cp < 0x80 || (cp >= 0xA0 && cp <= 0xFF)) return static_cast<char>(cp);
  for (std::size_t i = 0; i < kCp1252High.size(); ++i) {
    if (kCp1252High[i] == cp && cp != 0) return static_cast<char>(0x80 + i);
  }
  return '?';
}

// A header cell must not contain the separators of the format.
std::string cleanCell(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == '\t' || c == '\r' || c == '\n') c = ' ';
  }
  return out;
}

struct Style {
  char decimal;
  const char* eol;
  bool cp1252;
};

// Fixed notation through std::to_chars (never the locale); "-0.000" becomes "0.000".
void appendNumber(std::string& out, double value, int decimals, char decimal) {
  char buf[64];
  const auto r = decimals < 0 ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                              : std::to_chars(buf, buf + sizeof buf, value,
                                              std::chars_format::fixed, decimals);
  const char* first = buf;
  if (*first == '-') {
    bool all_zero = true;
    for (const char* p = first + 1; p < r.ptr; ++p) {
      if (*p >= '1' && *p <= '9') all_zero = false;
    }
    if (all_zero) ++first;
  }
  const std::size_t start = out.size();
  out.append(first, static_cast<std::size_t>(r.ptr - first));
  if (decimal != '.') {
    for (std::size_t i = start; i < out.size(); ++i) {
      if (out[i] == '.') out[i] = decimal;
    }
  }
}

std::string twoDigits(int v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d", v);
  return buf;
}

}  // namespace

void appendFixedNumber(std::string& out, double value, int decimals, char decimal) {
  appendNumber(out, value, decimals, decimal);
}

std::string utf8ToWindows1252(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    char32_t cp = 0;
    if (c < 0x80) { n = 1; cp = c; }
    else if (c >= 0xC2 && c <= 0xDF) { n = 2; cp = c & 0x1F; }
    else if (c >= 0xE0 && c <= 0xEF) { n = 3; cp = c & 0x0F; }
    else if (c >= 0xF0 && c <= 0xF4) { n = 4; cp = c & 0x07; }
    bool valid = n > 0 && i + n <= s.size();
    for (std::size_t k = 1; valid && k < n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) valid = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (!valid) {
      out += '?';
      ++i;
      continue;
    }
    out += encodeCp1252(cp);
    i += n;
  }
  return out;
}

std::string niTextColumnHeader(const Channel& channel) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 7> kDisplay = {{
      {"ax", "Ax"}, {"ay", "Ay"}, {"az", "Az"}, {"hx", "Hx"}, {"hy", "Hy"}, {"hz", "Hz"},
      {"vcc", "Vcc"}}};
  std::string name = channel.name;
  for (const auto& [canonical, display] : kDisplay) {
    if (channel.name == canonical) name = std::string(display);
  }
  if (name.empty()) name = channel.source_name;
  if (!channel.unit.empty()) name += " (" + channel.unit + ")";
  return cleanCell(name);
}

namespace {

Style styleOf(const NiTextWriteOptions& options) {
  const bool fr = options.variant == NiTextVariant::kFrench;
  return Style{fr ? ',' : '.', fr ? "\r\n" : "\n", fr};
}

}  // namespace

std::string niTextHeader(std::span<const Channel> channels, double rate_hz,
                         const NiTextWriteOptions& options) {
  const bool fr = options.variant == NiTextVariant::kFrench;
  const Style style = styleOf(options);
  auto text = [&](std::string_view utf8) {
    return style.cp1252 ? utf8ToWindows1252(utf8) : std::string(utf8);
  };

  std::string task = options.task_name.empty() ? (fr ? "Simulateur Geste" : "Geste simulator")
                                               : cleanCell(options.task_name);
  std::string date = fr ? twoDigits(options.day) + "/" + twoDigits(options.month) + "/" +
                              std::to_string(options.year)
                        : std::to_string(options.year) + "-" + twoDigits(options.month) + "-" +
                              twoDigits(options.day);
  char ms[8];
  std::snprintf(ms, sizeof ms, "%03d", options.millisecond);
  std::string start = twoDigits(options.hour) + ":" + twoDigits(options.minute) + ":" +
                      twoDigits(options.second) + style.decimal + ms;
  std::string rate;
  appendNumber(rate, rate_hz, -1, style.decimal);

  std::string head;
  head += text(fr ? "Nom de la tâche" : "Task Name") + '\t' + text(task) + style.eol;
  head += "Date\t" + date + style.eol;
  head += text(fr ? "Heure de début" : "Start Time") + '\t' + start + style.eol;
  head += text(fr ? "Fréquence d'échantillonnage (Hz)" : "Sample Rate (Hz)") + '\t' + rate +
          style.eol;
  head += text(fr ? "Voies" : "Channels") + '\t' + std::to_string(channels.size()) + style.eol;
  head += style.eol;
  head += text(fr ? "Temps (s)" : "Time (s)");
  for (const Channel& ch : channels) head += '\t' + text(niTextColumnHeader(ch));
  head += style.eol;
  return head;
}

void appendNiTextRow(std::string& out, double time_s, std::span<const double> values,
                     const NiTextWriteOptions& options) {
  const Style style = styleOf(options);
  appendNumber(out, time_s, options.time_decimals, style.decimal);
  for (const double v : values) {
    out += '\t';
    appendNumber(out, v, options.value_decimals, style.decimal);
  }
  out += style.eol;
}

Status writeNiTextChunks(const Session& session, const NiTextWriteOptions& options,
                         const std::function<Status(std::string_view)>& sink) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const std::size_t rows = session.rows();
  for (const Channel& ch : session.channels) {
    if (ch.values.size() != rows) {
      return Error::processing("channel " + ch.name + " has " + std::to_string(ch.values.size()) +
                               " values for " + std::to_string(rows) + " times");
    }
  }
  const double step = session.time.meanStepS();
  const double rate = session.time.rateHz().value_or(step > 0.0 ? 1.0 / step : 0.0);
  if (Status st = sink(niTextHeader(session.channels, rate, options)); !st) return st;

  std::string buf;
  std::vector<double> row(session.channels.size());
  const std::size_t progress_every = std::max<std::size_t>(1, rows / 100);
  for (std::size_t i = 0; i < rows; ++i) {
    if (i % progress_every == 0 &&
        !reportProgress(options.progress, static_cast<double>(i) / static_cast<double>(rows))) {
      return Error::cancelled();
    }
    for (std::size_t c = 0; c < session.channels.size(); ++c) {
      const Channel& ch = session.channels[c];
      const double v = ch.values[i];
      if (!std::isfinite(v)) {
        return Error::processing("channel " + ch.name + ", row " + std::to_string(i + 1) +
                                 ": the value is not a finite number");
      }
      row[c] = v;
    }
    appendNiTextRow(buf, session.time.at(i), row, options);
    if (buf.size() > (1u << 16)) {
      if (Status st = sink(buf); !st) return st;
      buf.clear();
    }
  }
  if (Status st = sink(buf); !st) return st;
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
  return {};
}

Status writeNiText(const Session& session, std::ostream& out, const NiTextWriteOptions& options) {
  Status st = writeNiTextChunks(session, options, [&out](std::string_view bytes) -> Status {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) return Error::io("", "the output stream failed");
    return {};
  });
  return st;
}

Status writeNiText(const Session& session, const std::string& path,
                   const NiTextWriteOptions& options) {
  // Validate first: a usage error must not even create the temporary.
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  AtomicFile& f = **file;
  if (Status st = writeNiTextChunks(session, options,
                                    [&f](std::string_view bytes) { return f.write(bytes); });
      !st) {
    return st;  // the AtomicFile's destructor removes the temporary
  }
  return f.commit();
}

}  // namespace geste::io
