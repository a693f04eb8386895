#pragma once
// The LVM parser behind readLvm: fed one line at a time (so the file streams), it follows the
// layout of NI's "LabVIEW Measurement File Format" — file header, then segments, each a
// header, a column-name row and data rows — and finish() turns what it read into a Session.
// Internal to the io module; readLvm is the public door.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/io/bad_rows.h"
#include "core/io/line_reader.h"
#include "core/io/lvm_text.h"
#include "core/io/session_reader.h"
#include "core/model/session.h"

namespace geste::io::lvm {

enum class XColumns { kNo, kOne, kMulti };

inline constexpr std::string_view kSignature = "LabVIEW Measurement";
inline constexpr std::string_view kEndOfHeader = "***End_of_Header***";
inline constexpr std::string_view kStartSpecial = "***Start_Special***";
inline constexpr std::string_view kEndSpecial = "***End_Special***";

// Channels per segment beyond which a header is refused: it bounds what a corrupt Channels
// line can make the reader allocate (a real LabVIEW file has a few dozen at most).
inline constexpr std::size_t kMaxChannels = 65536;

struct CellPos {
  std::size_t line = 0;
  std::size_t column = 0;  // 1-based character column
};

// One column of the data as the column-name row lists them (X_Value columns included, the
// Comment column not), with what the rows held.
struct DataColumn {
  bool is_x = false;            // an X_Value column
  std::string header;           // the column-name row's text (UTF-8); empty without that row
  std::string role;             // the --columns role; empty without --columns
  bool parse = true;            // false: never read (role "-", or the blank X of X_Columns No)
  bool time_candidate = false;  // its values may become the time: kept strictly increasing
  bool has_value = false;
  std::optional<CellPos> first_empty;
  std::vector<double> values;
  std::size_t last_segment = static_cast<std::size_t>(-1);  // segment of the previous value
  double quantum_s = 0.0;  // the coarsest step its printed values can show
};

// One segment header's per-column values; index = the cell's column in the line (cell 0 is
// the key, which sits above data column 0), so values[c] belongs to data column c.
template <typename T>
struct HeaderValues {
  std::size_t line = 0;  // 0 = the header has no such line
  std::vector<std::optional<T>> values;
  std::vector<std::size_t> columns;  // character column of each cell
  std::vector<std::string> texts;    // each cell as written (for messages)
  const std::optional<T>* at(std::size_t c) const {
    return c < values.size() ? &values[c] : nullptr;
  }
};

struct Segment {
  std::size_t line = 0;  // first line of its header
  std::optional<std::size_t> channels;
  CellPos channels_pos;
  HeaderValues<std::uint64_t> samples;
  HeaderValues<double> x0;
  HeaderValues<double> delta_x;
  std::vector<std::string> units;  // Y_Unit_Label, by data column
  std::size_t first_row = 0;
  std::size_t rows = 0;
};

// readLvm with the line reader's buffer sizes chosen by the caller. readLvm uses the defaults
// (1 MiB lines); the fuzzer uses small ones, because under AddressSanitizer zero-filling the
// default 2 MiB buffer costs ~20 ms per file, a hundred times the parse of a fuzz input.
Result<Session> readLvmStream(const std::string& path, const ReadOptions& options,
                              const LineReaderOptions& line_options);

class Parser {
 public:
  Parser(std::string path, const ReadOptions& options);

  // One line of the file without its ending; `line_number` is 1-based. `unterminated` is true
  // for a last line without a line ending.
  Status feed(std::string_view line, std::size_t line_number, bool unterminated);
  // After the last line: checks the file ended in a sensible place and builds the session.
  Result<Session> finish(std::size_t lines_read);

  // What has been read so far, for io::previewSession (session_preview.h), which feeds only
  // the first rows. Read before finish(), which moves the values out.
  const std::vector<DataColumn>& dataColumns() const { return columns_; }
  std::size_t rowsRead() const { return total_rows_; }
  char fieldSeparator() const { return sep_; }
  char decimalSeparator() const { return decimal_; }

 private:
  enum class State { kFileHeader, kBetween, kSegmentHeader, kNames, kData, kSpecial };

  Status signatureLine(std::string_view line);
  Status fileHeaderLine(std::string_view line, std::size_t n);
  Status endFileHeader(std::size_t n);
  Status segmentHeaderLine(std::string_view line, std::size_t n, std::string_view key);
  Status endSegmentHeader(std::string_view line, std::size_t n);
  Status namesRow(std::string_view line, std::size_t n);
  Status dataRow(std::string_view line, std::size_t n, bool unterminated);
  // The row's values into row_values_ / row_present_, or why it is damaged; stores nothing
  // in the columns, so a damaged row can be left out (ReadOptions::skip_bad_rows).
  Status checkDataRow(std::string_view line, std::size_t n, bool unterminated);
  Status numberCell(std::string_view line, std::size_t n, const Cell& cell, double& value);
  Status setUpColumns(std::size_t n);

  // Pieces of finish(), in lvm_session.cpp.
  Result<Session> buildSession(std::size_t lines_read);
  Status chooseTime(Session& session, const std::vector<std::size_t>& kept);
  Status impliedTimeFrom(Session& session, std::size_t reference, const std::string& name);
  void samplesWarnings(Session& session, const std::vector<std::size_t>& kept) const;
  std::string columnName(std::size_t c) const;

  Error errorAt(std::string_view line, std::size_t n, std::size_t byte_offset,
                std::string_view expected, std::string_view found) const;
  Error errorAt(const CellPos& pos, std::string_view expected, std::string_view found) const;
  char decimalFor(std::string_view number_text, std::size_t n);

  std::string path_;
  const ReadOptions& options_;
  State state_ = State::kFileHeader;
  State special_return_ = State::kFileHeader;
  std::size_t special_line_ = 0;
  std::string special_type_;

  // File header.
  std::optional<char> separator_;       // Separator key
  std::optional<char> seen_separator_;  // what the header lines use, when the key is absent
  std::size_t separator_line_ = 0;
  std::optional<char> decimal_key_;  // Decimal_Separator key
  CellPos decimal_pos_;
  char sep_ = '\t';  // the field separator, final once the file header ends
  char decimal_ = '.';
  bool decimal_known_ = false;
  XColumns x_columns_ = XColumns::kOne;

  std::vector<Segment> segments_;
  std::vector<DataColumn> columns_;
  std::size_t channel_count_ = 0;
  bool comment_column_ = false;
  bool names_seen_ = false;
  bool x_ignored_warned_ = false;
  std::size_t total_rows_ = 0;

  std::vector<Cell> cells_;  // reused for every line
  std::vector<double> row_values_;         // the row checkDataRow read, by data column
  std::vector<unsigned char> row_present_;  // 1 where that row has a value
  bool time_per_row_ = false;  // the time is a column of the rows, not X0 and Delta_X
  BadRowLog bad_rows_;
  Session session_;          // metadata and warnings gathered while reading
};

}  // namespace geste::io::lvm
