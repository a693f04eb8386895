#pragma once
// Cell-level parsing shared by the sniffer and the streaming reader: the inner loop's number
// parse (fast_float with the file's decimal separator; never the C locale), the printed
// resolution of a time cell, and, on the slow path only, why a cell is not a number.

#include <fast_float/fast_float.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace geste::io {

inline double pow10i(int k);

// The value of 8 ASCII digits read as one little-endian word (the SWAR method of fast_float
// and simdjson: three multiplications instead of eight dependent multiply-adds).
inline std::uint32_t eightDigitsValue(std::uint64_t chars) {
  constexpr std::uint64_t kMask = 0x000000FF000000FF;
  constexpr std::uint64_t kMul1 = 0x000F424000000064;  // 100 + (1000000 << 32)
  constexpr std::uint64_t kMul2 = 0x0000271000000001;  // 1 + (10000 << 32)
  chars -= 0x3030303030303030;
  chars = (chars * 10) + (chars >> 8);
  chars = (((chars & kMask) * kMul1) + (((chars >> 16) & kMask) * kMul2)) >> 32;
  return static_cast<std::uint32_t>(chars);
}

// Appends the decimal digits at s to m (at most 20 are counted in `count`; more means the
// caller gives up, so m never has to hold them). Up to 8 at a time while 8 bytes of the line
// remain: the first non-digit byte of the word is found exactly, because the borrows and
// carries of the byte tests only run towards the later bytes.
inline const char* appendDigits(const char* s, const char* end, std::uint64_t& m, int& count) {
  static constexpr std::uint64_t kPow10u[] = {1,      10,      100,      1000,     10000,
                                              100000, 1000000, 10000000, 100000000};
  if constexpr (std::endian::native == std::endian::little) {
    while (end - s >= 8 && count <= 19) {
      std::uint64_t chunk = 0;
      std::memcpy(&chunk, s, 8);
      const std::uint64_t x = chunk - 0x3030303030303030;
      const std::uint64_t non_digit = (x | (x + 0x7676767676767676)) & 0x8080808080808080;
      const int n = non_digit == 0 ? 8 : std::countr_zero(non_digit) / 8;
      if (n == 0) return s;
      // The n digits to the top bytes, '0' characters below them: "123" -> "00000123".
      const std::uint64_t digits =
          n == 8 ? chunk : (chunk << (8 * (8 - n))) | (0x3030303030303030 >> (8 * n));
      m = m * kPow10u[n] + eightDigitsValue(digits);
      count += n;
      s += n;
      if (n < 8) return s;
    }
  }
  while (s < end && static_cast<unsigned char>(*s - '0') < 10 && count <= 19) {
    m = m * 10 + static_cast<unsigned>(*s - '0');
    ++count;
    ++s;
  }
  while (s < end && static_cast<unsigned char>(*s - '0') < 10) {  // past 19 digits: count only
    ++count;
    ++s;
  }
  return s;
}

// Clinger's fast path for the plain decimals that make up sensor logs ("2.4512031"): with at
// most 19 digits, a mantissa m below 2^53 and at most 22 decimals, m and 10^k are exact
// doubles and m / 10^k is the correctly rounded value — the same bits fast_float gives, about
// three times sooner. Anything else (an exponent, more digits) returns nullptr for fast_float.
inline const char* parsePlainDecimal(const char* p, const char* end, char decimal, double& value) {
  const char* s = p;
  const bool negative = s < end && *s == '-';
  if (negative) ++s;
  std::uint64_t m = 0;
  int count = 0;  // digits read, leading zeros included (more than 19: not this path)
  s = appendDigits(s, end, m, count);
  int fraction = 0;
  if (s < end && *s == decimal) {
    const int before = count;
    s = appendDigits(s + 1, end, m, count);
    fraction = count - before;
  }
  if (count == 0 || count > 19 || fraction > 22 || m > (std::uint64_t{1} << 53)) return nullptr;
  if (s < end && (*s == 'e' || *s == 'E')) return nullptr;
  const double v = static_cast<double>(m) / pow10i(fraction);
  value = negative ? -v : v;
  return s;
}

// Parses a number at the start of [p, end) (no leading spaces). Returns the end of the number,
// or nullptr when none starts there or it is not finite (NaN, Inf, 1e999). A leading '+' is
// accepted (spreadsheets write it); "nan"/"inf" never are (they start with a letter).
inline const char* parseNumberPrefix(const char* p, const char* end, char decimal, double& value) {
  if (const char* q = parsePlainDecimal(p, end, decimal, value)) return q;
  const char* s = p;
  if (s < end && *s == '+') {
    ++s;
  } else if (s < end && *s == '-') {
    if (end - s < 2) return nullptr;
    const char c = s[1];
    if (!((c >= '0' && c <= '9') || c == decimal)) return nullptr;
    const fast_float::parse_options options(fast_float::chars_format::general, decimal);
    const auto r = fast_float::from_chars_advanced(s, end, value, options);
    if (r.ec != std::errc() || !std::isfinite(value)) return nullptr;
    return r.ptr;
  }
  if (s == end || !((*s >= '0' && *s <= '9') || *s == decimal)) return nullptr;
  const fast_float::parse_options options(fast_float::chars_format::general, decimal);
  const auto r = fast_float::from_chars_advanced(s, end, value, options);
  if (r.ec != std::errc() || !std::isfinite(value)) return nullptr;
  return r.ptr;
}

