#pragma once
// The output CSV of docs/cli.md: comma-separated, point decimal, one header row, UTF-8, LF,
// no index column, first column `time_s`; optional `# key: value` metadata lines before the
// header (--with-metadata). Numbers are std::to_chars' shortest round-trip form, so reading
// the file back (readSession, pandas, MATLAB) gives the same doubles bit for bit. The file
// appears whole or not at all (atomic_file.h).

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/common/parallel.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::io {

struct CsvColumn {
  std::string name;                // header text (UTF-8), e.g. "roll_deg"
  std::span<const double> values;  // one per time sample
};

struct CsvWriteOptions {
  // Written as "# key: value" lines before the header, in order (software version,
  // calibration, filter, site...). Empty = none, the default (docs/cli.md: only when asked).
  std::vector<std::pair<std::string, std::string>> metadata;
  // Fraction of the rows written; returning false cancels (nothing is left on disk).
  ProgressCallback progress;
  // Threads formatting the rows [count]: 0 = one per core (std::thread::hardware_concurrency,
  // at most kMaxCsvWriteThreads), 1 = the calling thread only. The bytes written do not
  // depend on it: each thread formats a contiguous block of rows, written in row order.
  int threads = 0;

  bool isValid(std::string* why) const;
};

// The most formatting threads writeCsv uses [count], whatever `threads` asks: each holds a
// block buffer of a few MB.
inline constexpr int kMaxCsvWriteThreads = kMaxParallelThreads;

// time_s (from `time`), then `columns`, each as long as `time`. Refuses invalid options
// (kUsage), and (kProcessing, nothing written) a column of another length and a NaN or infinite
// value, naming the first such column and, in it, the row: every reader of these files refuses
// them, so writing one would make a file nobody can read.
Status writeCsv(const std::string& path, const TimeBase& time,
                const std::vector<CsvColumn>& columns, const CsvWriteOptions& options = {});

// A session's channels, headed "name (unit)" (or "name" without a unit): the reader
// recognises the names and units again.
Status writeSessionCsv(const std::string& path, const Session& session,
                       const CsvWriteOptions& options = {});

// A header cell as CSV writes it: quoted (with doubled quotes) when it holds a comma, a quote,
// a line break or outer spaces, or reads as a number or a date-time.
std::string csvHeaderCell(const std::string& name);

}  // namespace geste::io
