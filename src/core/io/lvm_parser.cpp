#include "core/io/lvm_parser.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cctype>
#include <charconv>
#include <cstdio>

#include "core/io/lvm_time.h"
#include "core/io/number_parse.h"

namespace geste::io::lvm {
namespace {

constexpr std::string_view kSignature = "LabVIEW Measurement";
constexpr std::string_view kEndOfHeader = "***End_of_Header***";
constexpr std::string_view kStartSpecial = "***Start_Special***";
constexpr std::string_view kEndSpecial = "***End_Special***";

// Tags that open a segment header (NI's list of segment-header fields). A data row never
// starts with one, so meeting one after data means the next segment begins.
constexpr std::array<std::string_view, 18> kSegmentKeys = {
    "Channels", "Samples",      "Date",         "Time",        "Notes",   "Test_Name",
    "Test_Numbers", "Test_Series", "UUT_Name",  "UUT_M/N",     "UUT_S/N", "X0",
    "Delta_X",  "X_Dimension",  "Y_Dimension",  "X_Unit_Label", "Y_Unit_Label", kEndOfHeader};

bool isSegmentKey(std::string_view key) {
  return std::find(kSegmentKeys.begin(), kSegmentKeys.end(), key) != kSegmentKeys.end();
}

// Per-channel header fields that are only descriptive (the file header's Date and Time are
// kept in the metadata; these repeat them per channel).
bool isIgnoredPerChannelKey(std::string_view key) {
  return key == "Date" || key == "Time" || key == "X_Dimension" || key == "Y_Dimension" ||
         key == "X_Unit_Label";
}

bool looksNumeric(std::string_view text) {
  if (text.empty()) return false;
  const char c = text.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == ',';
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto x = static_cast<unsigned char>(a[i]);
    const auto y = static_cast<unsigned char>(b[i]);
    if (std::tolower(x) != std::tolower(y)) return false;
  }
  return true;
}

std::string quoteChar(char c) {
  if (c == '\t') return "a tab";
  return std::string("'") + c + "'";
}

// The first field of a line, whatever the separator (the file header may not have said yet).
std::string_view firstField(std::string_view line, std::optional<char> separator) {
  const std::size_t end = separator ? line.find(*separator) : line.find_first_of("\t,");
  return trimBlanks(line.substr(0, end));
}

std::optional<std::uint64_t> parseCount(std::string_view text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

Parser::Parser(std::string path, const ReadOptions& options)
    : path_(std::move(path)), options_(options) {}

Error Parser::errorAt(std::string_view line, std::size_t n, std::size_t byte_offset,
                      std::string_view expected, std::string_view found) const {
  return Error::at(path_, n, charColumn(line, byte_offset), expected, found);
}

Error Parser::errorAt(const CellPos& pos, std::string_view expected,
                      std::string_view found) const {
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
    const std::string_view key =
        firstField(line, special_return_ == State::kFileHeader ? std::nullopt
                                                               : std::optional<char>(sep_));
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

Status Parser::signatureLine(std::string_view line) {
  std::string_view rest = line;
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // a UTF-8 BOM from an editor
  if (rest.substr(0, kSignature.size()) != kSignature) {
    return Error::at(path_, 1, 1, "\"LabVIEW Measurement\" (the first line of an .lvm file)",
                     quoteFound(line));
  }
  rest.remove_prefix(kSignature.size());
  if (!rest.empty() && (rest.front() == '\t' || rest.front() == ',')) {
    seen_separator_ = rest.front();
  }
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] != '\t' && rest[i] != ',' && rest[i] != ' ') {
      return errorAt(line, 1, line.size() - rest.size() + i,
                     "the end of the line after \"LabVIEW Measurement\"", quoteFound(rest.substr(i)));
    }
  }
  return {};
}

