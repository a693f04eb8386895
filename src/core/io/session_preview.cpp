#include "core/io/session_preview.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "core/io/cell_parse.h"
#include "core/io/column_plan.h"
#include "core/io/datetime_parse.h"
#include "core/io/delimited_reader.h"
#include "core/io/line_reader.h"
#include "core/io/lvm_parser.h"
#include "core/io/lvm_reader.h"
#include "core/io/text_sniffer.h"
#include "core/io/time_tracker.h"

namespace geste::io {
namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();


// nameChannels over the channel columns' headers: the warnings a read would give about names.
void judgeNames(const std::vector<std::string>& channel_headers, SessionPreview& preview) {
  ChannelNaming naming = nameChannels(channel_headers);
  preview.naming_warnings = std::move(naming.warnings);
  std::size_t recognised = 0;
  for (const std::string& h : channel_headers) recognised += recogniseChannelName(h).has_value();
  preview.order_guessed = recognised == 0 && !preview.naming_warnings.empty();
}

// --- Delimited text -----------------------------------------------------------------------

const char* fractionSeparators(char delimiter) { return delimiter == ',' ? "." : ".,"; }

// The rate the time column gives over the first rows, as the reader's TimeTracker decides it
// (preferring the header's rate when it fits); nullopt when irregular there.
class RateProbe {
 public:
  void add(double t_s, double quantum_s) {
    if (!ok_) return;
    ok_ = tracker_.add(t_s, quantum_s) == TimeTracker::Verdict::kOk;
  }
  std::optional<double> rate(std::optional<double> preferred_hz) {
    if (!ok_ || tracker_.count() < 2 || !tracker_.uniform()) return std::nullopt;
    std::vector<double> preferred;
    if (preferred_hz) preferred.push_back(*preferred_hz);
    const std::optional<TimeBase> base = tracker_.finish(preferred);
    return base ? base->rateHz() : std::nullopt;
  }

 private:
  TimeTracker tracker_;
  bool ok_ = true;
};

Result<SessionPreview> previewText(const std::string& path, const PreviewOptions& options) {
  auto layout = sniffTextLayout(path);
  if (!layout) return layout.error();
  auto plan = planColumns(*layout, ReadOptions{}, path);
  if (!plan) return plan.error();

  SessionPreview p;
  p.path = path;
  p.format = delimitedFormat(path, *layout);
  p.encoding = layout->encoding == TextEncoding::kUtf8 ? "UTF-8" : "Windows-1252";
  p.bom = layout->bom;
  p.delimiter = layout->delimiter;
  p.decimal = layout->decimal;
  p.first_data_line = layout->first_data_line;
  p.names_line = layout->names_line;
  p.metadata = layout->metadata;
  p.time_column = plan->time_column;
  p.time_unit_s = layout->time_unit_s;
  p.graph_export = layout->pairs;
  p.header_rate_hz = layout->header_rate_hz;
  p.header_rate_key = layout->header_rate_key;
  if (plan->time_column) {
    p.time_source = layout->time_named        ? TimeSource::kNamedColumn
                    : layout->first_is_datetime ? TimeSource::kDateTimes
                                                : TimeSource::kUniformFirst;
  }

  std::vector<std::string> channel_headers;
  p.columns.resize(layout->columns);
  for (std::size_t k = 0; k < layout->columns; ++k) {
    PreviewColumn& c = p.columns[k];
    if (k < layout->headers.size()) c.header = layout->headers[k];
    c.unit = unitInHeader(c.header);
    switch (plan->roles[k]) {
      case ColumnRole::kTime:
        c.role = "time";
        c.recognised = isTimeHeader(c.header);
        break;
      case ColumnRole::kChannel:
        c.role = plan->channels[plan->channel_of[k]].name;
        c.recognised = recogniseChannelName(c.header).has_value();
        channel_headers.push_back(c.header);
        break;
      case ColumnRole::kPairTime:
      case ColumnRole::kDrop:
        c.role = "-";
        break;
    }
  }
  judgeNames(channel_headers, p);

  // The first rows, split and parsed as the streaming reader does.
  auto opened = LineReader::open(path);
  if (!opened) return opened.error();
  LineReader& reader = **opened;
  std::string_view line;
  RateProbe probe;
  std::int64_t first_ns = 0;
  std::size_t data_rows = 0;
  const std::size_t want = std::max(options.max_rows, options.rate_rows);
  while (data_rows < want && reader.next(line)) {
    if (reader.lineNumber() < layout->first_data_line) continue;
    if (reader.lineNumber() == 1 && layout->bom) line.remove_prefix(kUtf8Bom.size());
    const std::vector<TextCell> cells = splitTextCells(line, layout->delimiter);
    if (cells.size() != layout->columns) break;  // the reader will say what is wrong there
    PreviewRow row;
    row.line = reader.lineNumber();
    row.values.assign(cells.size(), kNoValue);
    double quantum_s = 0.0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const char* b = cells[k].text.data();
      const char* e = b + cells[k].text.size();
      if (k == 0 && layout->first_is_datetime) {
        DateTimeValue dt;
        if (parseDateTime(b, e, fractionSeparators(layout->delimiter), dt) == e) {
          if (data_rows == 0) first_ns = dt.ns;
          row.values[0] = static_cast<double>(dt.ns - first_ns) * 1e-9;
          quantum_s = dt.quantum_s;
        }
      } else {
        double v = 0.0;
        if (parseNumberPrefix(b, e, layout->decimal, v) == e) row.values[k] = v;
        if (plan->time_column == k) {
          const NumberShape shape = numberShape(b, e, layout->decimal);
          quantum_s = k < layout->resolutions.size() ? layout->resolutions[k].quantum(shape) : 0.0;
        }
      }
      if (data_rows < options.max_rows) row.cells.push_back(toUtf8(cells[k].text, layout->encoding));
    }
    if (plan->time_column) {
      const double t = row.values[*plan->time_column];
      if (std::isnan(t)) break;
      const double unit = *plan->time_column == 0 && layout->first_is_datetime ? 1.0
                                                                               : layout->time_unit_s;
      probe.add(t * unit, quantum_s * unit);
    }
    if (data_rows < options.max_rows) p.rows.push_back(std::move(row));
    ++data_rows;
  }
  if (reader.hasError() && p.rows.empty()) return reader.error();

