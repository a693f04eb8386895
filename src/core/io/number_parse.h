#pragma once
// The one number rule of every reader: a finite decimal number, '.' or ',' as the decimal
// separator as detected for the file, never the system locale (fast_float, not strtod).
// NaN, Inf and values that overflow a double (1e999) are refused: a sensor never reads them,
// so they mean a corrupt or mis-detected file.

#include <cmath>
#include <string_view>
#include <system_error>

#include <fast_float/fast_float.h>

namespace geste::io {

enum class NumberStatus { kOk, kNotANumber, kNotFinite, kTrailingGarbage };

struct ParsedNumber {
  double value = 0.0;
  NumberStatus status = NumberStatus::kNotANumber;
};

// Parses the whole of `text` (no surrounding spaces) as one number. A leading '+' is accepted
// (spreadsheets write it); fast_float alone would refuse it.
inline ParsedNumber parseNumber(std::string_view text, char decimal_separator) {
  ParsedNumber out;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return out;
  // fast_float accepts "nan"/"inf"; refuse them before it does: they are letters, not digits.
  const char c = *(first < last && (*first == '-') ? first + 1 : first);
  if (first < last && *first == '-' && first + 1 == last) return out;
  if (!(c == decimal_separator || (c >= '0' && c <= '9'))) return out;
  const fast_float::parse_options options(fast_float::chars_format::general, decimal_separator);
  const auto r = fast_float::from_chars_advanced(first, last, out.value, options);
  if (r.ec != std::errc()) {
    out.status = r.ec == std::errc::result_out_of_range ? NumberStatus::kNotFinite
                                                         : NumberStatus::kNotANumber;
    return out;
  }
  if (r.ptr != last) {
    out.status = NumberStatus::kTrailingGarbage;
    return out;
  }
  out.status = std::isfinite(out.value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
  return out;
}

}  // namespace geste::io
