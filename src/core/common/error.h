#pragma once
// Expected failures as values. An Error says what went wrong in words a user can act on,
// and, for input problems, where: FILE:LINE:COLUMN, what was expected, what was found. Its
// message names options by their field (option_text.h), so each door says them its way.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/option_text.h"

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
  // "expected ..., found ..." or a sentence; never ends with '\n'. May name options as
  // "{rate_hz}" placeholders: show it through toString() or renderOptions(), never as it is.
  std::string message;
  // The option whose value would fix the input, when one would: a door can then ask for it
  // (the workbench's import dialog asks for the rate of a file without time).
  std::optional<Option> fixed_by;

  // "FILE:LINE:COLUMN: message", leaving out the parts that are unknown, the options in
  // door-neutral words ("the sample rate").
  std::string toString() const;
  // The same, the options in a door's words (the CLI's flags).
  std::string toString(const OptionWords& words) const;
  // The options the message names (its placeholders), in order.
  std::vector<Option> options() const { return optionsNamed(message); }

  // FILE:LINE:COLUMN: expected <expected>, found <found>
  static Error at(std::string_view file, std::size_t line, std::size_t column,
                  std::string_view expected, std::string_view found);
  static Error input(std::string message);
  static Error processing(std::string message);
  static Error io(std::string_view file, std::string message);
  static Error usage(std::string message);
  static Error cancelled();
};

// `error` located in `path` (its file set to it): the writers' checks are made before they
// know better than the path they were given.
Error atPath(Error error, std::string_view path);

// A short, printable rendering of untrusted text for "found ..." parts: quotes it, escapes
// control and non-UTF-8 bytes as \xNN and cuts it to max_chars (so a 10 MB line or binary
// garbage never floods a terminal or a dialog).
std::string quoteFound(std::string_view text, std::size_t max_chars = 40);

}  // namespace geste
