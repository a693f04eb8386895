#pragma once
// Expected failures as values. An Error says what went wrong in words a user can act on,
// and, for input problems, where: FILE:LINE:COLUMN, what was expected, what was found.

#include <cstddef>
#include <string>
#include <string_view>

namespace geste {

enum class ErrorKind {
  kInput,       // the input (file, option value) is wrong: exit status 1
  kProcessing,  // the input is readable but the computation cannot be done: exit status 1
  kIo,          // the operating system refused (open, write, rename): exit status 1
  kUsage,       // the command line is wrong: exit status 2
  kCancelled,   // the user (progress callback) asked to stop
};

struct Error {
  ErrorKind kind = ErrorKind::kInput;
  std::string file;          // empty when the error is not about a file
  std::size_t line = 0;      // 1-based; 0 = unknown / not applicable
  std::size_t column = 0;    // 1-based, in characters of the decoded line; 0 = unknown
  std::string message;       // "expected ..., found ..." or a sentence; never ends with '\n'

  // "FILE:LINE:COLUMN: message", leaving out the parts that are unknown.
  std::string toString() const;

  // FILE:LINE:COLUMN: expected <expected>, found <found>
  static Error at(std::string_view file, std::size_t line, std::size_t column,
                  std::string_view expected, std::string_view found);
  static Error input(std::string message);
  static Error processing(std::string message);
  static Error io(std::string_view file, std::string message);
  static Error usage(std::string message);
  static Error cancelled();
};

// A short, printable rendering of untrusted text for "found ..." parts: quotes it, escapes
// control and non-UTF-8 bytes as \xNN and cuts it to max_chars (so a 10 MB line or binary
// garbage never floods a terminal or a dialog).
std::string quoteFound(std::string_view text, std::size_t max_chars = 40);

}  // namespace geste
