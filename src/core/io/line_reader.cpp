#include "core/io/line_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>

namespace geste::io {

Result<std::unique_ptr<LineReader>> LineReader::open(const std::string& path,
                                                     LineReaderOptions options) {
  if (options.bytes) {
    std::unique_ptr<LineReader> reader(new LineReader());
    reader->path_ = path;
    reader->options_ = options;
    reader->in_memory_ = true;
    const std::string_view all = *options.bytes;
    reader->file_size_ = all.size();
    const std::size_t begin = std::min(options.begin_offset, all.size());
    const std::size_t end = std::max(begin, std::min(options.end_offset, all.size()));
    reader->memory_ = all.substr(begin, end - begin);
    return reader;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return Error::io(path, std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) return Error::io(path, "is a folder, not a file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return Error::io(path, std::string("cannot open: ") + std::strerror(errno));
  std::unique_ptr<LineReader> reader(new LineReader());
  reader->path_ = path;
  reader->file_ = f;
  reader->options_ = options;
  reader->file_size_ = static_cast<std::size_t>(st.st_size);
  const std::size_t begin = std::min(options.begin_offset, reader->file_size_);
  // Without an end, to the end of the file however long it has become since stat().
  constexpr std::size_t kToTheEnd = static_cast<std::size_t>(-1);
  reader->unread_ = options.end_offset == kToTheEnd
                        ? kToTheEnd
                        : std::min(options.end_offset, reader->file_size_) -
                              std::min(begin, options.end_offset);
  if (begin > 0 && ::fseeko(f, static_cast<off_t>(begin), SEEK_SET) != 0) {
    return Error::io(path, std::string("cannot seek: ") + std::strerror(errno));
  }
  reader->buffer_.resize(options.chunk_bytes + options.max_line_bytes + 1);
  return reader;
}

LineReader::~LineReader() {
  if (file_ != nullptr) std::fclose(file_);
}

bool LineReader::refill() {
  // Move the unconsumed tail to the front, then read as much as fits.
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (eof_ || end_ >= buffer_.size()) return false;
  const std::size_t want = std::min({options_.chunk_bytes, buffer_.size() - end_, unread_});
  const std::size_t got = want == 0 ? 0 : std::fread(buffer_.data() + end_, 1, want, file_);
  unread_ -= got;
  if (unread_ == 0) eof_ = true;
  if (got < want) {
    if (std::ferror(file_)) {
      error_ = Error::io(path_, std::string("read failed: ") + std::strerror(errno));
      return false;
    }
    eof_ = true;
  }
  end_ += got;
  return got > 0;
}

Error LineReader::tooLong() const {
  return Error::at(path_, line_number_ + 1, options_.max_line_bytes + 1,
                   "a line of at most " + std::to_string(options_.max_line_bytes >> 20) + " MiB",
                   "a longer line");
}

bool LineReader::nextInMemory(std::string_view& line) {
  // The same lines as the file path below (LF, CRLF, lone CR; an unterminated last line),
  // found in place.
  if (position_ >= memory_.size()) return false;
  const char* p = memory_.data() + position_;
  const char* stop = memory_.data() + memory_.size();
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(stop - p));
  const char* nl_or_stop = nl ? static_cast<const char*>(nl) : stop;
  const void* cr = std::memchr(p, '\r', static_cast<std::size_t>(nl_or_stop - p));
  const char* eol = cr ? static_cast<const char*>(cr) : static_cast<const char*>(nl);
  const std::size_t length = static_cast<std::size_t>((eol ? eol : stop) - p);
  if (length > options_.max_line_bytes) {
    error_ = tooLong();
    return false;
  }
  line = std::string_view(p, length);
  std::size_t ending = 0;
  if (eol != nullptr) ending = (*eol == '\r' && eol + 1 < stop && eol[1] == '\n') ? 2 : 1;
  last_unterminated_ = eol == nullptr;
  position_ += length + ending;
  consumed_ += length + ending;
  ++line_number_;
  return true;
}

bool LineReader::next(std::string_view& line) {
  line = {};
  if (error_) return false;
  if (in_memory_) return nextInMemory(line);
  std::size_t scan_from = begin_;
  while (true) {
    if (pending_cr_ && begin_ < end_) {
      if (buffer_[begin_] == '\n') {
        ++begin_;
        ++consumed_;
      }
      pending_cr_ = false;
      scan_from = begin_;
    }
    // Look for the next line ending in what is buffered: memchr for '\n' is the fast path,
    // then a '\r' before it (CRLF, or a lone-CR ending of an old Mac file) ends the line first.
    const char* base = buffer_.data();
    const char* p = base + scan_from;
    const char* stop = base + end_;
    const char* eol = nullptr;
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(stop - p));
    const char* nl_or_stop = nl ? static_cast<const char*>(nl) : stop;
    if (const void* cr = std::memchr(p, '\r', static_cast<std::size_t>(nl_or_stop - p))) {
      eol = static_cast<const char*>(cr);
    } else if (nl != nullptr) {
      eol = nl_or_stop;
    }
    if (eol != nullptr) {
      const std::size_t length = static_cast<std::size_t>(eol - (base + begin_));
      if (length > options_.max_line_bytes) break;  // reported below
      line = std::string_view(base + begin_, length);
      std::size_t ending = 1;
      if (*eol == '\r') {
        if (eol + 1 < stop) {
          if (eol[1] == '\n') ending = 2;
        } else {
          pending_cr_ = true;  // the LF of a CRLF may start the next chunk
        }
      }
      begin_ += length + ending;
      consumed_ += length + ending;
      ++line_number_;
      last_unterminated_ = false;
      return true;
    }
    const std::size_t pending = end_ - begin_;
    if (pending > options_.max_line_bytes) break;
    if (eof_) {
      if (pending == 0) return false;
      line = std::string_view(base + begin_, pending);
      begin_ = end_;
      consumed_ += pending;
      ++line_number_;
      last_unterminated_ = true;
      return true;
    }
    scan_from = end_ - begin_;  // after refill the buffer starts at begin_ = 0
    if (!refill() && !eof_) {
      if (error_) return false;
    }
    if (error_) return false;
  }
  error_ = tooLong();
  return false;
}

}  // namespace geste::io
