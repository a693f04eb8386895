// The parallel read of RowStreamer (row_streamer.h): one part of the file per thread, each
// read by the fast path straight into its rows of the channels, or the single pass for all.
//
// Three steps, each on every thread: count the line ends of each part (so each part knows
// its first row before it reads a number), size the channels (one vector per task: the page
// faults of a fresh 70 MB are a tenth of the read on a virtual machine, shared out too), read
// the parts. The times are then fed to the TimeTracker in row order on this thread: it decides
// uniformity by intersecting every row's interval, which needs them in order, and costs a few
// ns per row. Rejected: parts read into their own vectors and then appended (a copy of the
// whole session, and its peak memory doubled while it lasts).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/common/parallel.h"
#include "core/io/cell_parse.h"
#include "core/io/row_streamer.h"

namespace geste::io {
namespace {

// A read-only descriptor for pread() (line ends counted, part edges found), closed on scope
// exit.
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

constexpr std::size_t kScanBytes = std::size_t{1} << 20;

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
      return from + looked + static_cast<std::size_t>(static_cast<const char*>(nl) - buffer.data()) + 1;
    }
    looked += n;
  }
  return std::nullopt;
}

// '\n' in p[0, n). Byte counters per lane over runs of 255 blocks of 16 bytes, which the
// compiler turns into vector compares and subtractions (std::count's one-byte-at-a-time loop
// ran at 3 GB/s, a fifth of the parallel read's time).
std::size_t countNewlines(const char* p, std::size_t n) {
  constexpr std::size_t kLanes = 16, kRun = 255 * kLanes;
  std::size_t count = 0, i = 0;
  for (; i + kRun <= n; i += kRun) {
    unsigned char lanes[kLanes] = {};
    for (std::size_t b = 0; b < kRun; b += kLanes) {
      for (std::size_t k = 0; k < kLanes; ++k) lanes[k] += p[i + b + k] == '\n' ? 1 : 0;
    }
    for (const unsigned char lane : lanes) count += lane;
  }
  for (; i < n; ++i) count += p[i] == '\n' ? 1 : 0;
  return count;
}

// '\n' in bytes [begin, end); nullopt on a read error.
std::optional<std::size_t> countLineEnds(const ReadOnlyFile& file, std::size_t begin,
                                         std::size_t end) {
  std::vector<char> buffer(kScanBytes);
  std::size_t count = 0;
  for (std::size_t at = begin; at < end;) {
    const long got = file.read(at, buffer.data(), std::min(buffer.size(), end - at));
    if (got <= 0) return std::nullopt;
    const auto n = static_cast<std::size_t>(got);
    count += countNewlines(buffer.data(), n);
    at += n;
  }
  return count;
}

// As the single pass asks of its column vectors (row_streamer.cpp): whole 2 MiB pages.
void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

template <typename T>
void sizeColumn(std::vector<T>& v, std::size_t rows) {
  v.clear();
  v.reserve(rows);
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
  v.resize(rows);
}

// Rows between two looks at the cancel flag and the progress [rows].
constexpr std::size_t kCheckEveryRows = std::size_t{1} << 14;

}  // namespace

struct RowStreamer::Part {
  std::size_t begin = 0;         // bytes [begin, end) of the file: whole lines
  std::size_t end = 0;
  std::size_t header_lines = 0;  // lines before the data (the first part only)
  std::size_t first_row = 0;     // its first row in the session
  std::size_t rows = 0;          // rows it holds: its line ends, minus the header lines
  std::unique_ptr<RowStreamer> parser;  // its own row buffer and print resolutions
  // Where its rows go, shared by every part: per file column the channel's values (nullptr
  // for the others), the time column [s] and the power of ten of each time's last decimal.
  const std::vector<double*>* values = nullptr;
  double* times = nullptr;
  std::int8_t* time_quantum_exponents = nullptr;
  std::atomic<bool>* stop = nullptr;
};

