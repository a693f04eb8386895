#pragma once
// The one entry point for reading a session file: detects the format (NI text, LabVIEW .lvm,
// CSV) and hands it to that reader. Every door (CLI, GUI, tests) reads files through this.

#include <optional>
#include <string>
#include <string_view>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/channel_names.h"
#include "core/model/session.h"

namespace geste::io {

struct ReadOptions {
  // Sample rate [Hz] for a file without a time column (--rate); required then. With a time
  // column the file's times are used and a disagreeing --rate is reported as a warning.
  std::optional<double> rate_hz;
  // --columns: one role per file column; overrides header recognition entirely.
  std::optional<ColumnSpec> columns;
  // nullopt to detect, or the reader to use (kNiText, kLvm, kCsv; kSimulated has none).
  std::optional<SessionFormat> format;
  // Fraction of the file's bytes read; return false to cancel (the read then fails with
  // ErrorKind::kCancelled and returns no partial session).
  ProgressCallback progress;
  // Threads reading a large delimited text file [count]: 0 = one per core, 1 = a single pass.
  // The session does not depend on it (row_streamer.h, ParallelReadOptions).
  int threads = 0;
  // Leave out a data row that does not parse (a wrong number of cells, a cell that is not a
  // number, a time that does not increase) instead of refusing the file: each is counted in
  // Session::skipped_rows and the first ones listed in the warnings with FILE:LINE:COLUMN and
  // what was expected (bad_rows.h). Off by default, so that damage is never passed over
  // unless asked for; the error of a row it would have left out has fixed_by =
  // Option::kSkipBadRows, so a door can offer it. Header, layout and column-name problems
  // still refuse the file: no row can be trusted when those are wrong.
  bool skip_bad_rows = false;

  // False (with the reason in *why) for a rate that is not a positive finite number, a
  // negative thread count or a format no reader makes.
  bool isValid(std::string* why) const;
};

Result<Session> readSession(const std::string& path, const ReadOptions& options = {});

// The same readers on bytes already in memory (the fuzzers' door; a file a caller holds):
// `name` stands for the path in messages and in the format's choice (its extension), and the
// bytes are read in place, one pass, never copied. The detection is the file reader's: an LVM
// signature or a .lvm name, else delimited text.
Result<Session> readSessionBytes(std::string_view bytes, const std::string& name,
                                 const ReadOptions& options = {});

}  // namespace geste::io