Status Parser::fileHeaderLine(std::string_view line, std::size_t n) {
  if (isBlankLine(line, '\t') && isBlankLine(line, ',')) return {};
  const std::size_t delim = separator_ ? line.find(*separator_) : line.find_first_of("\t,");
  const std::string_view key = trimBlanks(line.substr(0, delim));
  std::size_t value_begin = delim == std::string_view::npos ? line.size() : delim + 1;
  std::size_t value_end = line.size();
  const char d = delim == std::string_view::npos ? '\t' : line[delim];
  while (value_begin < value_end && (line[value_begin] == ' ' || line[value_begin] == '\t')) {
    ++value_begin;
  }
  while (value_end > value_begin &&
         (line[value_end - 1] == d || line[value_end - 1] == ' ' || line[value_end - 1] == '\t')) {
    --value_end;
  }
  std::string_view value = line.substr(value_begin, value_end - value_begin);
  // "Decimal_Separator,," in a comma-separated file: the value is the separator itself, which
  // the trimming above took for a trailing one. Kept, so the conflict is reported below.
  if (key == "Decimal_Separator" && value.empty() && value_begin < line.size()) {
    value = line.substr(value_begin, 1);
  }
  if (delim != std::string_view::npos && !separator_ && !seen_separator_) seen_separator_ = d;

  if (key == kEndOfHeader) return endFileHeader(n);
  if (key == kStartSpecial) {
    special_return_ = state_;
    state_ = State::kSpecial;
    special_line_ = n;
    special_type_.clear();
    return {};
  }
  if (key.empty()) {
    return errorAt(line, n, 0, "a file-header line (a key, a separator, a value)",
                   quoteFound(line));
  }
  if (key == "Separator") {
    char declared = 0;
    if (equalsIgnoreCase(value, "Tab")) declared = '\t';
    else if (equalsIgnoreCase(value, "Comma")) declared = ',';
    else return errorAt(line, n, value_begin, "Separator Tab or Comma", quoteFound(value));
    if (delim != std::string_view::npos && d != declared) {
      return errorAt(line, n, delim, "the separator the line declares (" + quoteChar(declared) + ")",
                     quoteChar(d));
    }
    separator_ = declared;
    separator_line_ = n;
  } else if (key == "Decimal_Separator") {
    if (value != "." && value != ",") {
      return errorAt(line, n, value_begin, "Decimal_Separator '.' or ','", quoteFound(value));
    }
    decimal_key_ = value.front();
    decimal_pos_ = {n, charColumn(line, value_begin)};
  } else if (key == "X_Columns") {
    if (equalsIgnoreCase(value, "No")) x_columns_ = XColumns::kNo;
    else if (equalsIgnoreCase(value, "One")) x_columns_ = XColumns::kOne;
    else if (equalsIgnoreCase(value, "Multi")) x_columns_ = XColumns::kMulti;
    else return errorAt(line, n, value_begin, "X_Columns No, One or Multi", quoteFound(value));
  }
  session_.metadata.emplace_back(toUtf8(key), toUtf8(value));
  return {};
}

Status Parser::endFileHeader(std::size_t n) {
  (void)n;
  sep_ = separator_ ? *separator_ : seen_separator_ ? *seen_separator_ : '\t';
  if (decimal_key_) {
    if (*decimal_key_ == sep_) {
      return errorAt(decimal_pos_, "a Decimal_Separator other than the field separator",
                     quoteChar(*decimal_key_));
    }
    decimal_ = *decimal_key_;
    decimal_known_ = true;
  }
  state_ = State::kBetween;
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
    session_.warnings.push_back("no Decimal_Separator in the file header; decimal comma read "
                                "from line " + std::to_string(n));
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
    const std::string why = decimal_key_ ? "Decimal_Separator, line " + std::to_string(decimal_pos_.line)
                                         : "the file's decimal separator";
    return errorAt(line, n, cell.offset,
                   "a number with " + quoteChar(decimal) + " as decimal separator (" + why + ")",
                   quoteFound(text));
  }
  return errorAt(line, n, cell.offset, "a number", quoteFound(text));
}

Status Parser::segmentHeaderLine(std::string_view line, std::size_t n, std::string_view key) {
  Segment& seg = segments_.back();
  auto endColumn = [&] { return charColumn(line, line.size()) ; };
  if (key == "Channels") {
    const std::string_view text = cells_.size() > 1 ? trimBlanks(cells_[1].text) : "";
    const std::size_t column = cells_.size() > 1 ? charColumn(line, cells_[1].offset) : endColumn();
    const auto count = parseCount(text);
    if (!count || *count == 0 || *count > kMaxChannels) {
      return Error::at(path_, n, column,
                       "a channel count from 1 to " + std::to_string(kMaxChannels),
                       quoteFound(text));
    }
    seg.channels = static_cast<std::size_t>(*count);
    seg.channels_pos = {n, column};
    return {};
  }
  auto begin = [&](auto& hv) {
    hv = {};
    hv.line = n;
    hv.values.resize(cells_.size());
    hv.columns.resize(cells_.size());
    hv.texts.resize(cells_.size());
  };
  if (key == "Samples") {
    begin(seg.samples);
    for (std::size_t j = 1; j < cells_.size(); ++j) {
      const std::string_view text = trimBlanks(cells_[j].text);
      seg.samples.columns[j] = charColumn(line, cells_[j].offset);
      seg.samples.texts[j] = std::string(text.substr(0, 64));
      if (text.empty()) continue;
      const auto count = parseCount(text);
      if (!count) {
        return errorAt(line, n, cells_[j].offset, "a sample count (a whole number)",
                       quoteFound(text));
      }
      seg.samples.values[j] = *count;
    }
    return {};
  }
  if (key == "X0" || key == "Delta_X") {
    HeaderValues<double>& hv = key == "X0" ? seg.x0 : seg.delta_x;
    begin(hv);
    for (std::size_t j = 1; j < cells_.size(); ++j) {
      const std::string_view text = trimBlanks(cells_[j].text);
      hv.columns[j] = charColumn(line, cells_[j].offset);
      hv.texts[j] = std::string(text.substr(0, 64));
      if (text.empty()) continue;
      double v = 0.0;
      if (Status s = numberCell(line, n, cells_[j], v); !s) return s;
      hv.values[j] = v;
    }
    return {};
  }
  if (key == "Y_Unit_Label") {
    seg.units.assign(cells_.size(), std::string());
    for (std::size_t j = 1; j < cells_.size(); ++j) seg.units[j] = toUtf8(trimBlanks(cells_[j].text));
    return {};
  }
  if (isIgnoredPerChannelKey(key)) return {};
  // Notes, Test_Name, UUT_Name, ... and tags NI may add later: kept as metadata.
  std::string value;
  for (std::size_t j = 1; j < cells_.size(); ++j) {
    const std::string_view text = trimBlanks(cells_[j].text);
    if (text.empty()) continue;
    if (!value.empty()) value += ' ';
    value += toUtf8(text);
  }
  session_.metadata.emplace_back(toUtf8(key), std::move(value));
  return {};
}

