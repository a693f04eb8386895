#include "core/io/lvm_parser.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdio>

#include "core/io/lvm_time.h"
#include "core/io/number_parse.h"

namespace geste::io::lvm {
namespace {

// Tags that open a segment header (NI's list of segment-header fields). A data row never
// starts with one, so meeting one after data means the next segment begins.
constexpr std::array<std::string_view, 18> kSegmentKeys = {
    "Channels",     "Samples",     "Date",        "Time",         "Notes",        "Test_Name",
    "Test_Numbers", "Test_Series", "UUT_Name",    "UUT_M/N",      "UUT_S/N",      "X0",
    "Delta_X",      "X_Dimension", "Y_Dimension", "X_Unit_Label", "Y_Unit_Label", kEndOfHeader};

bool isSegmentKey(std::string_view key) {
  return std::find(kSegmentKeys.begin(), kSegmentKeys.end(), key) != kSegmentKeys.end();
}

}  // namespace

Parser::Parser(std::string path, const ReadOptions& options)
    : path_(std::move(path)), options_(options) {}

Error Parser::errorAt(std::string_view line, std::size_t n, std::size_t byte_offset,
                      std::string_view expected, std::string_view found) const {
  return Error::at(path_, n, charColumn(line, byte_offset), expected, found);
}

Error Parser::errorAt(const CellPos& pos, std::string_view expected, std::string_view found) const {
  return Error::at(path_, pos.line, pos.column, expected, found);
}

Status Parser::feed(std::string_view line, std::size_t n, bool unterminated) {
  if (n == 1) return signatureLine(line);
  if (const auto b = findBinaryByte(line)) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(line[*b]));
    return errorAt(line, n, *b, "text", std::string("the binary byte ") + buf);
  }
  if (state_ == State::kFileHeader) return fileHeaderLine(line, n);
  if (state_ == State::kSpecial) {
    const std::string_view key = firstField(
        line, special_return_ == State::kFileHeader ? std::nullopt : std::optional<char>(sep_));
    if (key == kEndSpecial) {
      session_.warnings.push_back("line " + std::to_string(special_line_) + ": special block" +
                                  (special_type_.empty() ? "" : " " + special_type_) +
                                  " ignored (it holds no channel data)");
      state_ = special_return_;
    } else if (special_type_.empty() && !key.empty()) {
      special_type_ = quoteFound(key);
    }
    return {};
  }
  if (isBlankLine(line, sep_)) return {};
  splitCells(line, sep_, cells_);
  const std::string_view key = trimBlanks(cells_[0].text);
  if (key == kStartSpecial) {
    special_return_ = state_;
    state_ = State::kSpecial;
    special_line_ = n;
    special_type_.clear();
    return {};
  }
  auto startSegment = [&]() -> Status {
    Segment seg;
    seg.line = n;
    seg.first_row = total_rows_;
    segments_.push_back(std::move(seg));
    state_ = State::kSegmentHeader;
    if (key == kEndOfHeader) return endSegmentHeader(line, n);
    return segmentHeaderLine(line, n, key);
  };
  switch (state_) {
    case State::kBetween:
      if (key.empty() || looksNumeric(key) || key == "X_Value") {
        return errorAt(line, n, 0, "a segment header (Channels, Samples, X0, Delta_X, ...)",
                       quoteFound(line));
      }
      return startSegment();
    case State::kSegmentHeader:
      if (key == kEndOfHeader) return endSegmentHeader(line, n);
      if (key == "X_Value") {
        // NI always closes a segment header; a hand-edited file that goes straight to the
        // column names is still unambiguous.
        if (Status s = endSegmentHeader(line, n); !s) return s;
        return namesRow(line, n);
      }
      if (key.empty() || looksNumeric(key)) {
        return errorAt(line, n, 0,
                       std::string(kEndOfHeader) + " closing the segment header of line " +
                           std::to_string(segments_.back().line),
                       quoteFound(line));
      }
      return segmentHeaderLine(line, n, key);
    case State::kNames:
      if (key == "X_Value") return namesRow(line, n);
      if (isSegmentKey(key)) return startSegment();
      state_ = State::kData;
      return dataRow(line, n, unterminated);
    case State::kData:
      if (isSegmentKey(key)) return startSegment();
      return dataRow(line, n, unterminated);
    case State::kFileHeader:
    case State::kSpecial:
      break;
  }
  assert(false);
  return {};
}

