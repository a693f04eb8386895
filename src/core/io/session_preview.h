#pragma once
// What the readers make of a session file, without reading all of it: the format, encoding,
// delimiter, decimal separator, header block, time column and rate, the role of every column
// (in the words of --columns), and the first rows as parsed. The workbench's import dialog
// shows it and lets the user correct the roles, then reads with ReadOptions::columns and
// ReadOptions::rate_hz (the same path as `geste --columns --rate`).
//
// It reuses the readers' own detection (sniffTextLayout and planColumns for delimited text,
// the LVM Parser fed the first rows), so what the preview says is what readSession() does;
// session_preview_test.cpp reads every test file both ways and compares. Rejected: a parser
// of its own for the preview (two answers to "what is this column?" would drift apart).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "core/model/channel_names.h"
#include "core/model/session.h"

namespace geste::io {

struct PreviewOptions {
  std::size_t max_rows = 20;     // data rows kept for display [rows], >= 1
  std::size_t rate_rows = 1000;  // data rows the rate is estimated from [rows], >= max_rows
  bool isValid(std::string* why) const;
};

// Why a column is the time (or why there is none).
enum class TimeSource {
  kNone,         // no time column: the rate comes from the header or must be given
  kNamedColumn,  // its header names time ("Time (s)", "Temps", "X_Value", ...)
  kDateTimes,    // the first column holds date-times
  kUniformFirst, // the first column increases with a constant step
  kLvmX,         // an LVM X_Value column
  kLvmHeader,    // LVM X_Columns No: X0 and Delta_X of the segment header
};

struct PreviewColumn {
  std::string header;  // as written (UTF-8); empty without a names row
  std::string unit;    // unitInHeader(header): "V" of "Ax (V)"
  // What the reader does with this column, as a --columns role: "time", a channel name
  // (canonical "ax" ... "vcc" when recognised, else the file's name) or "-" (not kept: a
  // graph export's repeated time, LVM X columns beyond the first, empty LVM channels).
  std::string role;
  bool recognised = false;  // the header names this channel or the time
};

struct PreviewRow {
  std::size_t line = 0;             // 1-based line in the file
  std::vector<std::string> cells;   // one per column, trimmed, as written (UTF-8)
  // One per column, as the reader parses it: numbers with the file's decimal separator,
  // date-times as seconds from the first row; NaN where the reader reads no value (an empty
  // LVM cell, the blank X of X_Columns No).
  std::vector<double> values;
};

struct SessionPreview {
  std::string path;
  SessionFormat format = SessionFormat::kNiText;  // as readSession names the session
  std::string encoding = "UTF-8";  // "UTF-8" | "Windows-1252"
  bool bom = false;
  char delimiter = '\t';           // '\t', ';', ',', ' ' (runs of blanks)
  char decimal = '.';
  std::size_t first_data_line = 0;  // 1-based
  std::size_t names_line = 0;       // 1-based; 0 = no names row
  std::vector<std::pair<std::string, std::string>> metadata;  // the header block (UTF-8)

  std::vector<PreviewColumn> columns;  // every column of the file, left to right
  std::optional<std::size_t> time_column;
  TimeSource time_source = TimeSource::kNone;
  double time_unit_s = 1.0;  // seconds per unit of the time column ("Time (ms)": 1e-3)
  bool graph_export = false;  // LabVIEW graph export: (time, value) pairs

  std::optional<double> header_rate_hz;  // from the header block ("Sample Rate (Hz)", Delta_X)
  std::string header_rate_key;
  // The rate the reader will give, judged on the first rate_rows rows: the time column's
  // (nullopt when irregular there), else the header's; nullopt without either.
  std::optional<double> rate_hz;
  // No time column and no rate in the header: reading needs ReadOptions::rate_hz.
  bool needs_rate = false;

  // nameChannels' warnings for these headers: names not recognised, or none at all and the
  // medallion order assumed. Empty when every channel was recognised by name.
  std::vector<std::string> naming_warnings;
  bool order_guessed = false;  // the medallion order ax ay az hx hy hz [vcc] was assumed

  std::vector<PreviewRow> rows;  // the first max_rows data rows

  // The roles above as a --columns spec: reading with it gives the session readSession()
  // gives without it.
  ColumnSpec detectedColumns() const;
};

// Looks at the start of `path` as readSession() would (format detection included). The same
// errors as the reader for a file it refuses in its first lines (FILE:LINE:COLUMN: ...).
Result<SessionPreview> previewSession(const std::string& path, const PreviewOptions& options = {});

// A mapping edited by a user, checked before it reaches the reader: one role per column,
// none empty, no name twice, at most one "time", at least one channel, no ',' in a name
// (a --columns list could not hold it). Errors are kUsage, naming the column (1-based).
Result<ColumnSpec> columnSpecFromRoles(const std::vector<std::string>& roles);

// "tab", "semicolon", "comma", "spaces"; "point", "comma".
std::string delimiterName(char delimiter);
std::string decimalName(char decimal);

}  // namespace geste::io
