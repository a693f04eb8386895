#include "core/io/csv_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <system_error>
#include <thread>

#include "core/common/huge_pages.h"
#include "core/common/parallel.h"
#include "core/io/atomic_file.h"
#include "core/io/cell_parse.h"
#include "core/io/datetime_parse.h"
#include "core/io/shortest_double.h"

namespace geste::io {
namespace {

// The longest shortest-round-trip double, "-2.2250738585072014e-308" [chars]: a row's buffer
// is sized for the worst case, so the hot loop writes through a pointer with no size checks or
// std::string appends (measured: 2-5 % of the single-threaded writer's CPU time; the rest is
// the number formatting, shortest_double.h).
constexpr std::size_t kMaxNumberChars = kMaxShortestDoubleChars;
// One block's buffer, sized for the worst case [bytes]: real rows are 2-3 times shorter. Each
// thread holds one, so memory stays a few MB per thread whatever the file's size (rejected:
// formatting the whole file at once, which doubles the output's size in RAM).
constexpr std::size_t kBlockBytes = std::size_t{4} << 20;
// With threads = 0, a thread is started only for blocks at least this long [rows]: starting
// one costs about as much as formatting a few hundred rows.
constexpr std::size_t kMinAutoBlockRows = 4096;

struct RowSource {
  const TimeBase* time = nullptr;
  const double* explicit_times = nullptr;  // null for a uniform time base
  std::vector<const double*> columns;
};

struct FreeBytes {
  void operator()(char* p) const { std::free(p); }
};

// A block buffer on whole transparent huge pages where the system has them: four 4 MB
// buffers in 4 KiB pages are 4 096 first-touch page faults, ≈ 12 ms on a virtual machine.
std::unique_ptr<char[], FreeBytes> allocateBlockBytes(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  char* p = static_cast<char*>(std::aligned_alloc(kHuge, rounded));
  if (p == nullptr) throw std::bad_alloc();
  adviseHugePages(p, rounded);
  return std::unique_ptr<char[], FreeBytes>(p);
}

struct Block {
  std::unique_ptr<char[], FreeBytes> bytes;
  std::size_t capacity = 0;  // [bytes]
  std::size_t used = 0;      // [bytes]
};

std::size_t maxRowChars(const RowSource& source) {
  return (source.columns.size() + 1) * (kMaxNumberChars + 1);  // numbers + ',' or '\n'
}

// Rows [begin, end) of the CSV body into `block`, exactly as one thread formatting the whole
// file would: the same numbers, the same order.
void formatRows(const RowSource& source, std::size_t begin, std::size_t end, Block& block) {
  // The last number may write scratch bytes past its end (shortest_double.h).
  const std::size_t need = (end - begin) * maxRowChars(source) + kShortestDoubleWriteBytes;
  if (block.capacity < need) {
    block.bytes = allocateBlockBytes(need);
    block.capacity = need;
  }
  char* p = block.bytes.get();
  for (std::size_t i = begin; i < end; ++i) {
    const double t = source.explicit_times ? source.explicit_times[i] : source.time->at(i);
    p = writeShortestDouble(p, t);  // std::to_chars' characters: shortest round trip
    for (const double* column : source.columns) {
      *p++ = ',';
      p = writeShortestDouble(p, column[i]);
    }
    *p++ = '\n';
  }
  block.used = static_cast<std::size_t>(p - block.bytes.get());
}

std::size_t ceilDiv(std::size_t a, std::size_t b) { return (a + b - 1) / b; }

std::string oneLine(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

}  // namespace

bool CsvWriteOptions::isValid(std::string* why) const {
  if (threads < 0) {
    if (why) *why = "threads must be 0 (one per core) or a positive count";
    return false;
  }
  return true;
}

std::string csvHeaderCell(const std::string& name) {
  const char* b = name.data();
  const char* e = b + name.size();
  double number = 0.0;
  DateTimeValue datetime;
  // A name that reads as a number or a date-time is quoted, or the header would look like a
  // (damaged) data row to a reader.
  const bool looks_like_data = !name.empty() && (parseNumberPrefix(b, e, '.', number) == e ||
                                                 parseDateTime(b, e, ".", datetime) == e);
  const bool quote = looks_like_data || name.find_first_of(",\"\r\n") != std::string::npos ||
                     (!name.empty() && (name.front() == ' ' || name.back() == ' '));
  if (!quote) return name;
  std::string out = "\"";
  for (const char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

Status writeCsv(const std::string& path, const TimeBase& time,
                const std::vector<CsvColumn>& columns, const CsvWriteOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  const std::size_t rows = time.size();
  // Everything a user could get wrong is checked before the file is created.
  for (const CsvColumn& column : columns) {
    if (column.values.size() != rows) {
      Error e = Error::processing("column \"" + column.name + "\" has " +
                                  std::to_string(column.values.size()) + " values for " +
                                  std::to_string(rows) + " time samples");
      e.file = path;
      return e;
    }
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(column.values[i])) {
        Error e = Error::processing("column \"" + column.name + "\", row " + std::to_string(i + 1) +
                                    ", is " + (std::isnan(column.values[i]) ? "NaN" : "infinite") +
                                    "; a CSV file holds finite numbers only");
        e.file = path;
        return e;
      }
    }
  }
  const bool explicit_times = !time.isUniform();
  double previous = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = explicit_times ? time.explicitTimesS()[i] : time.at(i);
    // A start so large that start + i / rate rounds to the previous time would write a
    // time_s column no reader can take for time.
    if (!std::isfinite(t) || (i > 0 && !(t > previous))) {
      Error e =
          Error::processing("time sample " + std::to_string(i + 1) + " (" + std::to_string(t) +
                            " s) is not finite or not after the previous one");
      e.file = path;
      return e;
    }
    previous = t;
  }

