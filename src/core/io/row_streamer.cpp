#include "core/io/row_streamer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "core/common/huge_pages.h"
#include "core/io/cell_parse.h"
#include "core/io/header_metadata.h"
#include "core/io/line_reader.h"
#include "core/model/channel_names.h"
#include "core/common/number_text.h"

namespace geste::io {
namespace {

constexpr std::int64_t kDayNs = 86'400'000'000'000;

bool isBlankLine(std::string_view line, char delimiter) {
  return std::all_of(line.begin(), line.end(),
                     [&](char c) { return c == ' ' || c == '\t' || c == delimiter; });
}

// A cell cut short by the end of the file: "2.", "2.45e-", "-" (digits and number signs only).
bool isNumberPrefix(std::string_view text, char decimal) {
  if (text.empty()) return false;
  return std::all_of(text.begin(), text.end(), [&](char c) {
    return (c >= '0' && c <= '9') || c == decimal || c == 'e' || c == 'E' || c == '+' || c == '-';
  });
}

std::string delimiterName(char d) {
  switch (d) {
    case '\t':
      return "tabs";
    case ';':
      return "semicolons";
    case ',':
      return "commas";
    default:
      return "spaces";
  }
}


std::string shortNumber(double v) { return formatShortest(v); }

}  // namespace

RowStreamer::RowStreamer(std::string path, const TextLayout& layout, ColumnPlan& plan)
    : path_(std::move(path)),
      layout_(layout),
      plan_(plan),
      n_(layout.columns),
      delimiter_(layout.delimiter),
      decimal_(layout.decimal),
      fraction_separators_(layout.delimiter == ',' ? "." : ".,"),
      row_(layout.columns, 0.0) {
  if (plan.time_column) {
    time_column_ = *plan.time_column;
    const bool datetime = time_column_ == 0 && layout.first_is_datetime;
    if (!datetime && time_column_ < layout.headers.size()) {
      time_unit_s_ = timeUnitSeconds(unitInHeader(layout.headers[time_column_])).value_or(1.0);
    }
    if (time_column_ < layout.resolutions.size())
      time_resolution_ = layout.resolutions[time_column_];
  }
  sinks_.assign(n_, nullptr);
  for (std::size_t c = 0; c < n_; ++c) {
    if (plan.roles[c] == ColumnRole::kChannel)
      sinks_[c] = &plan.channels[plan.channel_of[c]].values;
  }
}

void RowStreamer::reserveChannels(std::size_t file_bytes) {
  // Reserve from the window's bytes per row, with a margin: pages of a reservation that are
  // never written cost no memory, while a vector that outgrows its capacity copies itself
  // (briefly doubling the peak) — the one thing to avoid on a 1-hour file.
  const double bytes_per_row = layout_.bytes_per_row > 1.0 ? layout_.bytes_per_row : 2.0;
  const double data_bytes =
      static_cast<double>(file_bytes - std::min(file_bytes, layout_.header_bytes));
  reserved_rows_ = static_cast<std::size_t>(data_bytes / bytes_per_row * 1.25) + 1024;
  reserved_rows_ = std::min(reserved_rows_, file_bytes / 2 + 16);
  for (std::vector<double>* sink : sinks_) {
    if (sink != nullptr) {
      sink->clear();
      sink->reserve(reserved_rows_);
      adviseHugePages(sink->data(), sink->capacity() * sizeof(double));
    }
  }
  tracker_ = TimeTracker(reserved_rows_);
}

Status RowStreamer::run(const ProgressCallback& progress, const LineReaderOptions& line_options,
                        const ParallelReadOptions& parallel) {
  if (std::optional<Status> done = tryParallel(progress, line_options, parallel)) return *done;
  auto opened = LineReader::open(path_, line_options);
  if (!opened) return opened.error();
  LineReader& reader = **opened;
  const std::size_t size = reader.fileSize();

  reserveChannels(size);

  const std::size_t step = std::clamp<std::size_t>(size / 100, 4096, 1u << 20);
  std::size_t next_report = step;
  if (!reportProgress(progress, 0.0)) return Error::cancelled();

  std::string_view line;
  while (reader.next(line)) {
    line_number_ = reader.lineNumber();
    if (line_number_ < layout_.first_data_line) continue;
    if (line_number_ == 1 && layout_.bom && line.substr(0, 3) == kUtf8Bom) line.remove_prefix(3);
    if (reader.bytesConsumed() >= next_report) {
      if (!reportProgress(
              progress, static_cast<double>(reader.bytesConsumed()) / static_cast<double>(size))) {
        return Error::cancelled();
      }
      next_report = reader.bytesConsumed() + step;
    }
    const bool unterminated = reader.lastLineUnterminated();
    RowOutcome outcome = RowOutcome::kRow;
    if (blank_line_ != 0 || !parseFast(line)) {
      auto slow = parseSlow(line, unterminated);
      if (!slow) {
        Error damaged = slow.error();
        if (leaveOut(damaged)) continue;
        return damaged;
      }
      outcome = *slow;
    } else if (unterminated && looksCutShort(row_last_fraction_)) {
      noteTruncated(line, last_cell_offset_,
                    "a complete last number (the rows above have " +
                        std::to_string(prev_fraction_[0]) + " decimals)",
                    quoteFound(cellText(line.data() + std::min(line.size(), last_cell_offset_),
                                        line.data() + line.size(), delimiter_)) +
                        " at the end of the file, without a line ending");
      outcome = RowOutcome::kTruncated;
    }
    if (outcome == RowOutcome::kBlank) continue;
    if (outcome == RowOutcome::kTruncated) {
      if (rows_ == 0) return *truncation_;
      warnings_.push_back(truncation_->toString() + "; that row is not read, the " +
                          std::to_string(rows_) + " complete rows before it are");
      break;
    }
    if (Status s = commit(line); !s) {
      Error damaged = s.error();
      if (leaveOut(damaged)) continue;
      return damaged;
    }
    prev_fraction_[1] = prev_fraction_[0];
    prev_fraction_[0] = row_last_fraction_;
  }
  if (reader.hasError()) return reader.error();
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return {};
}

bool RowStreamer::parseDateTimeCell(const char* p, const char* end, const char*& q) {
  DateTimeValue v;
  q = parseDateTime(p, end, fraction_separators_, v);
  if (q == nullptr) return false;
  if (!first_datetime_) {
    first_datetime_ = v;
    ns0_ = v.ns;
    prev_ns_ = v.ns;
  }
  std::int64_t ns = v.ns + day_offset_ns_;
  // A time of day without a date goes past midnight: 23:59:59.995 then 00:00:00.000.
  if (!v.has_date && ns < prev_ns_ - kDayNs / 2) {
    day_offset_ns_ += kDayNs;
    ns += kDayNs;
  }
  prev_ns_ = ns;
  row_[0] = static_cast<double>(ns - ns0_) * 1e-9;
  if (time_column_ == 0) row_quantum_ = v.quantum_s;
  return true;
}

int RowStreamer::lastCellFractionDigits(const char* b, const char* e) const {
  int digits = 0;
  bool fraction = false;
  for (const char* p = b; p < e; ++p) {
    if (*p == decimal_) {
      fraction = true;
    } else if (*p == 'e' || *p == 'E') {
      return -1;
    } else if (fraction) {
      ++digits;
    }
  }
  return digits;
}

bool RowStreamer::looksCutShort(int fraction_digits) const {
  // Only a fixed format says how many decimals a complete number has: the two rows before
  // must agree (a shortest round-trip writer prints "2.45" after "2.4512031").
  return fraction_digits >= 0 && prev_fraction_[0] >= 0 && prev_fraction_[0] == prev_fraction_[1] &&
         fraction_digits < prev_fraction_[0];
}

bool RowStreamer::parseFast(std::string_view line) {
  const char* const begin = line.data();
  const char* const end = begin + line.size();
  const char* p = begin;
  const char d = delimiter_;
  const bool spaces = d == ' ';
  const bool tab_is_space = d != '\t';
  for (std::size_t c = 0; c < n_; ++c) {
    while (p < end && (*p == ' ' || (tab_is_space && *p == '\t'))) ++p;
    const char* q = nullptr;
    if (c == 0 && layout_.first_is_datetime) {
      if (!parseDateTimeCell(p, end, q)) return false;
      if (time_column_ == 0) time_offset_ = static_cast<std::size_t>(p - begin);
    } else {
      q = parseNumberPrefix(p, end, decimal_, row_[c]);
      if (q == nullptr) return false;
      if (c == time_column_) {
        const NumberShape shape = numberShape(p, q, decimal_);
        time_resolution_.observe(shape);
        row_quantum_ = time_resolution_.quantum(shape);
        row_quantum_exponent_ = shape.exponent - shape.fraction_digits;
        time_offset_ = static_cast<std::size_t>(p - begin);
      }
    }
    if (c + 1 == n_) {
      row_last_fraction_ = lastCellFractionDigits(p, q);
      last_cell_offset_ = static_cast<std::size_t>(p - begin);
    }
    const char* after = q;
    p = q;
    while (p < end && (*p == ' ' || (tab_is_space && *p == '\t'))) ++p;
    if (c + 1 < n_) {
      if (spaces) {
        if (p == after || p == end) return false;
      } else {
        if (p == end || *p != d) return false;
        ++p;
      }
    }
  }
  if (p == end) return true;
  return !spaces && *p == d && p + 1 == end;  // one trailing delimiter
}

Result<RowStreamer::RowOutcome> RowStreamer::parseSlow(std::string_view line, bool unterminated) {
  if (isBlankLine(line, delimiter_)) {
    if (blank_line_ == 0) blank_line_ = line_number_;
    return RowOutcome::kBlank;
  }
  if (blank_line_ != 0) {
    Error blank = Error::at(
        path_, blank_line_, 1,
        "a row of " + std::to_string(n_) + " numbers (or the end of the file)",
        "an empty line (the data goes on at line " + std::to_string(line_number_) + ")");
    // Left out, the empty stretch is one damaged row and this line is read as any other.
    if (!leaveOut(blank)) return blank;
    blank_line_ = 0;
  }
  const std::vector<TextCell> cells = splitTextCells(line, delimiter_);
  const std::string count_text =
      std::to_string(n_) + (n_ == 1 ? " cell" : " cells separated by " + delimiterName(delimiter_));
  if (cells.size() > n_) {
    return cellError(
        line, cells[n_].offset, count_text,
        std::to_string(cells.size()) + " (an extra cell " + quoteFound(cells[n_].text) + ")");
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const TextCell& cell = cells[c];
    const char* b = cell.text.data();
    const char* e = b + cell.text.size();
    const bool last_present = c + 1 == cells.size();
    if (c == 0 && layout_.first_is_datetime) {
      const char* q = nullptr;
      if (!parseDateTimeCell(b, e, q) || q != e) {
        return cellError(line, cell.offset, "a date-time like the rows above",
                         quoteFound(cell.text));
      }
      if (time_column_ == 0) time_offset_ = cell.offset;
      continue;
    }
    const char* q = parseNumberPrefix(b, e, decimal_, row_[c]);
    if (q != e || cell.text.empty()) {
      if (unterminated && last_present && isNumberPrefix(cell.text, decimal_)) {
        noteTruncated(line, cell.offset, "a complete number",
                      quoteFound(cell.text) + " at the end of the file, without a line ending");
        return RowOutcome::kTruncated;
      }
      const CellProblem problem = diagnoseCell(cell.text, decimal_);
      return cellError(line, cell.offset, problem.expected, problem.found);
    }
    if (c == time_column_) {
      const NumberShape shape = numberShape(b, e, decimal_);
      time_resolution_.observe(shape);
      row_quantum_ = time_resolution_.quantum(shape);
      time_offset_ = cell.offset;
    }
    if (c + 1 == n_) {
      row_last_fraction_ = lastCellFractionDigits(b, e);
      last_cell_offset_ = cell.offset;
    }
  }
  if (cells.size() < n_) {
    const std::string found = std::to_string(cells.size());
    if (unterminated) {
      noteTruncated(line, line.size(), count_text,
                    found + ", at the end of the file without a line ending");
      return RowOutcome::kTruncated;
    }
    return cellError(line, line.size(), count_text, found);
  }
  if (unterminated && looksCutShort(row_last_fraction_)) {
    noteTruncated(line, last_cell_offset_,
                  "a complete last number (the rows above have " +
                      std::to_string(prev_fraction_[0]) + " decimals)",
                  quoteFound(cells.back().text) + " at the end of the file, without a line ending");
    return RowOutcome::kTruncated;
  }
  return RowOutcome::kRow;
}

Status RowStreamer::commit(std::string_view line) {
  // Every check before the first value is stored, so that a refused row leaves the channels
  // and the time as they were: a damaged row can then be left out (skip_bad_rows).
  for (std::size_t c = 0; c < n_; ++c) {
    if (sinks_[c] != nullptr || plan_.roles[c] != ColumnRole::kPairTime) continue;
    const double t = row_[time_column_];
    if (std::abs(row_[c] - t) > std::max(row_quantum_, 1e-9 * std::max(1.0, std::abs(t)))) {
      const std::vector<TextCell> cells = splitTextCells(line, delimiter_);
      return cellError(line, c < cells.size() ? cells[c].offset : 0,
                       "the time of column " + std::to_string(time_column_ + 1) + " (" +
                           shortNumber(t) + "), as in a graph export with one time per channel",
                       shortNumber(row_[c]));
    }
  }
  for (std::size_t c = 0; c < n_; ++c) {
    if (sinks_[c] != nullptr || plan_.roles[c] != ColumnRole::kTime) continue;
    const double t = row_[c] * time_unit_s_;
    if (tracker_.add(t, row_quantum_ * time_unit_s_) != TimeTracker::Verdict::kOk) {
      std::string expected =
          "a time after the previous row's (" + shortNumber(tracker_.last()) + " s)";
      if (!plan_.time_named) {
        expected += "; column " + std::to_string(c + 1) +
                    " was read as time because it rose steadily in the first rows "
                    "({columns} can say otherwise)";
      }
      return cellError(line, time_offset_, expected,
                       quoteFound(cellText(line.data() + time_offset_, line.data() + line.size(),
                                           delimiter_)));
    }
  }
  for (std::size_t c = 0; c < n_; ++c) {
    if (std::vector<double>* sink = sinks_[c]) sink->push_back(row_[c]);
  }
  ++rows_;
  return {};
}

bool RowStreamer::leaveOut(Error& why) {
  if (why.kind != ErrorKind::kInput) return false;
  if (bad_rows_ == nullptr) {
    if (!why.fixed_by) why.fixed_by = Option::kSkipBadRows;
    return false;
  }
  bad_rows_->add(why);
  return true;
}

Error RowStreamer::cellError(std::string_view line, std::size_t offset, std::string_view expected,
                             std::string_view found) const {
  return Error::at(path_, line_number_, characterColumn(line, offset, layout_.encoding), expected,
                   found);
}

void RowStreamer::noteTruncated(std::string_view line, std::size_t offset,
                                const std::string& expected, const std::string& found) {
  truncation_ = cellError(line, offset, expected, found);
}

}  // namespace geste::io
