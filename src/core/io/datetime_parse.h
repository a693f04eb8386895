#pragma once
// Date-time cells of a first (time) column, as loggers and spreadsheets write them:
//   ISO 8601       2026-12-13T10:31:12.345, 2026-12-13 10:31:12,345, optional Z or ±hh:mm
//   day/month/year 13/12/2026 10:31:12.345 or 13.12.2026 10:31:12,345 (LabVIEW, French Excel)
//   time of day    10:31:12.345 (no date; a recording past midnight is unwrapped by the reader)
// Times are kept as integer nanoseconds so that the difference of two stamps a year apart is
// still exact to the nanosecond (a double of epoch seconds would round to 0.2 µs).

#include <cstdint>
#include <string>

namespace geste::io {

struct DateTimeValue {
  std::int64_t ns = 0;      // nanoseconds since 1970-01-01T00:00:00 (UTC when an offset
                            // was written; local time as written otherwise)
  double quantum_s = 1.0;   // resolution of the text (1e-3 for ".345") [s]
  bool has_date = true;     // false for a bare time of day
  int fraction_digits = 0;  // digits written after the seconds
};

// Parses a date-time at the start of [first, last). `fraction_separators` lists the accepted
// characters before the fraction of a second (".," normally; "." in a comma-separated file).
// Returns the end of the date-time, or nullptr when the text does not start with one (or a
// field is out of range: month 13, 25 h, 61 s). Trailing text is left to the caller.
const char* parseDateTime(const char* first, const char* last, const char* fraction_separators,
                          DateTimeValue& out);

// True when [first, last) is a date only ("2026-12-13", "13/12/2026"): the first half of a
// date-time split by a space-delimited file.
bool isDateOnly(const char* first, const char* last);

// "2026-12-13T10:31:12.345" (or "10:31:12.345" without a date), with `fraction_digits` digits.
std::string formatDateTime(const DateTimeValue& value);

}  // namespace geste::io