  if (plan->time_column) {
    p.rate_hz = probe.rate(layout->header_rate_hz);
  } else {
    p.rate_hz = layout->header_rate_hz;
    p.needs_rate = !layout->header_rate_hz;
  }
  return p;
}

// --- LabVIEW Measurement ------------------------------------------------------------------

Result<SessionPreview> previewLvm(const std::string& path, const PreviewOptions& options) {
  auto opened = LineReader::open(path);
  if (!opened) return opened.error();
  LineReader& reader = **opened;
  const ReadOptions read_options;
  lvm::Parser parser(path, read_options);

  SessionPreview p;
  p.path = path;
  p.format = SessionFormat::kLvm;
  std::vector<std::string> lines;  // the first max_rows data lines, for their cells
  std::vector<std::size_t> line_numbers;
  const std::size_t want = std::max(options.max_rows, options.rate_rows);
  std::size_t last_names_line = 0;
  bool utf8 = true;
  std::string_view line;
  while (parser.rowsRead() < want && reader.next(line)) {
    const std::size_t n = reader.lineNumber();
    if (n == 1 && line.substr(0, 3) == kUtf8Bom) p.bom = true;
    utf8 = utf8 && isValidUtf8(line);
    const std::size_t before = parser.rowsRead();
    if (Status s = parser.feed(line, n, reader.lastLineUnterminated()); !s) return s.error();
    if (parser.rowsRead() == before) {
      if (lvm::firstField(line, parser.fieldSeparator()) == "X_Value") last_names_line = n;
      continue;
    }
    if (before == 0) {
      p.first_data_line = n;
      p.names_line = last_names_line;
    }
    if (lines.size() < options.max_rows) {
      lines.emplace_back(line);
      line_numbers.push_back(n);
    }
  }
  if (reader.hasError()) return reader.error();
  p.encoding = utf8 ? "UTF-8" : "Windows-1252";
  p.delimiter = parser.fieldSeparator();
  p.decimal = parser.decimalSeparator();

  // The columns as the parser set them up, before finish() moves their values out.
  const std::vector<lvm::DataColumn> columns = parser.dataColumns();
  auto session = parser.finish(reader.lineNumber());
  if (!session) return session.error();
  p.metadata = session->metadata;

  // Default roles, as buildSession/chooseTime decide them (see lvm_session.cpp): value
  // columns with values are channels (named in order); the time is the X column of the first
  // such channel (X_Columns Multi), column 0 (One), or X0/Delta_X (No: the blank X column).
  const bool x_none = !columns.empty() && columns[0].is_x && !columns[0].parse;
  std::optional<std::size_t> reference;
  std::vector<std::string> channel_headers;
  p.columns.resize(columns.size());
  std::size_t next_channel = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    PreviewColumn& pc = p.columns[c];
    pc.header = columns[c].header;
    pc.unit = unitInHeader(pc.header);
    pc.role = "-";
    if (columns[c].is_x || !columns[c].has_value) continue;
    if (!reference) reference = c;
    if (next_channel < session->channels.size()) pc.role = session->channels[next_channel++].name;
    pc.recognised = recogniseChannelName(pc.header).has_value();
    channel_headers.push_back(pc.header);
  }
  if (reference) {
    // X_Columns Multi: every even column is an X column (One: only column 0).
    const bool multi = columns.size() > 2 && columns[2].is_x;
    const std::size_t x = multi ? *reference - 1 : 0;
    if (x_none) {
      p.time_column = 0;
      p.time_source = TimeSource::kLvmHeader;
    } else if (columns[x].is_x && columns[x].has_value) {
      p.time_column = x;
      p.time_source = TimeSource::kLvmX;
    }
    if (p.time_column) {
      p.columns[*p.time_column].role = "time";
      p.columns[*p.time_column].recognised = true;
    }
  }
  judgeNames(channel_headers, p);
  p.rate_hz = session->time.rateHz();
  if (p.time_source == TimeSource::kLvmHeader) p.header_rate_hz = p.rate_hz;
  if (p.header_rate_hz) p.header_rate_key = "Delta_X";

  for (std::size_t r = 0; r < lines.size(); ++r) {
    PreviewRow row;
    row.line = line_numbers[r];
    std::vector<lvm::Cell> cells;
    lvm::splitCells(lines[r], p.delimiter, cells);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      row.cells.push_back(c < cells.size() ? lvm::toUtf8(lvm::trimBlanks(cells[c].text))
                                           : std::string());
      row.values.push_back(r < columns[c].values.size() && columns[c].parse ? columns[c].values[r]
                                                                            : kNoValue);
    }
    p.rows.push_back(std::move(row));
  }
  return p;
}

}  // namespace

