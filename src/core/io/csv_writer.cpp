#include "core/io/csv_writer.h"

#include <charconv>
#include <cmath>

#include "core/io/atomic_file.h"
#include "core/io/cell_parse.h"
#include "core/io/datetime_parse.h"

namespace geste::io {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;

void appendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip, no locale
  out.append(buf, r.ptr);
}

std::string oneLine(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

}  // namespace

std::string csvHeaderCell(const std::string& name) {
  const char* b = name.data();
  const char* e = b + name.size();
  double number = 0.0;
  DateTimeValue datetime;
  // A name that reads as a number or a date-time is quoted, or the header would look like a
  // (damaged) data row to a reader.
  const bool looks_like_data = !name.empty() && (parseNumberPrefix(b, e, '.', number) == e ||
                                                 parseDateTime(b, e, ".", datetime) == e);
  const bool quote = looks_like_data || name.find_first_of(",\"\r\n") != std::string::npos ||
                     (!name.empty() && (name.front() == ' ' || name.back() == ' '));
  if (!quote) return name;
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

Status writeCsv(const std::string& path, const TimeBase& time,
                const std::vector<CsvColumn>& columns, const CsvWriteOptions& options) {
  const std::size_t rows = time.size();
  // Everything a user could get wrong is checked before the file is created.
  for (const CsvColumn& column : columns) {
    if (column.values.size() != rows) {
      Error e = Error::processing("column \"" + column.name + "\" has " +
                                  std::to_string(column.values.size()) + " values for " +
                                  std::to_string(rows) + " time samples");
      e.file = path;
      return e;
    }
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(column.values[i])) {
        Error e = Error::processing("column \"" + column.name + "\", row " + std::to_string(i + 1) +
                                    ", is " + (std::isnan(column.values[i]) ? "NaN" : "infinite") +
                                    "; a CSV file holds finite numbers only");
        e.file = path;
        return e;
      }
    }
  }
  const bool explicit_times = !time.isUniform();
  double previous = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = explicit_times ? time.explicitTimesS()[i] : time.at(i);
    // A start so large that start + i / rate rounds to the previous time would write a
    // time_s column no reader can take for time.
    if (!std::isfinite(t) || (i > 0 && !(t > previous))) {
      Error e =
          Error::processing("time sample " + std::to_string(i + 1) + " (" + std::to_string(t) +
                            " s) is not finite or not after the previous one");
      e.file = path;
      return e;
    }
    previous = t;
  }

  auto created = AtomicFile::create(path);
  if (!created) return created.error();
  AtomicFile& file = **created;
  std::string buffer;
  buffer.reserve(kFlushBytes + 4096);
  for (const auto& [key, value] : options.metadata) {
    buffer += "# " + oneLine(key) + ": " + oneLine(value) + '\n';
  }
  buffer += "time_s";
  for (const CsvColumn& column : columns) {
    buffer += ',';
    buffer += csvHeaderCell(oneLine(column.name));
  }
  buffer += '\n';
  if (!reportProgress(options.progress, 0.0)) return Error::cancelled();
  for (std::size_t i = 0; i < rows; ++i) {
    appendNumber(buffer, explicit_times ? time.explicitTimesS()[i] : time.at(i));
    for (const CsvColumn& column : columns) {
      buffer += ',';
      appendNumber(buffer, column.values[i]);
    }
    buffer += '\n';
    if (buffer.size() >= kFlushBytes) {
      if (Status s = file.write(buffer); !s) return s;
      buffer.clear();
      if (!reportProgress(options.progress,
                          static_cast<double>(i + 1) / static_cast<double>(rows))) {
        return Error::cancelled();  // ~AtomicFile removes the temporary
      }
    }
  }
  if (Status s = file.write(buffer); !s) return s;
  // The last chance to cancel is before the rename: after it the file is whole and stays.
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
  return file.commit();
}

Status writeSessionCsv(const std::string& path, const Session& session,
                       const CsvWriteOptions& options) {
  std::vector<CsvColumn> columns;
  columns.reserve(session.channels.size());
  for (const Channel& c : session.channels) {
    columns.push_back({c.unit.empty() ? c.name : c.name + " (" + c.unit + ")", c.values});
  }
  return writeCsv(path, session.time, columns, options);
}

}  // namespace geste::io