RowStreamer::PartOutcome RowStreamer::readPart(Part& part, const LineReaderOptions& line_options,
                                               const ProgressCallback& progress) {
  LineReaderOptions options = line_options;
  options.begin_offset = part.begin;
  options.end_offset = part.end;
  auto opened = LineReader::open(path_, options);
  if (!opened) return PartOutcome::kDeclined;  // the single pass says why
  LineReader& reader = **opened;
  RowStreamer& p = *part.parser;
  const std::vector<double*>& values = *part.values;
  std::size_t row = part.first_row;
  const std::size_t end_row = part.first_row + part.rows;
  const double part_bytes = static_cast<double>(std::max<std::size_t>(1, part.end - part.begin));
  std::string_view line;
  while (reader.next(line)) {
    if (reader.lineNumber() <= part.header_lines) continue;
    if (part.begin == 0 && reader.lineNumber() == 1 && layout_.bom &&
        line.substr(0, 3) == kUtf8Bom) {
      line.remove_prefix(3);
    }
    // More lines than '\n' (a lone CR ending), an unterminated last line, or a line the fast
    // path does not take: the single pass's business.
    if (row == end_row || reader.lastLineUnterminated() || !p.parseFast(line)) {
      return PartOutcome::kDeclined;
    }
    for (std::size_t c = 0; c < n_; ++c) {
      if (double* column = values[c]) {
        column[row] = p.row_[c];
        continue;
      }
      const ColumnRole role = plan_.roles[c];
      if (role == ColumnRole::kTime) {
        if (p.row_quantum_exponent_ < std::numeric_limits<std::int8_t>::min() ||
            p.row_quantum_exponent_ > std::numeric_limits<std::int8_t>::max()) {
          return PartOutcome::kDeclined;
        }
        part.times[row] = p.row_[c] * time_unit_s_;  // as commit() gives it to the tracker
        part.time_quantum_exponents[row] = static_cast<std::int8_t>(p.row_quantum_exponent_);
      } else if (role == ColumnRole::kPairTime) {
        const double t = p.row_[time_column_];
        if (std::abs(p.row_[c] - t) > std::max(p.row_quantum_, 1e-9 * std::max(1.0, std::abs(t)))) {
          return PartOutcome::kDeclined;
        }
      }
    }
    ++row;
    if ((row - part.first_row) % kCheckEveryRows == 0) {
      if (part.stop->load(std::memory_order_relaxed)) return PartOutcome::kCancelled;
      if (progress && !progress(static_cast<double>(reader.bytesConsumed()) / part_bytes)) {
        part.stop->store(true);
        return PartOutcome::kCancelled;
      }
    }
  }
  if (reader.hasError() || row != end_row) return PartOutcome::kDeclined;
  return PartOutcome::kDone;
}

