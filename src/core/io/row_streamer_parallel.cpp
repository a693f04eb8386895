// The parallel read of RowStreamer (row_streamer.h): the file cut into parts of 1 MB at line
// ends; every thread takes the next part, reads it by the fast path into a buffer of its
// own, and the part that completes the file's order is appended to the channels (and its
// times given to the TimeTracker) by whichever thread finished it. So the channels grow in
// file order exactly as in the single pass, the tracker sees every time in row order (it
// decides uniformity by intersecting every row's interval), and only a few parts' buffers
// exist at a time (at most 2 per thread ahead of the append; memory stays the single pass's
// plus ≈ 1 MB per buffer). Rejected, measured: counting the line ends first to read every part
// straight into its place (a second read of the file plus a zero-fill of the channels before
// they are written: 20 % slower here), and parts read whole into their own vectors then
// appended (the session's memory doubled while it lasts).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "core/common/huge_pages.h"
#include "core/common/parallel.h"
#include "core/io/cell_parse.h"
#include "core/io/row_streamer.h"

namespace geste::io {
namespace {

// A read-only descriptor for pread() (the part edges found, the last byte checked), closed
// on scope exit.
class ReadOnlyFile {
 public:
  explicit ReadOnlyFile(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY)) {}
  ~ReadOnlyFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::size_t size() const {
    struct stat st {};
    return ::fstat(fd_, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
  }

  // Bytes [offset, offset + size) into `out`; the count read (short at the end of the file),
  // or -1 on a read error.
  long read(std::size_t offset, char* out, std::size_t size) const {
    std::size_t got = 0;
    while (got < size) {
      const ssize_t r = ::pread(fd_, out + got, size - got, static_cast<off_t>(offset + got));
      if (r < 0) return -1;
      if (r == 0) break;
      got += static_cast<std::size_t>(r);
    }
    return static_cast<long>(got);
  }

 private:
  int fd_ = -1;
};

// The offset just after the first '\n' at or after `from`, looking at most `limit` bytes;
// nullopt when there is none (a line longer than the limit, or the end of the file).
std::optional<std::size_t> lineStartAfter(const ReadOnlyFile& file, std::size_t from,
                                          std::size_t limit, std::vector<char>& buffer) {
  std::size_t looked = 0;
  while (looked < limit) {
    const std::size_t want = std::min(buffer.size(), limit - looked);
    const long got = file.read(from + looked, buffer.data(), want);
    if (got <= 0) return std::nullopt;
    const auto n = static_cast<std::size_t>(got);
    if (const void* nl = std::memchr(buffer.data(), '\n', n)) {
      const auto at = static_cast<std::size_t>(static_cast<const char*>(nl) - buffer.data());
      return from + looked + at + 1;
    }
    looked += n;
  }
  return std::nullopt;
}

// Rows between two looks at the stop flag [rows].
constexpr std::size_t kCheckEveryRows = std::size_t{1} << 14;
// The bytes of a part: big enough that handing parts out costs nothing, small enough that a
// part's rows stay in the cache until they are appended (measured on the 20-minute bench
// session: 150-156 ms with 1 MB parts, 168-198 ms with 4 MB, 150-164 ms with 512 KB) [bytes].
constexpr std::size_t kPartBytes = std::size_t{1} << 20;

}  // namespace

// One part's rows, as readPart leaves them for commitPart: per file column its values (empty
// for a column that is not a channel), and the time column's times [s] with the power of ten
// of each one's last printed decimal.
struct RowStreamer::PartRows {
  std::vector<std::vector<double>> values;
  std::vector<double> times;
  std::vector<std::int8_t> time_quantum_exponents;
  std::size_t rows = 0;
  std::size_t first_line = 0;  // header lines to skip (the first part only)
  std::atomic<bool>* stop = nullptr;

