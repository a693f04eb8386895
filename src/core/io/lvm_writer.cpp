#include "core/io/lvm_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/write_stamp.h"
#include "core/io/ni_text_writer.h"

namespace geste::io {
namespace {

std::string twoDigits(int v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d", v);
  return buf;
}

// A header cell must not hold the separator or a line break.
std::string cleanCell(std::string text) {
  for (char& c : text) {
    if (c == '\t' || c == '\r' || c == '\n') c = ' ';
  }
  return text;
}

// One segment-header line: the key then the same value for every channel.
std::string perChannel(const char* key, const std::string& value, std::size_t channels) {
  std::string line = key;
  for (std::size_t c = 0; c < channels; ++c) line += '\t' + value;
  return line + '\n';
}

}  // namespace

bool LvmWriteOptions::isValid(std::string* why) const { return writeStampIsValid(*this, why); }

std::string lvmHeader(std::span<const Channel> channels, double rate_hz,
                      const LvmWriteOptions& o) {
  const std::string date =
      std::to_string(o.year) + "/" + twoDigits(o.month) + "/" + twoDigits(o.day);
  char ms[8];
  std::snprintf(ms, sizeof ms, "%03d", o.millisecond);
  const std::string time =
      twoDigits(o.hour) + ":" + twoDigits(o.minute) + ":" + twoDigits(o.second) + "." + ms;
  char delta[40];
  const auto r = std::to_chars(delta, delta + sizeof delta, 1.0 / rate_hz,
                               std::chars_format::scientific);
  std::string delta_x(delta, r.ptr);
  for (char& c : delta_x) c = c == 'e' ? 'E' : c;
  const std::size_t n = channels.size();

  std::string h;
  h += "LabVIEW Measurement\t\n";
  h += "Writer_Version\t2\n";
  h += "Reader_Version\t2\n";
  h += "Separator\tTab\n";
  h += "Decimal_Separator\t.\n";
  h += "Multi_Headings\tNo\n";
  h += "X_Columns\tOne\n";
  h += "Time_Pref\tRelative\n";
  h += "Operator\t" + cleanCell(o.operator_name) + "\n";
  h += "Date\t" + date + "\n";
  h += "Time\t" + time + "\n";
  h += "***End_of_Header***\t\n";
  h += "\t\n";
  h += "Channels\t" + std::to_string(n) + std::string(n > 0 ? n - 1 : 0, '\t') + "\n";
  h += perChannel("Samples", "", n);
  h += perChannel("Date", date, n);
  h += perChannel("Time", time, n);
  std::string units = "Y_Unit_Label";
  for (const Channel& c : channels) units += '\t' + cleanCell(c.unit.empty() ? "V" : c.unit);
  h += units + '\n';
  h += perChannel("X_Dimension", "Time", n);
  h += perChannel("X0", "0.0000000000000000E+0", n);
  h += perChannel("Delta_X", delta_x, n);
  h += "***End_of_Header***" + std::string(n, '\t') + "\n";
  h += "X_Value";
  for (const Channel& c : channels) h += '\t' + niTextColumnHeader(c);
  h += "\tComment\n";
  return h;
}

void appendLvmRow(std::string& out, double time_s, std::span<const double> values,
                  const LvmWriteOptions& o) {
  appendFixedNumber(out, time_s, o.time_decimals, '.');
  for (double v : values) {
    out += '\t';
    appendFixedNumber(out, v, o.value_decimals, '.');
  }
  out += '\n';
}

Status writeLvm(const Session& session, const std::string& path, const LvmWriteOptions& o) {
  std::string why;
  if (!o.isValid(&why)) return Error::usage(why);
  const std::size_t rows = session.rows();
  for (const Channel& ch : session.channels) {
    if (ch.values.size() != rows) {
      return Error::processing("channel " + ch.name + " has " + std::to_string(ch.values.size()) +
                               " values for " + std::to_string(rows) + " times");
    }
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(ch.values[i])) {
        return Error::processing("channel " + ch.name + ", row " + std::to_string(i + 1) +
                                 ": the value is not a finite number");
      }
    }
  }
  const double step = session.time.meanStepS();
  const double rate = session.time.rateHz().value_or(step > 0.0 ? 1.0 / step : 0.0);
  if (!(rate > 0.0)) return Error::processing("an LVM file needs a sample rate (Delta_X)");
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  std::string buf = lvmHeader(session.channels, rate, o);
  std::vector<double> row(session.channels.size());
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = session.channels[c].values[i];
    appendLvmRow(buf, session.time.at(i), row, o);
    if (buf.size() > (1u << 16)) {
      if (Status st = (*file)->write(buf); !st) return st;
      buf.clear();
    }
  }
  if (Status st = (*file)->write(buf); !st) return st;
  return (*file)->commit();
}

}  // namespace geste::io
