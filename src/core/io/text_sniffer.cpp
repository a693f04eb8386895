#include "core/io/text_sniffer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

#include "core/common/error.h"
#include "core/io/cell_parse.h"
#include "core/io/datetime_parse.h"
#include "core/io/header_metadata.h"
#include "core/io/line_reader.h"
#include "core/io/time_tracker.h"
#include "core/model/channel_names.h"

namespace geste::io {
namespace {

struct Candidate {
  char delimiter;
  char decimal;
};
// In order of preference when two candidates explain the window equally well.
constexpr Candidate kCandidates[] = {{'\t', '.'}, {'\t', ','}, {';', '.'}, {';', ','},
                                     {',', '.'},  {' ', '.'},  {' ', ','}};

struct WindowLine {
  std::string text;
  std::size_t number = 0;      // 1-based line number
  std::size_t end_offset = 0;  // bytes of the file through this line's ending
};

struct LineClass {
  std::size_t cells = 0;
  bool blank = false;
  bool numeric = false;  // every cell a number (the first may be a date-time)
  bool first_datetime = false;
  bool first_number = false;  // the first cell alone is a number or a date-time
  std::size_t numeric_cells = 0;
  // The same, counting unquoted cells only: a writer quotes a name that reads as a number
  // (csv_writer.h), so a quoted cell above the data is a name, not a damaged value.
  bool first_number_unquoted = false;
  std::size_t unquoted_numeric_cells = 0;
};

const char* fractionSeparators(char delimiter) { return delimiter == ',' ? "." : ".,"; }

bool isNumberText(std::string_view text, char decimal) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  return !text.empty() && parseNumberPrefix(text.data(), end, decimal, v) == end;
}

bool isDateTimeText(std::string_view text, char delimiter) {
  DateTimeValue v;
  const char* end = text.data() + text.size();
  return !text.empty() && parseDateTime(text.data(), end, fractionSeparators(delimiter), v) == end;
}

bool isBlank(std::string_view line, char delimiter) {
  return std::all_of(line.begin(), line.end(),
                     [&](char c) { return c == ' ' || c == '\t' || c == delimiter; });
}

LineClass classify(std::string_view line, const Candidate& c) {
  LineClass out;
  if (isBlank(line, c.delimiter)) {
    out.blank = true;
    return out;
  }
  const std::vector<TextCell> cells = splitTextCells(line, c.delimiter);
  out.cells = cells.size();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    bool ok = isNumberText(cells[i].text, c.decimal);
    if (!ok && i == 0 && isDateTimeText(cells[i].text, c.delimiter)) {
      ok = true;
      out.first_datetime = true;
    }
    if (i == 0) out.first_number = ok;
    if (i == 0) out.first_number_unquoted = ok && !cells[i].quoted;
    if (ok) ++out.numeric_cells;
    if (ok && !cells[i].quoted) ++out.unquoted_numeric_cells;
  }
  out.numeric = out.numeric_cells == out.cells;
  return out;
}

struct Evaluation {
  std::size_t support = 0;  // numeric lines with `cells` cells
  std::size_t cells = 0;
  std::size_t data_start = 0;  // index into the window
  bool names_match = false;
};

// The cells of a names row, trying the other natural splits for a space-delimited file
// ("Time (s)   Ax (V)" has spaces inside its names).
std::vector<TextCell> namesCells(std::string_view line, char delimiter, std::size_t expected) {
  std::vector<TextCell> cells = splitTextCells(line, delimiter);
  if (cells.size() == expected || delimiter != ' ') return cells;
  std::vector<TextCell> by_tab = splitTextCells(line, '\t');
  if (by_tab.size() == expected) return by_tab;
  // Runs of two or more spaces (fixed-width text).
  std::vector<TextCell> wide;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= n) break;
    const std::size_t start = i;
    while (i < n && !(line[i] == '\t' || (line[i] == ' ' && (i + 1 >= n || line[i + 1] == ' ' ||
                                                             line[i + 1] == '\t')))) {
      ++i;
    }
    wide.push_back({line.substr(start, i - start), start, false});
  }
  return wide.size() == expected ? wide : cells;
}

bool isNamesRow(std::string_view line, const Candidate& c, std::size_t columns) {
  const std::vector<TextCell> cells = namesCells(line, c.delimiter, columns);
  if (cells.size() != columns) return false;
  return std::none_of(cells.begin(), cells.end(), [&](const TextCell& cell) {
    return !cell.quoted &&
           (isNumberText(cell.text, c.decimal) || isDateTimeText(cell.text, c.delimiter));
  });
}