  void clear() {
    for (std::vector<double>& v : values) v.clear();
    times.clear();
    time_quantum_exponents.clear();
    rows = 0;
  }
};

RowStreamer::PartOutcome RowStreamer::readPart(std::size_t begin, std::size_t end,
                                               const LineReaderOptions& line_options,
                                               PartRows& out) {
  LineReaderOptions options = line_options;
  options.begin_offset = begin;
  options.end_offset = end;
  auto opened = LineReader::open(path_, options);
  if (!opened) return PartOutcome::kDeclined;  // the single pass says why
  LineReader& reader = **opened;
  out.clear();
  std::string_view line;
  while (reader.next(line)) {
    if (reader.lineNumber() <= out.first_line) continue;
    if (begin == 0 && reader.lineNumber() == 1 && layout_.bom && line.substr(0, 3) == kUtf8Bom) {
      line.remove_prefix(3);
    }
    // An unterminated last line or a line the fast path does not take: the single pass's.
    if (reader.lastLineUnterminated() || !parseFast(line)) return PartOutcome::kDeclined;
    for (std::size_t c = 0; c < n_; ++c) {
      if (sinks_[c] != nullptr) {
        out.values[c].push_back(row_[c]);
        continue;
      }
      const ColumnRole role = plan_.roles[c];
      if (role == ColumnRole::kTime) {
        if (row_quantum_exponent_ < std::numeric_limits<std::int8_t>::min() ||
            row_quantum_exponent_ > std::numeric_limits<std::int8_t>::max()) {
          return PartOutcome::kDeclined;
        }
        out.times.push_back(row_[c] * time_unit_s_);  // as commit() gives it to the tracker
        out.time_quantum_exponents.push_back(static_cast<std::int8_t>(row_quantum_exponent_));
      } else if (role == ColumnRole::kPairTime) {
        const double t = row_[time_column_];
        if (std::abs(row_[c] - t) > std::max(row_quantum_, 1e-9 * std::max(1.0, std::abs(t)))) {
          return PartOutcome::kDeclined;
        }
      }
    }
    if (++out.rows % kCheckEveryRows == 0 && out.stop->load(std::memory_order_relaxed)) {
      return PartOutcome::kCancelled;
    }
  }
  return reader.hasError() ? PartOutcome::kDeclined : PartOutcome::kDone;
}

bool RowStreamer::commitPart(const PartRows& part) {
  for (std::size_t c = 0; c < n_; ++c) {
    if (std::vector<double>* sink = sinks_[c]) {
      sink->insert(sink->end(), part.values[c].begin(), part.values[c].end());
    }
  }
  for (std::size_t i = 0; i < part.times.size(); ++i) {
    if (tracker_.add(part.times[i], pow10i(part.time_quantum_exponents[i]) * time_unit_s_) !=
        TimeTracker::Verdict::kOk) {
      return false;  // the single pass names the row
    }
  }
  rows_ += part.rows;
  return true;
}

std::optional<Status> RowStreamer::tryParallel(const ProgressCallback& progress,
                                               const LineReaderOptions& line_options,
                                               const ParallelReadOptions& parallel) {
  parallel_parts_ = 0;
  // Date-times carry a state from row to row (the day of a time of day past midnight).
  if (layout_.first_is_datetime || n_ == 0) return std::nullopt;
  // Bytes in memory are read in a single pass: the parts' reader works on a file.
  if (line_options.bytes) return std::nullopt;
  ReadOnlyFile file(path_);
  if (!file.ok()) return std::nullopt;
  const std::size_t size = file.size();
  const std::size_t data_begin = std::min(layout_.header_bytes, size);
  if (size - data_begin < parallel.min_bytes) return std::nullopt;
  // An unterminated last line is the single pass's (is it cut short?): known before reading.
  if (char last = 0; file.read(size - 1, &last, 1) != 1 || last != '\n') return std::nullopt;

  // The parts: edges every kPartBytes (at least 4 parts per thread), moved to line starts.
  const int wanted = parallelWorkerCount(parallel.threads, 64);
  if (wanted < 2) return std::nullopt;
  const std::size_t part_bytes = std::clamp<std::size_t>(
      (size - data_begin) / (4 * static_cast<std::size_t>(wanted)), 1, kPartBytes);
  std::vector<std::size_t> edges{0};
  {
    std::vector<char> buffer(std::size_t{64} << 10);
    for (std::size_t guess = data_begin + part_bytes; guess < size; guess += part_bytes) {
      const auto edge = lineStartAfter(file, std::max(guess, edges.back()),
                                       line_options.max_line_bytes + 1, buffer);
      if (!edge) return std::nullopt;  // a line longer than the longest accepted
      if (*edge >= size) break;
      if (*edge > edges.back()) edges.push_back(*edge);
      guess = std::max(guess, *edge);
    }
    edges.push_back(size);
  }
  const std::size_t parts = edges.size() - 1;
  if (parts < 2) return std::nullopt;
  const int workers = parallelWorkerCount(parallel.threads, parts);

  if (!reportProgress(progress, 0.0)) return Status(Error::cancelled());
  reserveChannels(size);  // as the single pass: growing in place, never reallocated
  rows_ = 0;

  // Parts in flight: part j uses slot j % slots, taken only once part j - slots is appended.
  const std::size_t slots = 2 * static_cast<std::size_t>(workers) + 1;
  std::atomic<bool> stop{false};
  std::vector<PartRows> rows(slots);
  std::vector<std::size_t> ready(slots, static_cast<std::size_t>(-1));  // part read in a slot
  for (PartRows& r : rows) {
    r.values.resize(n_);
    r.stop = &stop;
  }
  std::vector<std::unique_ptr<RowStreamer>> parsers;  // one per worker: row buffer, resolution
  for (int w = 0; w < workers; ++w) {
    parsers.push_back(std::make_unique<RowStreamer>(path_, layout_, plan_));
  }
  std::mutex mutex;  // guards next_part, appended, appending, ready, outcome
  std::condition_variable changed;
  std::size_t next_part = 0, appended = 0;
  bool appending = false;
  PartOutcome outcome = PartOutcome::kDone;

  const auto finish = [&](PartOutcome o, std::unique_lock<std::mutex>&) {
    if (outcome == PartOutcome::kDone) outcome = o;
    stop.store(true);
    changed.notify_all();
  };
  parallelFor(static_cast<std::size_t>(workers), workers, [&](std::size_t, int worker) {
    RowStreamer& parser = *parsers[static_cast<std::size_t>(worker)];
    std::unique_lock lock(mutex);
    while (true) {
      changed.wait(lock, [&] {
        return stop.load() || next_part >= parts || next_part < appended + slots;
      });
      if (stop.load() || next_part >= parts) return true;
      const std::size_t j = next_part++;
      PartRows& mine = rows[j % slots];
      lock.unlock();
      mine.first_line = j == 0 && layout_.first_data_line > 0 ? layout_.first_data_line - 1 : 0;
      const PartOutcome read = parser.readPart(edges[j], edges[j + 1], line_options, mine);
      lock.lock();
      if (read != PartOutcome::kDone) {
        finish(read, lock);
        return true;
      }
      ready[j % slots] = j;
      // Append every part that is next in file order, one appender at a time.
      while (!appending && !stop.load() && appended < parts &&
             ready[appended % slots] == appended) {
        appending = true;
        PartRows& next = rows[appended % slots];
        lock.unlock();
        const bool ok = commitPart(next);
        lock.lock();
        appending = false;
        if (!ok) {
          finish(PartOutcome::kDeclined, lock);
          return true;
        }
        ++appended;
        changed.notify_all();
      }
      if (worker == 0 && progress) {
        const double fraction = static_cast<double>(appended) / static_cast<double>(parts);
        lock.unlock();
        const bool go_on = progress(fraction);
        lock.lock();
        if (!go_on) finish(PartOutcome::kCancelled, lock);
      }
    }
  });

  // The quanta the parts gave their times are the single pass's when its state was fixed-
  // decimal on every row: trailing zeros seen in the window, or one count of decimals all
  // through the file (row_streamer.h, PrintResolution).
  bool declined = outcome == PartOutcome::kDeclined ||
                  (outcome == PartOutcome::kDone && appended != parts);
  if (outcome == PartOutcome::kDone && !declined && plan_.time_column &&
      time_column_ < layout_.resolutions.size()) {
    const bool window_trailing_zero = layout_.resolutions[time_column_].sawTrailingZero();
    const bool same_decimals = std::all_of(parsers.begin(), parsers.end(), [](const auto& p) {
      return p->time_resolution_.sameFractionDigits();
    });
    declined = !window_trailing_zero && !same_decimals;
  }
  if (outcome == PartOutcome::kCancelled || declined) {
    for (std::vector<double>* sink : sinks_) {
      if (sink != nullptr) sink->clear();
    }
    tracker_ = TimeTracker();
    rows_ = 0;
    if (outcome == PartOutcome::kCancelled) return Status(Error::cancelled());
    return std::nullopt;
  }
  parallel_parts_ = parts;
  if (!reportProgress(progress, 1.0)) return Status(Error::cancelled());
  return Status();
}

}  // namespace geste::io
