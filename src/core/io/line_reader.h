#pragma once
// Streams a text file line by line without holding it in memory: fixed-size chunks, lines as
// string_views into the chunk buffer (valid until the next call), LF, CRLF or lone-CR endings,
// 1-based line numbers and the byte offset for progress. A line longer than max_line_bytes is
// an error, not an allocation of its size (a 10 MB line in a corrupt file must not hurt).

#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace geste::io {

struct LineReaderOptions {
  std::size_t chunk_bytes = 1 << 20;        // read size [bytes]
  std::size_t max_line_bytes = 1 << 20;     // longest accepted line [bytes]
  // The byte range of the file read, [begin_offset, end_offset) [bytes]: a part of the file
  // read on its own thread (the parallel reader). Line numbers then count from the range's
  // start, and the range's end is the end of the file as far as the reader knows.
  std::size_t begin_offset = 0;
  std::size_t end_offset = static_cast<std::size_t>(-1);
  // The bytes to read instead of a file (the readers' in-memory entry point: the fuzzers,
  // a file already in memory); the path then only names them in messages. Lines are views
  // into these bytes, which must outlive the reader; nothing is copied.
  std::optional<std::string_view> bytes;
};

class LineReader {
 public:
  // Opens the file; an Error (kIo) names it and the system's reason when it cannot.
  static Result<std::unique_ptr<LineReader>> open(const std::string& path,
                                                  LineReaderOptions options = {});
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its ending. Returns false at end of file (and sets `line` empty).
  // A read failure or an over-long line sets error() and returns false.
  bool next(std::string_view& line);

  std::size_t lineNumber() const { return line_number_; }     // of the line last returned
  std::size_t bytesConsumed() const { return consumed_; }     // through the last line's end
  std::size_t fileSize() const { return file_size_; }
  const std::string& path() const { return path_; }
  // True when the last returned line had no line ending (truncated last line).
  bool lastLineUnterminated() const { return last_unterminated_; }
  // A read failure or an over-long line stopped the reader.
  bool hasError() const { return error_.has_value(); }
  const Error& error() const { return *error_; }

 private:
  LineReader() = default;
  bool refill();
  bool nextInMemory(std::string_view& line);
  Error tooLong() const;

  std::string path_;
  std::FILE* file_ = nullptr;
  LineReaderOptions options_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // first unconsumed byte in buffer_
  std::size_t end_ = 0;    // one past the last valid byte in buffer_
  bool eof_ = false;
  bool pending_cr_ = false;  // the previous line ended with CR at a chunk edge: skip one LF
  std::size_t line_number_ = 0;
  std::size_t consumed_ = 0;
  std::size_t file_size_ = 0;
  std::size_t unread_ = 0;  // bytes of the range not yet read
  bool last_unterminated_ = false;
  std::optional<Error> error_;
  // In memory (LineReaderOptions::bytes): the range's bytes and the next line's start.
  bool in_memory_ = false;
  std::string_view memory_;
  std::size_t position_ = 0;
};

}  // namespace geste::io
