#include "core/io/csv_dialect_writer.h"

#include <charconv>
#include <cmath>

#include "core/io/atomic_file.h"

namespace geste::io {
namespace {

constexpr std::size_t kFlushBytes = 1 << 20;
constexpr char kBom[] = "\xEF\xBB\xBF";

void appendNumber(std::string& out, double v, char decimal_separator) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip, no locale
  if (decimal_separator != '.') {
    for (char* p = buf; p != r.ptr; ++p) {
      if (*p == '.') *p = decimal_separator;
    }
  }
  out.append(buf, r.ptr);
}

std::string oneLine(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// writeCsv's checks, with its messages: everything is refused before the file is created.
Status checkTable(const std::string& path, const TimeBase& time,
                  const std::vector<CsvColumn>& columns) {
  const std::size_t rows = time.size();
  for (const CsvColumn& column : columns) {
    if (column.values.size() != rows) {
      return atPath(Error::processing("column \"" + column.name + "\" has " +
                                      std::to_string(column.values.size()) + " values for " +
                                      std::to_string(rows) + " time samples"),
                    path);
    }
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(column.values[i])) {
        return atPath(Error::processing("column \"" + column.name + "\", row " +
                                        std::to_string(i + 1) + ", is " +
                                        (std::isnan(column.values[i]) ? "NaN" : "infinite") +
                                        "; a CSV file holds finite numbers only"),
                      path);
      }
    }
  }
  double previous = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = time.at(i);
    if (!std::isfinite(t) || (i > 0 && !(t > previous))) {
      return atPath(
          Error::processing("time sample " + std::to_string(i + 1) + " (" + std::to_string(t) +
                            " s) is not finite or not after the previous one"),
          path);
    }
    previous = t;
  }
  return {};
}

}  // namespace

bool CsvDialect::isStandard() const { return *this == standardCsvDialect(); }

bool CsvDialect::isValid(std::string* why) const {
  const auto fail = [why](const char* reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (delimiter != ',' && delimiter != ';' && delimiter != '\t') {
    return fail("the delimiter must be a comma, a semicolon or a tab");
  }
  if (decimal_separator != '.' && decimal_separator != ',') {
    return fail("the decimal separator must be a point or a comma");
  }
  if (delimiter == decimal_separator) {
    return fail("the delimiter and the decimal separator must differ");
  }
  return true;
}

CsvDialect standardCsvDialect() { return CsvDialect{}; }

CsvDialect frenchExcelCsvDialect() {
  return CsvDialect{.delimiter = ';', .decimal_separator = ',', .utf8_bom = true};
}

std::string csvHeaderCellInDialect(const std::string& name, const CsvDialect& dialect) {
  const std::string cell = csvHeaderCell(name);
  if (cell != name) return cell;  // already quoted
  return name.find(dialect.delimiter) != std::string::npos ? quoted(name) : name;
}

Status writeCsvInDialect(const std::string& path, const TimeBase& time,
                         const std::vector<CsvColumn>& columns, const CsvDialect& dialect,
                         const CsvWriteOptions& options) {
  if (std::string why; !dialect.isValid(&why)) return atPath(Error::usage(why), path);
  if (dialect.isStandard()) return writeCsv(path, time, columns, options);
  if (Status s = checkTable(path, time, columns); !s) return s;

  auto created = AtomicFile::create(path);
  if (!created) return created.error();
  AtomicFile& file = **created;
  std::string buffer;
  buffer.reserve(kFlushBytes + 4096);
  if (dialect.utf8_bom) buffer += kBom;
  for (const auto& [key, value] : options.metadata) {
    buffer += "# " + oneLine(key) + ": " + oneLine(value) + '\n';
  }
  buffer += "time_s";
  for (const CsvColumn& column : columns) {
    buffer += dialect.delimiter;
    buffer += csvHeaderCellInDialect(oneLine(column.name), dialect);
  }
  buffer += '\n';
  if (!reportProgress(options.progress, 0.0)) return Error::cancelled();
  const std::size_t rows = time.size();
  for (std::size_t i = 0; i < rows; ++i) {
    appendNumber(buffer, time.at(i), dialect.decimal_separator);
    for (const CsvColumn& column : columns) {
      buffer += dialect.delimiter;
      appendNumber(buffer, column.values[i], dialect.decimal_separator);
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
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
  return file.commit();
}

}  // namespace geste::io