bool PreviewOptions::isValid(std::string* why) const {
  if (max_rows == 0 || rate_rows < max_rows) {
    if (why) *why = "the preview needs max_rows >= 1 and rate_rows >= max_rows";
    return false;
  }
  return true;
}

ColumnSpec SessionPreview::detectedColumns() const {
  ColumnSpec spec;
  for (const PreviewColumn& c : columns) spec.roles.push_back(c.role);
  return spec;
}

Result<SessionPreview> previewSession(const std::string& path, const PreviewOptions& options) {
  if (std::string why; !options.isValid(&why)) return Error::usage(why);
  return isLvmFile(path) ? previewLvm(path, options) : previewText(path, options);
}

Result<ColumnSpec> columnSpecFromRoles(const std::vector<std::string>& roles) {
  ColumnSpec spec;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < roles.size(); ++k) {
    const std::string& role = roles[k];
    const std::string where = "column " + std::to_string(k + 1);
    if (role.empty() || role.find_first_not_of(" \t") == std::string::npos) {
      return Error::usage(where + " has no role; give it a channel name, 'time' or '-'");
    }
    if (role.find(',') != std::string::npos) {
      return Error::usage(where + ": a channel name cannot hold a comma ('" + role + "')");
    }
    if (role != "-" && !seen.insert(role).second) {
      return Error::usage(where + " repeats '" + role + "'; each channel (and 'time') may appear once");
    }
    spec.roles.push_back(role);
  }
  if (spec.channelCount() == 0) {
    return Error::usage("no column is a channel; give at least one column a channel name");
  }
  return spec;
}

std::string delimiterName(char delimiter) {
  switch (delimiter) {
    case '\t':
      return "tab";
    case ';':
      return "semicolon";
    case ',':
      return "comma";
    case ' ':
      return "spaces";
    default:
      return std::string(1, delimiter);
  }
}

std::string decimalName(char decimal) { return decimal == ',' ? "comma" : "point"; }

}  // namespace geste::io