Status Parser::endSegmentHeader(std::string_view line, std::size_t n) {
  Segment& seg = segments_.back();
  if (!seg.channels) {
    return errorAt(line, n, 0,
                   "a Channels line in the segment header that starts at line " +
                       std::to_string(seg.line),
                   quoteFound(trimBlanks(cells_[0].text)));
  }
  if (segments_.size() == 1) {
    channel_count_ = *seg.channels;
    if (Status s = setUpColumns(n); !s) return s;
  } else if (*seg.channels != channel_count_) {
    return errorAt(seg.channels_pos,
                   std::to_string(channel_count_) + " channels, as in the first segment (line " +
                       std::to_string(segments_.front().line) + ")",
                   quoteFound(std::to_string(*seg.channels)));
  }
  state_ = State::kNames;
  return {};
}

Status Parser::setUpColumns(std::size_t n) {
  const std::size_t count =
      x_columns_ == XColumns::kMulti ? 2 * channel_count_ : channel_count_ + 1;
  columns_.assign(count, DataColumn());
  for (std::size_t c = 0; c < count; ++c) {
    DataColumn& col = columns_[c];
    col.is_x = x_columns_ == XColumns::kMulti ? c % 2 == 0 : c == 0;
    col.time_candidate = col.is_x && x_columns_ != XColumns::kNo;
    col.parse = !(col.is_x && x_columns_ == XColumns::kNo);
  }
  if (!options_.columns) return {};
  const auto& roles = options_.columns->roles;
  if (roles.size() != count) {
    const std::string layout =
        x_columns_ == XColumns::kMulti
            ? "an X_Value column and a value column per channel"
            : "the X_Value column then " + std::to_string(channel_count_) + " channel(s)";
    return Error::at(path_, segments_.front().channels_pos.line, segments_.front().channels_pos.column,
                     "--columns to give " + std::to_string(count) + " roles, one per data column (" +
                         layout + "; the Comment column is not counted)",
                     std::to_string(roles.size()) + " roles");
  }
  (void)n;
  for (std::size_t c = 0; c < count; ++c) {
    DataColumn& col = columns_[c];
    col.role = roles[c];
    if (col.role == "-") {
      col.parse = false;
      col.time_candidate = false;
    } else if (col.role == "time") {
      col.time_candidate = true;
      col.parse = !(col.is_x && x_columns_ == XColumns::kNo);
    } else {
      col.time_candidate = false;
      col.parse = true;
    }
  }
  return {};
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
  assert(!columns_.empty());
  const std::size_t count = columns_.size();
  const std::size_t segment = segments_.size() - 1;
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
    DataColumn& col = columns_[c];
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
      if (!col.first_empty) col.first_empty = CellPos{n, charColumn(line, cell.offset)};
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
    if (col.time_candidate) {
      if (col.last_segment == segment && !(v > col.values.back())) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.9g", col.values.back());
        return errorAt(line, n, cell.offset,
                       "a time after the previous row's " + std::string(buf) + " in " +
                           columnName(c),
                       quoteFound(text));
      }
      col.last_segment = segment;
      col.quantum_s = std::max(col.quantum_s, printedQuantum(text, decimal_));
    }
    col.has_value = true;
    col.values.push_back(v);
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
  ++segments_.back().rows;
  ++total_rows_;
  return {};
}

}  // namespace geste::io::lvm