char Parser::decimalFor(std::string_view text, std::size_t n) {
  if (decimal_known_) return decimal_;
  const bool comma = text.find(',') != std::string_view::npos;
  const bool point = text.find('.') != std::string_view::npos;
  if (!comma && !point) return decimal_;  // an integer reads the same either way
  decimal_known_ = true;
  if (comma && !point && sep_ != ',') {
    decimal_ = ',';
    session_.warnings.push_back(
        "no Decimal_Separator in the file header; decimal comma read "
        "from line " +
        std::to_string(n));
  }
  return decimal_;
}

Status Parser::numberCell(std::string_view line, std::size_t n, const Cell& cell, double& value) {
  const std::string_view text = trimBlanks(cell.text);
  const char decimal = decimalFor(text, n);
  const ParsedNumber p = parseNumber(text, decimal);
  if (p.status == NumberStatus::kOk) {
    value = p.value;
    return {};
  }
  if (p.status == NumberStatus::kNotFinite) {
    return errorAt(line, n, cell.offset, "a finite number", quoteFound(text));
  }
  const char other = decimal == '.' ? ',' : '.';
  if (parseNumber(text, other).status == NumberStatus::kOk) {
    const std::string why = decimal_key_
                                ? "Decimal_Separator, line " + std::to_string(decimal_pos_.line)
                                : "the file's decimal separator";
    return errorAt(line, n, cell.offset,
                   "a number with " + describeChar(decimal) + " as decimal separator (" + why + ")",
                   quoteFound(text));
  }
  return errorAt(line, n, cell.offset, "a number", quoteFound(text));
}

std::string Parser::columnName(std::size_t c) const {
  if (c < columns_.size() && !columns_[c].header.empty()) return "'" + columns_[c].header + "'";
  return "column " + std::to_string(c + 1);
}

Status Parser::namesRow(std::string_view line, std::size_t n) {
  const std::size_t count = columns_.size();
  if (cells_.size() < count) {
    return errorAt(line, n, line.size(),
                   std::to_string(count) + " column names (the segment header says " +
                       std::to_string(channel_count_) + " channel(s))",
                   std::to_string(cells_.size()));
  }
  bool comment = false;
  for (std::size_t j = count; j < cells_.size(); ++j) {
    const std::string_view text = trimBlanks(cells_[j].text);
    if (text.empty()) continue;
    if (j == count && text == "Comment") {
      comment = true;
      continue;
    }
    return errorAt(line, n, cells_[j].offset,
                   j == count ? "Comment or the end of the line after " + std::to_string(count) +
                                    " column names"
                              : std::string("the end of the line"),
                   quoteFound(text));
  }
  comment_column_ = comment_column_ || comment;
  if (!names_seen_) {
    for (std::size_t c = 0; c < count; ++c) columns_[c].header = toUtf8(trimBlanks(cells_[c].text));
    names_seen_ = true;
  } else {
    for (std::size_t c = 0; c < count; ++c) {
      if (toUtf8(trimBlanks(cells_[c].text)) != columns_[c].header) {
        session_.warnings.push_back(
            "segment " + std::to_string(segments_.size()) + " (line " + std::to_string(n) +
            ") names its columns differently from the first segment; read as the same "
            "channels, in order");
        break;
      }
    }
  }
  state_ = State::kData;
  return {};
}

