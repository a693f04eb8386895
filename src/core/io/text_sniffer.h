#pragma once
// Works out how a delimited text session is written, from its first lines (the "window"):
// encoding, delimiter, decimal separator, where the header block ends, the column names,
// the metadata pairs, the header's sample rate, and which column (if any) is time.
//
// The rules (docs/file-formats.md):
// - Delimiter and decimal separator: each of tab, ';', ',', spaces (and '.' or ',' as decimal
//   separator when the delimiter is not ',') splits the window's lines; the candidate under
//   which the most lines are rows of numbers with one consistent cell count wins (then: a
//   names row that matches, more columns, then the order tab, ';', ',', spaces).
// - The header block is the lines before the first such row. Its last non-blank line is the
//   column-name row when it has as many cells as the data and none is a number; the other
//   lines are metadata (key, value) pairs, decoded to UTF-8.
// - The time column: one whose header names time (Time, Temps, t (s), ...), else a first column
//   of date-times, else a first column that increases with a constant step in the window.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "core/io/cell_parse.h"
#include "core/io/line_reader.h"
#include "core/io/text_encoding.h"

namespace geste::io {

struct TextLayout {
  TextEncoding encoding = TextEncoding::kUtf8;
  bool bom = false;                  // a UTF-8 byte-order mark starts line 1 (skipped)
  char delimiter = '\t';             // '\t', ';', ',' or ' ' (any run of spaces and tabs)
  char decimal = '.';                // '.' or ','
  std::size_t first_data_line = 0;   // 1-based line number of the first data row
  std::size_t columns = 0;           // cells in every data row
  std::size_t names_line = 0;        // 1-based line of the column-name row; 0 = none
  std::vector<std::string> headers;  // one per column (UTF-8, as written); empty = no names row
  std::vector<std::pair<std::string, std::string>> metadata;  // header pairs, in order (UTF-8)
  bool comment_metadata_only = true;  // every metadata line was a '#' comment (a plain CSV)

  bool first_is_datetime = false;  // the first column holds date-times
  // The column taken as time without --columns, and why.
  std::optional<std::size_t> time_column;
  bool time_named = false;   // its header names time (so it is time even if irregular)
  double time_unit_s = 1.0;  // seconds per unit of the time column ("Time (ms)": 1e-3)
  bool pairs = false;        // LabVIEW graph export: (time, value) per channel

  // How finely each column is printed, learnt from the window's rows (for the time check).
  std::vector<PrintResolution> resolutions;

  // Sample rate from the header ("Sample Rate (Hz)", "Fréquence d'échantillonnage", "dt", ...).
  std::optional<double> header_rate_hz;
  std::string header_rate_key;  // the key it came from, for messages

  // For sizing the column vectors: mean bytes per data row in the window, and the bytes of the
  // header block.
  double bytes_per_row = 0.0;
  std::size_t header_bytes = 0;
  std::size_t window_rows = 0;  // data rows seen in the window
};

// How many lines / bytes the sniffer looks at before deciding.
struct SniffOptions {
  std::size_t max_lines = 1000;      // window length [lines]
  std::size_t max_bytes = 4u << 20;  // window size [bytes]
};

Result<TextLayout> sniffTextLayout(const std::string& path, const SniffOptions& options = {},
                                   const LineReaderOptions& line_options = {});

// One cell of a line split by a layout's delimiter: the text (trimmed, outer quotes removed)
// and its byte offset in the line.
struct TextCell {
  std::string_view text;
  std::size_t offset = 0;
  bool quoted = false;
};

// Splits `line` by `delimiter` (' ' = runs of spaces and tabs; double quotes protect
// delimiters). One trailing delimiter does not make an empty last cell. With spaces as the
// delimiter, a date followed by a time of day is one cell ("2026-12-13 10:31:12").
std::vector<TextCell> splitTextCells(std::string_view line, char delimiter);

// A header cell as a name: outer quotes gone, doubled quotes undone, decoded to UTF-8.
std::string headerText(const TextCell& cell, TextEncoding encoding);

}  // namespace geste::io
