#pragma once
// The damaged rows a reader left out under ReadOptions::skip_bad_rows: counted, the first
// kListedBadRows kept with where they are and what was expected, and turned into the
// session's warnings once the file is read. Shared by the delimited and the LVM readers so
// that both say it the same way.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"

namespace geste::io {

// Rows listed one by one in the warnings [rows]; the rest are counted only, so a file
// damaged on every line does not bury the other warnings.
inline constexpr std::size_t kListedBadRows = 20;

class BadRowLog {
 public:
  // One row left out: `why` is the error the row would have failed the read with.
  void add(const Error& why);

  std::size_t count() const { return count_; }
  bool empty() const { return count_ == 0; }
  // File line of the first row left out (0 = none).
  std::size_t firstLine() const { return first_line_; }
  const std::vector<Error>& listed() const { return listed_; }

  // The warnings: one line per listed row ("FILE:LINE:COLUMN: skipped a damaged row: expected
  // ..., found ..."), then the count. `rows_carry_times` is false when the times come from a
  // sample rate (a rate option, a header rate, LVM's X0 and Delta_X) rather than from each
  // row: the rows after a gap then take the times of the rows left out, and a warning says
  // so, because nothing in the session shows the gap (filling it with invented rows was
  // rejected: they would be data the file does not hold). With a time column the kept rows
  // keep their times and the gap shows as an irregular step. Nothing is added when no row
  // was left out.
  void appendWarnings(std::vector<std::string>& warnings, bool rows_carry_times) const;

 private:
  std::size_t count_ = 0;
  std::size_t first_line_ = 0;
  std::vector<Error> listed_;
};

// True for the warnings appendWarnings writes, so that a door can show them where they cannot
// be missed (the CLI on stderr whatever the command, the workbench in its summary).
bool isBadRowWarning(std::string_view warning);

}  // namespace geste::io