Status Parser::dataRow(std::string_view line, std::size_t n, bool unterminated) {
  Status checked = checkDataRow(line, n, unterminated);
  if (!checked) {
    // A damaged row, left out when asked: checkDataRow stored nothing of it.
    Error damaged = checked.error();
    if (damaged.kind != ErrorKind::kInput) return damaged;
    if (!options_.skip_bad_rows) {
      if (!damaged.fixed_by) damaged.fixed_by = Option::kSkipBadRows;
      return damaged;
    }
    bad_rows_.add(damaged);
    return {};
  }
  const std::size_t segment = segments_.size() - 1;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    DataColumn& col = columns_[c];
    if (!col.parse) continue;
    if (!row_present_[c]) {
      if (!col.first_empty) col.first_empty = CellPos{n, charColumn(line, cells_[c].offset)};
      continue;
    }
    if (col.time_candidate) {
      col.last_segment = segment;
      col.quantum_s =
          std::max(col.quantum_s, printedQuantum(trimBlanks(cells_[c].text), decimal_));
    }
    col.has_value = true;
    col.values.push_back(row_values_[c]);
  }
  ++segments_.back().rows;
  ++total_rows_;
  return {};
}

Status Parser::checkDataRow(std::string_view line, std::size_t n, bool unterminated) {
  assert(!columns_.empty());
  const std::size_t count = columns_.size();
  const std::size_t segment = segments_.size() - 1;
  row_values_.assign(count, 0.0);
  row_present_.assign(count, 0);
  if (cells_.size() < count) {
    std::string found = std::to_string(cells_.size());
    if (unterminated) found += " (the last line has no line ending: the file looks truncated)";
    return errorAt(line, n, line.size(),
                   std::to_string(count) + " cells (" +
                       (x_columns_ == XColumns::kNo ? "an empty X_Value cell then " : "") +
                       std::to_string(channel_count_) + " channel(s))",
                   found);
  }
  for (std::size_t c = 0; c < count; ++c) {
    const DataColumn& col = columns_[c];
    const Cell& cell = cells_[c];
    if (!col.parse) {
      if (col.role.empty() && !x_ignored_warned_ && !trimBlanks(cell.text).empty()) {
        x_ignored_warned_ = true;
        session_.warnings.push_back("line " + std::to_string(n) +
                                    ": X_Columns is No, yet the X_Value column has values; "
                                    "they are ignored (the time comes from X0 and Delta_X)");
      }
      continue;
    }
    const std::string_view text = trimBlanks(cell.text);
    if (text.empty()) {
      if (col.has_value) {
        return errorAt(line, n, cell.offset,
                       "a value in " + columnName(c) + " (it has values in the rows above)",
                       "an empty cell");
      }
      continue;
    }
    if (col.first_empty) {
      return errorAt(*col.first_empty,
                     "a value in " + columnName(c) + " (it has one at line " + std::to_string(n) +
                         "; a channel is empty in every row or in none)",
                     "an empty cell");
    }
    double v = 0.0;
    if (Status s = numberCell(line, n, cell, v); !s) return s;
    if (col.time_candidate && col.last_segment == segment && !(v > col.values.back())) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.9g", col.values.back());
      return errorAt(line, n, cell.offset,
                     "a time after the previous row's " + std::string(buf) + " in " + columnName(c),
                     quoteFound(text));
    }
    row_values_[c] = v;
    row_present_[c] = 1;
  }
  for (std::size_t j = count; j < cells_.size(); ++j) {
    if (j == count && comment_column_) continue;  // the Comment cell: free text, ignored
    const std::string_view text = trimBlanks(cells_[j].text);
    if (text.empty()) continue;
    return errorAt(line, n, cells_[j].offset,
                   "the end of the row after " + std::to_string(j) + " cells" +
                       (comment_column_ ? " and the Comment" : ""),
                   quoteFound(text));
  }
  if (unterminated) {
    // LabVIEW ends every row with a line ending, so a row without one is where a copy or a
    // write stopped, and its last number may be cut ("1,221011" -> "1") with no way to tell.
    // Refused rather than kept with a warning: a wrong last sample is silent damage.
    const Cell& last = cells_[count - 1];
    return errorAt(line, n, last.offset,
                   "a line ending after the last row (LabVIEW ends every line; the file looks "
                   "truncated)",
                   "the end of the file after " + quoteFound(trimBlanks(last.text)));
  }
  return {};
}

}  // namespace geste::io::lvm