std::optional<Status> RowStreamer::tryParallel(const ProgressCallback& progress,
                                               const LineReaderOptions& line_options,
                                               const ParallelReadOptions& parallel) {
  parallel_parts_ = 0;
  // Date-times carry a state from row to row (the day of a time of day past midnight).
  if (layout_.first_is_datetime || n_ == 0) return std::nullopt;
  ReadOnlyFile file(path_);
  if (!file.ok()) return std::nullopt;
  const std::size_t size = file.size();
  const std::size_t data_begin = std::min(layout_.header_bytes, size);
  if (size - data_begin < parallel.min_bytes) return std::nullopt;
  const int workers = parallelWorkerCount(
      parallel.threads, std::max<std::size_t>(1, (size - data_begin) / std::max<std::size_t>(1, parallel.min_bytes / 2)));
  if (workers < 2) return std::nullopt;
  // An unterminated last line is the single pass's (is it cut short?): known before reading.
  if (char last = 0; file.read(size - 1, &last, 1) != 1 || last != '\n') return std::nullopt;

  // The parts: equal shares of the data, each edge moved to the next line start.
  std::vector<Part> parts(static_cast<std::size_t>(workers));
  {
    std::vector<char> buffer(std::size_t{64} << 10);
    std::size_t begin = 0;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      parts[j].begin = begin;
      std::size_t end = size;
      if (j + 1 < parts.size()) {
        const std::size_t guess = data_begin + (size - data_begin) / parts.size() * (j + 1);
        const auto edge = lineStartAfter(file, std::max(guess, begin), line_options.max_line_bytes + 1,
                                         buffer);
        if (!edge || *edge >= size) return std::nullopt;
        end = *edge;
      }
      parts[j].end = end;
      begin = end;
    }
  }
  parts[0].header_lines = layout_.first_data_line > 0 ? layout_.first_data_line - 1 : 0;

  // Step 1: the rows of each part, from its line ends.
  std::vector<std::optional<std::size_t>> line_ends(parts.size());
  parallelFor(parts.size(), workers, [&](std::size_t j, int) {
    line_ends[j] = countLineEnds(file, parts[j].begin, parts[j].end);
    return true;
  });
  std::size_t total = 0;
  for (std::size_t j = 0; j < parts.size(); ++j) {
    if (!line_ends[j] || *line_ends[j] < parts[j].header_lines) return std::nullopt;
    parts[j].first_row = total;
    parts[j].rows = *line_ends[j] - parts[j].header_lines;
    total += parts[j].rows;
  }
  if (!reportProgress(progress, 0.0)) return Status(Error::cancelled());

  // Step 2: the channels (and the time column, until the tracker has seen it) sized.
  std::vector<double*> values(n_, nullptr);
  std::vector<double> times;
  std::vector<std::int8_t> exponents;
  std::vector<std::function<void()>> sizing;
  for (std::size_t c = 0; c < n_; ++c) {
    if (std::vector<double>* sink = sinks_[c]) sizing.emplace_back([sink, total] { sizeColumn(*sink, total); });
  }
  if (plan_.time_column) {
    sizing.emplace_back([&] { sizeColumn(times, total); });
    sizing.emplace_back([&] { sizeColumn(exponents, total); });
  }
  parallelFor(sizing.size(), workers, [&](std::size_t k, int) {
    sizing[k]();
    return true;
  });
  for (std::size_t c = 0; c < n_; ++c) {
    if (sinks_[c] != nullptr) values[c] = sinks_[c]->data();
  }

  // Step 3: the parts, each with its own parser; progress from the part on this thread.
  std::atomic<bool> stop{false};
  std::vector<PartOutcome> outcomes(parts.size(), PartOutcome::kDeclined);
  for (Part& part : parts) {
    part.parser = std::make_unique<RowStreamer>(path_, layout_, plan_);
    part.values = &values;
    part.times = times.data();
    part.time_quantum_exponents = exponents.data();
    part.stop = &stop;
  }
  parallelFor(parts.size(), workers, [&](std::size_t j, int worker) {
    ProgressCallback mine;
    if (worker == 0 && progress) {
      const double share = 1.0 / static_cast<double>(parts.size());
      const double done_before = static_cast<double>(j) * share;
      mine = [&progress, share, done_before](double f) { return progress(done_before + share * f); };
    }
    outcomes[j] = readPart(parts[j], line_options, mine);
    if (outcomes[j] != PartOutcome::kDone) stop.store(true);
    return outcomes[j] == PartOutcome::kDone;
  });

  bool declined = false;
  for (const PartOutcome outcome : outcomes) {
    if (outcome == PartOutcome::kCancelled && !declined) {
      for (std::vector<double>* sink : sinks_) {
        if (sink != nullptr) sink->clear();
      }
      return Status(Error::cancelled());
    }
    if (outcome != PartOutcome::kDone) declined = true;
  }
  // The quanta the parts gave their times are the single pass's when its state was fixed-
  // decimal on every row: trailing zeros seen in the window, or one count of decimals all
  // through the file (row_streamer.h, PrintResolution).
  if (!declined && plan_.time_column && time_column_ < layout_.resolutions.size()) {
    const bool window_trailing_zero = layout_.resolutions[time_column_].sawTrailingZero();
    const bool same_decimals = std::all_of(parts.begin(), parts.end(), [&](const Part& part) {
      return part.parser->time_resolution_.sameFractionDigits();
    });
    declined = !window_trailing_zero && !same_decimals;
  }
  if (!declined && plan_.time_column) {
    tracker_ = TimeTracker(total);
    for (std::size_t i = 0; i < total && !declined; ++i) {
      declined = tracker_.add(times[i], pow10i(exponents[i]) * time_unit_s_) !=
                 TimeTracker::Verdict::kOk;
    }
  }
  if (declined) {
    for (std::vector<double>* sink : sinks_) {
      if (sink != nullptr) sink->clear();
    }
    tracker_ = TimeTracker();
    return std::nullopt;
  }
  rows_ = total;
  reserved_rows_ = total;
  parallel_parts_ = parts.size();
  if (!reportProgress(progress, 1.0)) return Status(Error::cancelled());
  return Status();
}

}  // namespace geste::io
