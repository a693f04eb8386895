// The header half of the LVM parser: the file header (signature, Separator,
// Decimal_Separator, X_Columns, metadata) and each segment header (Channels, Samples, X0,
// Delta_X, Y_Unit_Label, Notes), which fix the layout of the data columns.

#include <cstdio>

#include "core/io/lvm_parser.h"

namespace geste::io::lvm {
namespace {

// Per-channel header fields that are only descriptive (the file header's Date and Time are
// kept in the metadata; these repeat them per channel).
bool isIgnoredPerChannelKey(std::string_view key) {
  return key == "Date" || key == "Time" || key == "X_Dimension" || key == "Y_Dimension" ||
         key == "X_Unit_Label";
}

}  // namespace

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
                     "the end of the line after \"LabVIEW Measurement\"",
                     quoteFound(rest.substr(i)));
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
    if (equalsIgnoreCase(value, "Tab")) {
      declared = '\t';
    } else if (equalsIgnoreCase(value, "Comma")) {
      declared = ',';
    } else {
      return errorAt(line, n, value_begin, "Separator Tab or Comma", quoteFound(value));
    }
    if (delim != std::string_view::npos && d != declared) {
      return errorAt(line, n, delim,
                     "the separator the line declares (" + describeChar(declared) + ")",
                     describeChar(d));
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
    if (equalsIgnoreCase(value, "No")) {
      x_columns_ = XColumns::kNo;
    } else if (equalsIgnoreCase(value, "One")) {
      x_columns_ = XColumns::kOne;
    } else if (equalsIgnoreCase(value, "Multi")) {
      x_columns_ = XColumns::kMulti;
    } else {
      return errorAt(line, n, value_begin, "X_Columns No, One or Multi", quoteFound(value));
    }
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
                     describeChar(*decimal_key_));
    }
    decimal_ = *decimal_key_;
    decimal_known_ = true;
  }
  state_ = State::kBetween;
  return {};
}

Status Parser::segmentHeaderLine(std::string_view line, std::size_t n, std::string_view key) {
  Segment& seg = segments_.back();
  auto endColumn = [&] { return charColumn(line, line.size()); };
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
    for (std::size_t j = 1; j < cells_.size(); ++j)
      seg.units[j] = toUtf8(trimBlanks(cells_[j].text));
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
    return errorAt(
        line, n, 0,
        "a Channels line in the segment header that starts at line " + std::to_string(seg.line),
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
    return Error::at(
        path_, segments_.front().channels_pos.line, segments_.front().channels_pos.column,
        "{columns} to give " + std::to_string(count) + " roles, one per data column (" + layout +
            "; the Comment column is not counted)",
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

}  // namespace geste::io::lvm