Evaluation evaluate(const std::vector<WindowLine>& window, std::size_t usable, const Candidate& c) {
  Evaluation e;
  std::vector<LineClass> classes;
  classes.reserve(usable);
  std::map<std::size_t, std::size_t> by_cells;
  for (std::size_t i = 0; i < usable; ++i) {
    classes.push_back(classify(window[i].text, c));
    if (classes.back().numeric) ++by_cells[classes.back().cells];
  }
  for (const auto& [cells, count] : by_cells) {
    if (count >= e.support) {  // ties go to more cells
      e.support = count;
      e.cells = cells;
    }
  }
  if (e.support == 0) return e;
  for (std::size_t i = 0; i < usable; ++i) {
    if (classes[i].numeric && classes[i].cells == e.cells) {
      e.data_start = i;
      break;
    }
  }
  for (std::size_t i = e.data_start; i-- > 0;) {
    if (classes[i].blank) continue;
    e.names_match = isNamesRow(window[i].text, c, e.cells);
    break;
  }
  return e;
}

bool better(const Evaluation& a, const Evaluation& b) {
  if (a.support != b.support) return a.support > b.support;
  if (a.names_match != b.names_match) return a.names_match;
  return a.cells > b.cells;
}

// A header line just above the data that is really a damaged data row (a typo, a missing
// cell): it is handed to the streaming reader, which reports it with its position, instead of
// being taken as metadata and silently skipped.
bool looksLikeBrokenRow(std::string_view line, const Candidate& c, std::size_t columns) {
  const LineClass k = classify(line, c);
  if (k.blank || k.numeric) return !k.blank;
  if (k.first_number_unquoted) return k.cells >= 2 || columns == 1;
  // "x\t2.0\t3.0\t...": a row whose first cell is damaged (a metadata line rarely holds
  // several numbers and as many cells as the data).
  return columns >= 3 && k.cells == columns && 2 * k.unquoted_numeric_cells >= columns - 1;
}

Error noNumbersError(const std::string& path, const std::vector<WindowLine>& window,
                     bool whole_file) {
  const std::size_t next = window.empty() ? 1 : window.back().number + 1;
  if (whole_file) {
    return Error::at(path, next, 1, "rows of numbers (after an optional header)",
                     "the end of the file, with no row of numbers in its " +
                         std::to_string(window.size()) + " lines");
  }
  return Error::at(path, next, 1,
                   "rows of numbers within the first " + std::to_string(window.size()) + " lines",
                   "none (is this a session file?)");
}

}  // namespace

std::vector<TextCell> splitTextCells(std::string_view line, char delimiter) {
  std::vector<TextCell> cells;
  const std::size_t n = line.size();
  std::size_t i = 0;
  if (delimiter == ' ') {
    while (true) {
      while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= n) break;
      const std::size_t start = i;
      bool quoted = false;
      std::size_t text_begin = start;
      std::size_t text_end = 0;
      if (line[i] == '"') {
        quoted = true;
        text_begin = ++i;
        while (i < n && !(line[i] == '"' && !(i + 1 < n && line[i + 1] == '"'))) {
          i += line[i] == '"' ? 2 : 1;
        }
        text_end = std::min(i, n);
        if (i < n) ++i;
      }
      while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
      if (!quoted) text_end = i;
      cells.push_back({line.substr(text_begin, text_end - text_begin), text_begin, quoted});
      if (cells.size() == 2 && !cells[0].quoted && !quoted) {
        const char* b = line.data() + cells[0].offset;
        const char* e = line.data() + i;
        DateTimeValue v;
        if (isDateOnly(b, line.data() + cells[0].offset + cells[0].text.size()) &&
            parseDateTime(b, e, ".,", v) == e) {
          cells.pop_back();
          cells[0].text = line.substr(cells[0].offset, i - cells[0].offset);
        }
      }
    }
    return cells;
  }
  while (true) {
    while (i < n && (line[i] == ' ' || (line[i] == '\t' && delimiter != '\t'))) ++i;
    std::size_t text_begin = i;
    std::size_t text_end = i;
    bool quoted = false;
    if (i < n && line[i] == '"') {
      quoted = true;
      text_begin = ++i;
      while (i < n && !(line[i] == '"' && !(i + 1 < n && line[i + 1] == '"'))) {
        i += line[i] == '"' ? 2 : 1;
      }
      text_end = std::min(i, n);
      while (i < n && line[i] != delimiter) ++i;
    } else {
      while (i < n && line[i] != delimiter) ++i;
      text_end = i;
      while (text_end > text_begin && (line[text_end - 1] == ' ' || line[text_end - 1] == '\t')) {
        --text_end;
      }
    }
    cells.push_back({line.substr(text_begin, text_end - text_begin), text_begin, quoted});
    if (i >= n) break;
    ++i;  // the delimiter
    // One trailing delimiter (perhaps followed by spaces) makes no empty last cell.
    if (line.find_first_not_of(' ', i) == std::string_view::npos) break;
  }
  return cells;
}

