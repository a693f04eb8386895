#pragma once
// The reader of delimited text sessions: NI text as NI MAX, LabVIEW or a spreadsheet saves it,
// and plain CSV. The layout is sniffed from the first lines (text_sniffer.h), then the file is
// streamed once: each line is walked with a pointer and its cells parsed with fast_float into
// per-column vectors reserved from the estimated row count; a uniform time column is checked
// as it goes and never stored (time_tracker.h).

#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/io/line_reader.h"
#include "core/io/row_streamer.h"
#include "core/io/session_reader.h"
#include "core/io/text_sniffer.h"
#include "core/model/session.h"

namespace geste::io {

// Buffers and window of the reader; the defaults are readSession's. Tests and the fuzzer use
// small ones (a 2 MiB line buffer costs milliseconds per file under AddressSanitizer).
struct DelimitedReadTuning {
  LineReaderOptions lines;  // read chunk and longest accepted line [bytes]
  SniffOptions sniff;       // how many lines decide the layout
  // Smaller data than this is read in a single pass whatever ReadOptions::threads says
  // [bytes] (the tests set 0 to read small files in parts).
  std::size_t parallel_min_bytes = ParallelReadOptions{}.min_bytes;
};

// What a delimited text file is called: kCsv for a .csv file or a comma-delimited one with at
// most a names row (and '#' comment lines), kNiText otherwise. The reader and the import
// preview both name a file by this.
SessionFormat delimitedFormat(const std::string& path, const TextLayout& layout);

// `format` names the result (kNiText or kCsv); nullopt = delimitedFormat().
Result<Session> readDelimitedText(const std::string& path, const ReadOptions& options,
                                  std::optional<SessionFormat> format = {},
                                  const DelimitedReadTuning& tuning = {});

}  // namespace geste::io