  auto created = AtomicFile::create(path);
  if (!created) return created.error();
  AtomicFile& file = **created;
  std::string header;
  for (const auto& [key, value] : options.metadata) {
    header += "# " + oneLine(key) + ": " + oneLine(value) + '\n';
  }
  header += "time_s";
  for (const CsvColumn& column : columns) {
    header += ',';
    header += csvHeaderCell(oneLine(column.name));
  }
  header += '\n';
  if (Status s = file.write(header); !s) return s;
  if (!reportProgress(options.progress, 0.0)) return Error::cancelled();

  RowSource source;
  source.time = &time;
  if (explicit_times) source.explicit_times = time.explicitTimesS().data();
  for (const CsvColumn& column : columns) source.columns.push_back(column.values.data());
  const std::size_t max_block_rows = std::max<std::size_t>(1, kBlockBytes / maxRowChars(source));
  const std::size_t min_block_rows = options.threads == 0 ? kMinAutoBlockRows : 1;
  const int threads = parallelWorkerCount(options.threads, kMaxCsvWriteThreads);
  // Rounds of up to `threads` contiguous blocks: this thread formats the first, one started
  // thread each of the others; then a writer thread writes them in row order while the next
  // round is formatted into the other set of blocks (with the fast formatter the writing is a
  // third of the time: measured 47 ms of 150 for an 80 MB file). Rejected: a pool kept across
  // calls (global state for a few thread starts per MB).
  std::vector<Block> sets[2] = {std::vector<Block>(static_cast<std::size_t>(threads)),
                                std::vector<Block>(static_cast<std::size_t>(threads))};
  std::thread writer;  // writing the previous round, if any
  Status written;      // its outcome, read once it has joined
  struct JoinOnExit {  // before ~AtomicFile (declared after it): the writer uses the file
    std::thread& thread;
    ~JoinOnExit() {
      if (thread.joinable()) thread.join();
    }
  } join_on_exit{writer};
  std::size_t done = 0;
  int set = 0;
  while (done < rows) {
    std::vector<Block>& blocks = sets[set];
    const std::size_t remaining = rows - done;
    const std::size_t block_rows = std::clamp(ceilDiv(remaining, blocks.size()),
                                              std::min(min_block_rows, max_block_rows),
                                              max_block_rows);
    const std::size_t block_count = std::min(blocks.size(), ceilDiv(remaining, block_rows));
    auto range = [&](std::size_t b) {
      const std::size_t begin = done + b * block_rows;
      return std::pair{begin, std::min(rows, begin + block_rows)};
    };
    std::vector<std::thread> helpers;
    helpers.reserve(block_count);
    for (std::size_t b = 1; b < block_count; ++b) {
      const auto [begin, end] = range(b);
      try {
        helpers.emplace_back(formatRows, std::cref(source), begin, end, std::ref(blocks[b]));
      } catch (const std::system_error&) {
        formatRows(source, begin, end, blocks[b]);  // no thread to be had: same bytes, slower
      }
    }
    const auto [begin0, end0] = range(0);
    formatRows(source, begin0, end0, blocks[0]);
    for (std::thread& helper : helpers) helper.join();
    if (writer.joinable()) writer.join();
    if (!written) return written;
    auto write_round = [&file, &blocks, block_count, &written] {
      for (std::size_t b = 0; b < block_count && written; ++b) {
        written = file.write({blocks[b].bytes.get(), blocks[b].used});
      }
    };
    try {
      writer = std::thread(write_round);
    } catch (const std::system_error&) {
      write_round();
    }
    done = range(block_count - 1).second;
    if (!reportProgress(options.progress,
                        static_cast<double>(done) / static_cast<double>(rows))) {
      return Error::cancelled();  // ~AtomicFile removes the temporary, once the writer is done
    }
    set ^= 1;
  }
  if (writer.joinable()) writer.join();
  if (!written) return written;
  // The last chance to cancel is before the rename: after it the file is whole and stays.
  if (!reportProgress(options.progress, 1.0)) return Error::cancelled();
  return file.commit();
}

Status writeSessionCsv(const std::string& path, const Session& session,
                       const CsvWriteOptions& options) {
  std::vector<CsvColumn> columns;
  columns.reserve(session.channels.size());
  for (const Channel& c : session.channels) {
    columns.push_back({c.unit.empty() ? c.name : c.name + " (" + c.unit + ")", c.values});
  }
  return writeCsv(path, session.time, columns, options);
}

}  // namespace geste::io