std::string headerText(const TextCell& cell, TextEncoding encoding) {
  std::string text(cell.text);
  if (cell.quoted) {
    for (std::size_t p = text.find("\"\""); p != std::string::npos; p = text.find("\"\"", p + 1)) {
      text.erase(p, 1);
    }
  }
  return toUtf8(text, encoding);
}

Result<TextLayout> sniffTextLayout(const std::string& path, const SniffOptions& options,
                                   const LineReaderOptions& line_options) {
  auto opened = LineReader::open(path, line_options);
  if (!opened) return opened.error();
  LineReader& reader = **opened;
  if (reader.fileSize() == 0) {
    return Error::at(path, 1, 1, "a header or rows of numbers", "an empty file");
  }

  std::vector<WindowLine> window;
  std::size_t window_bytes = 0;
  bool whole_file = false;
  std::string_view line;
  while (window.size() < options.max_lines && window_bytes < options.max_bytes) {
    if (!reader.next(line)) {
      if (reader.hasError()) return reader.error();
      whole_file = true;
      break;
    }
    window.push_back({std::string(line), reader.lineNumber(), reader.bytesConsumed()});
    window_bytes += line.size() + 1;
  }
  const bool last_unterminated = whole_file && reader.lastLineUnterminated();

  TextLayout layout;
  if (!window.empty()) {
    std::string& first = window.front().text;
    if (looksLikeUtf16(first)) {
      return Error::at(path, 1, 1, "UTF-8 or Windows-1252 text",
                       "UTF-16 text (save the file as UTF-8 or \"Text (tab delimited)\")");
    }
    if (std::string_view(first).substr(0, 3) == kUtf8Bom) {
      first.erase(0, 3);
      layout.bom = true;
    }
  }
  const bool utf8 = std::all_of(window.begin(), window.end(),
                                [](const WindowLine& w) { return isValidUtf8(w.text); });
  layout.encoding = utf8 ? TextEncoding::kUtf8 : TextEncoding::kWindows1252;
  for (std::size_t k = 0; k < window.size(); ++k) {
    const std::string& text = window[k].text;
    if (const auto b = findBinaryByte(text)) {
      // A DOS end-of-file mark (Ctrl-Z) closing the file is text, not binary.
      const bool dos_eof =
          whole_file && k + 1 == window.size() && *b + 1 == text.size() && text[*b] == '\x1A';
      if (!dos_eof) {
        char byte[8];
        std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*b]));
        return Error::at(path, window[k].number, characterColumn(text, *b, layout.encoding), "text",
                         std::string("binary data (byte ") + byte + ")");
      }
      window[k].text.pop_back();
    }
  }
  if (std::all_of(window.begin(), window.end(),
                  [](const WindowLine& w) { return isBlank(w.text, ' '); })) {
    return Error::at(path, 1, 1, "a header or rows of numbers", "only blank lines");
  }

  // Rows of a truncated last line must not vote (a short last row would look like a
  // different cell count); it is read, and judged, by the streaming reader.
  std::size_t usable = window.size();
  if (last_unterminated && usable > 1) --usable;
  Evaluation best;
  std::size_t best_index = 0;
  for (int pass = 0; pass < 2 && best.support == 0; ++pass) {
    if (pass == 1) usable = window.size();  // a one-line file: its only line votes
    for (std::size_t c = 0; c < std::size(kCandidates); ++c) {
      const Evaluation e = evaluate(window, usable, kCandidates[c]);
      if (e.support > 0 && (best.support == 0 || better(e, best))) {
        best = e;
        best_index = c;
      }
    }
  }
  if (best.support == 0) return noNumbersError(path, window, whole_file);
  const Candidate cand = kCandidates[best_index];
  layout.delimiter = cand.delimiter;
  layout.decimal = cand.decimal;
  layout.columns = best.cells;

  std::size_t start = best.data_start;
  for (std::size_t i = start; i-- > 0;) {
    if (isBlank(window[i].text, cand.delimiter) ||
        !looksLikeBrokenRow(window[i].text, cand, best.cells))
      break;
    start = i;
  }
  layout.first_data_line = window[start].number;
  layout.header_bytes = start == 0 ? 0 : window[start - 1].end_offset;
  layout.first_is_datetime = classify(window[best.data_start].text, cand).first_datetime;

  // Names row and metadata.
  std::size_t names_index = start;
  for (std::size_t i = start; i-- > 0;) {
    if (isBlank(window[i].text, cand.delimiter)) continue;
    if (isNamesRow(window[i].text, cand, best.cells)) names_index = i;
    break;
  }
  if (names_index < start) {
    layout.names_line = window[names_index].number;
    for (const TextCell& cell : namesCells(window[names_index].text, cand.delimiter, best.cells)) {
      layout.headers.push_back(headerText(cell, layout.encoding));
    }
  }
  for (std::size_t i = 0; i < start; ++i) {
    if (i == names_index || isBlank(window[i].text, cand.delimiter)) continue;
    const std::string_view text = window[i].text;
    const auto first_char = text.find_first_not_of(" \t");
    if (first_char == std::string_view::npos || text[first_char] != '#') {
      layout.comment_metadata_only = false;
    }
    layout.metadata.push_back(parseMetadataLine(text, cand.delimiter, layout.encoding));
  }
  if (const auto rate = headerSampleRate(layout.metadata, layout.decimal)) {
    layout.header_rate_hz = rate->rate_hz;
    layout.header_rate_key = rate->key;
  }

  // The window's data rows, parsed, to find the time column.
  std::vector<std::vector<double>> rows;
  std::vector<NumberShape> first_shapes;
  layout.resolutions.assign(best.cells, PrintResolution());
  std::int64_t ns0 = 0;
  for (std::size_t i = best.data_start; i < usable; ++i) {
    const std::vector<TextCell> cells = splitTextCells(window[i].text, cand.delimiter);
    if (cells.size() != best.cells) break;
    std::vector<double> values(cells.size());
    bool ok = true;
    for (std::size_t k = 0; k < cells.size() && ok; ++k) {
      const char* b = cells[k].text.data();
      const char* e = b + cells[k].text.size();
      if (k == 0 && layout.first_is_datetime) {
        DateTimeValue dt;
        ok = parseDateTime(b, e, fractionSeparators(cand.delimiter), dt) == e;
        if (rows.empty()) ns0 = dt.ns;
        values[0] = static_cast<double>(dt.ns - ns0) * 1e-9;
      } else {
        ok = parseNumberPrefix(b, e, cand.decimal, values[k]) == e;
        const NumberShape shape = numberShape(b, e, cand.decimal);
        layout.resolutions[k].observe(shape);
        if (k == 0) first_shapes.push_back(shape);
      }
    }
    if (!ok) break;
    rows.push_back(std::move(values));
  }
  layout.window_rows = rows.size();
  if (!rows.empty()) {
    const std::size_t first = best.data_start;
    const std::size_t last = first + rows.size() - 1;
    const std::size_t begin = first == 0 ? 0 : window[first - 1].end_offset;
    layout.bytes_per_row =
        static_cast<double>(window[last].end_offset - begin) / static_cast<double>(rows.size());
  }

  for (std::size_t k = 0; k < layout.headers.size(); ++k) {
    if (isTimeHeader(layout.headers[k]) && !(k > 0 && layout.first_is_datetime)) {
      layout.time_column = k;
      layout.time_named = true;
      if (const auto unit = timeUnitSeconds(unitInHeader(layout.headers[k]))) {
        layout.time_unit_s = *unit;
      }
      break;
    }
  }
  if (!layout.time_column && layout.first_is_datetime) layout.time_column = 0;
  const bool first_is_channel =
      !layout.headers.empty() && recogniseChannelName(layout.headers[0]).has_value();
  if (!layout.time_column && !first_is_channel && rows.size() >= 3 && layout.columns >= 2) {
    TimeTracker tracker;
    bool increasing = true;
    for (std::size_t r = 0; r < rows.size() && increasing; ++r) {
      increasing = (r == 0 || rows[r][0] > rows[r - 1][0]) &&
                   tracker.add(rows[r][0], layout.resolutions[0].quantum(first_shapes[r])) ==
                       TimeTracker::Verdict::kOk;
    }
    if (increasing && tracker.uniform() && tracker.finish({}).has_value()) layout.time_column = 0;
  }

  // LabVIEW graph export: every even column repeats the first one's times. Decided on the
  // first rows; the streaming reader checks every row and reports one that disagrees.
  if (layout.time_column == 0u && layout.columns >= 4 && layout.columns % 2 == 0 && !rows.empty()) {
    bool same = true;
    for (std::size_t r = 0; r < rows.size() && r < 4; ++r) {
      const std::vector<double>& row = rows[r];
      for (std::size_t k = 2; k < row.size() && same; k += 2) {
        same = std::abs(row[k] - row[0]) <= 1e-9 * std::max(1.0, std::abs(row[0]));
      }
    }
    for (std::size_t k = 2; k < layout.headers.size() && same; k += 2) {
      const std::string key = foldKey(layout.headers[k]);
      same = isTimeHeader(layout.headers[k]) || key.rfind("time", 0) == 0 ||
             key.rfind("temps", 0) == 0 || layout.headers[k] == layout.headers[0];
    }
    layout.pairs = same;
  }
  return layout;
}

}  // namespace geste::io