inline double pow10i(int k) {
  static constexpr double kPow10[] = {1e0, 1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7, 1e8,
                                      1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16};
  if (k >= 0 && k <= 16) return kPow10[k];
  if (k < 0 && k >= -16) return 1.0 / kPow10[-k];
  return std::pow(10.0, k);
}

// How a number is printed, for the resolution of a time column: "0.005000" has 6 fraction
// digits, 4 significant digits (5000), leading digit at 10^-3 and a trailing zero.
struct NumberShape {
  int fraction_digits = 0;     // digits after the decimal separator
  int significant_digits = 0;  // from the first non-zero digit to the last digit written
  int leading_exponent = 0;    // power of ten of the first non-zero digit
  int exponent = 0;            // the written exponent ("1.25E-3": -3)
  bool trailing_zero = false;  // the fraction ends in 0 after 2+ digits (fixed decimals)
  bool zero = true;            // no non-zero digit
};

inline NumberShape numberShape(const char* s, const char* e, char decimal) {
  NumberShape out;
  bool in_fraction = false;
  int integer_digits_after_lead = 0;  // integer digits from the first non-zero one
  int fraction_position = 0;
  int lead_fraction_position = 0;
  char last_fraction_digit = 0;
  for (const char* p = s; p < e; ++p) {
    const char c = *p;
    if (c == decimal) {
      in_fraction = true;
    } else if (c >= '0' && c <= '9') {
      if (in_fraction) {
        ++out.fraction_digits;
        ++fraction_position;
        last_fraction_digit = c;
      }
      if (out.zero && c != '0') {
        out.zero = false;
        lead_fraction_position = in_fraction ? fraction_position : 0;
      }
      if (!out.zero) {
        ++out.significant_digits;
        if (!in_fraction) ++integer_digits_after_lead;
      }
    } else if (c == 'e' || c == 'E') {
      const char* q = p + 1;
      bool negative = false;
      if (q < e && (*q == '+' || *q == '-')) negative = *q++ == '-';
      int x = 0;
      while (q < e && *q >= '0' && *q <= '9' && x < 10000) x = x * 10 + (*q++ - '0');
      out.exponent = negative ? -x : x;
      break;
    }
  }
  // "0.0" does not count: shortest round-trip writers that always show a decimal point
  // (Python's repr, Java) print integral values that way.
  out.trailing_zero = out.fraction_digits >= 2 && last_fraction_digit == '0';
  out.leading_exponent =
      out.exponent +
      (integer_digits_after_lead > 0 ? integer_digits_after_lead - 1 : -lead_fraction_position);
  return out;
}

// The resolution of the printed numbers of one column (a time column), learnt from the cells.
// Two kinds of writers: fixed decimals ("%.6f": 0.005000, trailing zeros kept; NI MAX,
// LabVIEW) resolve each cell to its last decimal; writers that drop trailing zeros (shortest
// round-trip, "%g", Excel, MATLAB) print "0.01" for 0.01 exactly, so a cell's resolution is
// set by the most significant digits the column ever shows, not by its own decimals.
// Rejected: a cell's own decimals alone ("0" would mean ±1 s and hide any irregularity).
class PrintResolution {
 public:
  void observe(const NumberShape& shape) {
    if (shape.trailing_zero) trailing_zero_ = true;
    if (rows_ == 0) first_fraction_digits_ = shape.fraction_digits;
    if (shape.fraction_digits != first_fraction_digits_) same_fraction_digits_ = false;
    max_significant_ = std::max(max_significant_, shape.significant_digits);
    max_fraction_ = std::max(max_fraction_, shape.fraction_digits + std::max(0, -shape.exponent));
    ++rows_;
  }
  bool fixedDecimals() const { return trailing_zero_ || same_fraction_digits_; }
  // The two facts fixedDecimals() stands on, for the parallel reader's check that a part of
  // the file read from the window's state gives each row the quantum a single pass would.
  bool sawTrailingZero() const { return trailing_zero_; }
  bool sameFractionDigits() const { return same_fraction_digits_; }
  double quantum(const NumberShape& shape) const {
    if (fixedDecimals()) return pow10i(shape.exponent - shape.fraction_digits);
    if (shape.zero) return pow10i(-max_fraction_);
    return pow10i(shape.leading_exponent - max_significant_ + 1);
  }

 private:
  std::size_t rows_ = 0;
  bool trailing_zero_ = false;
  bool same_fraction_digits_ = true;
  int first_fraction_digits_ = 0;
  int max_significant_ = 1;
  int max_fraction_ = 0;
};

// Why `cell` (already trimmed) is not a number, as the "expected ..." part of an error and
// the quoted text as the "found ..." part.
struct CellProblem {
  std::string expected;
  std::string found;
};
CellProblem diagnoseCell(std::string_view cell, char decimal);

// The text of a cell that starts at `p`: up to the delimiter (or the end), trailing spaces cut.
std::string_view cellText(const char* p, const char* end, char delimiter);

}  // namespace geste::io
