#pragma once
// Streams the data rows of a delimited text file once, after the sniffer has said how it is
// written: the hot loop of the text readers.
//
// Fast path: one pointer walk per line, each cell parsed in place by fast_float with the
// file's decimal separator, the row committed to the column vectors in one go. Anything the
// fast path does not accept (a quoted cell, a blank line, a bad cell) goes to the slow path,
// which splits the line properly and either accepts it or says exactly what is wrong and where.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/io/bad_rows.h"
#include "core/io/column_plan.h"
#include "core/io/datetime_parse.h"
#include "core/io/line_reader.h"
#include "core/io/text_sniffer.h"
#include "core/io/time_tracker.h"

namespace geste::io {

// The parallel read: the file cut at line ends into parts of 1 MB, each read by the fast path
// on the next free thread and appended to the channels in file order (row_streamer_parallel.cpp).
// It gives the single pass's session
// bit for bit or steps aside: a part that meets anything the fast path does not take (a blank
// or quoted line, a bad cell, an unterminated last line, a time that does not increase, a
// time column printed with varying decimals) makes the whole file go through the single pass,
// which says what and where.
struct ParallelReadOptions {
  int threads = 0;                           // 0 = one per core, 1 = the single pass only
  std::size_t min_bytes = std::size_t{16} << 20;  // smaller files: the single pass [bytes]
};

class RowStreamer {
 public:
  RowStreamer(std::string path, const TextLayout& layout, ColumnPlan& plan);

  // Rows that do not parse are left out and logged there instead of failing the read
  // (ReadOptions::skip_bad_rows); nullptr (the default) refuses the file at the first one.
  void setBadRowLog(BadRowLog* log) { bad_rows_ = log; }

  // Reads every data row. The plan's channels receive the values; the tracker the times.
  Status run(const ProgressCallback& progress, const LineReaderOptions& line_options = {},
             const ParallelReadOptions& parallel = {});
  // How many parts the last run() read in parallel (0 = the single pass).
  std::size_t parallelParts() const { return parallel_parts_; }

  std::size_t rows() const { return rows_; }
  TimeTracker& tracker() { return tracker_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The first row's date-time, when the time column holds date-times.
  const std::optional<DateTimeValue>& firstDateTime() const { return first_datetime_; }
  // Estimated rows the vectors were reserved for.
  std::size_t reservedRows() const { return reserved_rows_; }

 private:
  enum class RowOutcome { kRow, kBlank, kTruncated };
  enum class PartOutcome { kDone, kDeclined, kCancelled };
  struct PartRows;

  // row_streamer_parallel.cpp. nullopt: the file is for the single pass (the channels are
  // left empty for it); otherwise the outcome of the whole read.
  std::optional<Status> tryParallel(const ProgressCallback& progress,
                                    const LineReaderOptions& line_options,
                                    const ParallelReadOptions& parallel);
  // Bytes [begin, end) of the file (whole lines) by the fast path into `rows`.
  PartOutcome readPart(std::size_t begin, std::size_t end, const LineReaderOptions& line_options,
                       PartRows& rows);
  // Appends a part's rows to the channels and its times to the tracker, in file order.
  bool commitPart(const PartRows& rows);
  // The channels reserved for the rows a file of this size holds, and the tracker reset.
  void reserveChannels(std::size_t file_bytes);

  bool parseFast(std::string_view line);
  Result<RowOutcome> parseSlow(std::string_view line, bool unterminated);
  bool parseDateTimeCell(const char* p, const char* end, const char*& q);
  Status commit(std::string_view line);
  // True when `why` is a damaged row's error and a log takes it (the row is then skipped).
  // Without a log, marks it as fixed by skip_bad_rows, so that a door can offer the option.
  bool leaveOut(Error& why);
  Error cellError(std::string_view line, std::size_t offset, std::string_view expected,
                  std::string_view found) const;
  int lastCellFractionDigits(const char* b, const char* e) const;
  bool looksCutShort(int fraction_digits) const;
  void noteTruncated(std::string_view line, std::size_t offset, const std::string& expected,
                     const std::string& found);

  std::string path_;
  const TextLayout& layout_;
  ColumnPlan& plan_;
  std::size_t n_ = 0;
  char delimiter_ = '\t';
  char decimal_ = '.';
  const char* fraction_separators_ = ".,";
  std::size_t time_column_ = static_cast<std::size_t>(-1);
  double time_unit_s_ = 1.0;

  std::vector<std::vector<double>*> sinks_;  // per column: its channel's values, or nullptr
  std::vector<double> row_;                  // the row being parsed
  double row_quantum_ = 1.0;                 // printed resolution of its time cell [file unit]
  int row_quantum_exponent_ = 0;             // the same as a power of ten when fixed-decimal
  PrintResolution time_resolution_;          // of the time column, from the window on
  std::size_t time_offset_ = 0;              // byte offset of its time cell in the line
  int row_last_fraction_ = -1;        // fraction digits of its last cell (-1 = exponent form)
  std::size_t last_cell_offset_ = 0;  // byte offset of its last cell
  int prev_fraction_[2] = {-2, -2};   // the same for the two rows before (-2 = none)

  // Date-time time column.
  std::int64_t ns0_ = 0;
  std::int64_t day_offset_ns_ = 0;
  std::int64_t prev_ns_ = 0;
  std::optional<DateTimeValue> first_datetime_;

  std::size_t line_number_ = 0;
  std::size_t blank_line_ = 0;  // first blank line after the data began; 0 = none
  std::size_t rows_ = 0;
  std::size_t reserved_rows_ = 0;
  std::size_t parallel_parts_ = 0;
  TimeTracker tracker_;
  std::optional<Error> truncation_;  // the last line, cut short by the end of the file
  std::vector<std::string> warnings_;
  BadRowLog* bad_rows_ = nullptr;
};

}  // namespace geste::io
