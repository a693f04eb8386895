#include "core/io/datetime_parse.h"

#include <cstdio>
#include <cstring>

namespace geste::io {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

// Reads exactly `min`..`max` decimal digits; returns the end or nullptr.
const char* digits(const char* p, const char* last, int min, int max, int& value) {
  value = 0;
  int n = 0;
  while (p < last && n < max && *p >= '0' && *p <= '9') {
    value = value * 10 + (*p - '0');
    ++p;
    ++n;
  }
  return n >= min ? p : nullptr;
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (H. Hinnant's algorithm).
std::int64_t daysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<std::int64_t>(era) * 146097 + doe - 719468;
}

void civilFromDays(std::int64_t z, int& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + static_cast<unsigned>(era) * 400 + (m <= 2));
}

bool validDate(int y, int m, int d) {
  static const int kDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (y < 1900 || y > 2200 || m < 1 || m > 12 || d < 1) return false;
  if (d > kDays[m - 1]) return false;
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return !(m == 2 && d == 29 && !leap);
}

// yyyy-mm-dd or dd/mm/yyyy, dd.mm.yyyy (also 2-digit years, taken as 20yy).
const char* parseDate(const char* p, const char* last, int& y, int& m, int& d) {
  int a = 0;
  const char* q = digits(p, last, 1, 4, a);
  if (q == nullptr || q >= last) return nullptr;
  const int a_len = static_cast<int>(q - p);
  if (a_len == 4 && *q == '-') {
    y = a;
    q = digits(q + 1, last, 2, 2, m);
    if (q == nullptr || q >= last || *q != '-') return nullptr;
    q = digits(q + 1, last, 2, 2, d);
  } else if (a_len <= 2 && (*q == '/' || *q == '.')) {
    const char sep = *q;
    d = a;
    q = digits(q + 1, last, 1, 2, m);
    if (q == nullptr || q >= last || *q != sep) return nullptr;
    const char* year_begin = q + 1;
    q = digits(year_begin, last, 2, 4, y);
    if (q == nullptr) return nullptr;
    const auto year_len = q - year_begin;
    if (year_len == 3) return nullptr;
    if (year_len == 2) y += 2000;
  } else {
    return nullptr;
  }
  if (q == nullptr || !validDate(y, m, d)) return nullptr;
  // A date glued to more digits ("2026-12-134") is not a date.
  if (q < last && *q >= '0' && *q <= '9') return nullptr;
  return q;
}

// hh:mm:ss[<sep>fffffffff]; seconds may be 60 (a leap second is kept as written).
const char* parseTime(const char* p, const char* last, const char* fraction_separators,
                      std::int64_t& ns, double& quantum_s, int& fraction_digits) {
  int h = 0, mi = 0, s = 0;
  const char* q = digits(p, last, 1, 2, h);
  if (q == nullptr || q >= last || *q != ':') return nullptr;
  q = digits(q + 1, last, 2, 2, mi);
  if (q == nullptr || q >= last || *q != ':') return nullptr;
  q = digits(q + 1, last, 2, 2, s);
  if (q == nullptr || h > 23 || mi > 59 || s > 60) return nullptr;
  ns = ((h * 60 + mi) * 60 + s) * kNsPerS;
  quantum_s = 1.0;
  fraction_digits = 0;
  if (q + 1 < last && std::strchr(fraction_separators, *q) != nullptr && *q != '\0' &&
      q[1] >= '0' && q[1] <= '9') {
    ++q;
    std::int64_t scale = kNsPerS;
    while (q < last && *q >= '0' && *q <= '9') {
      if (fraction_digits < 9) {
        scale /= 10;
        ns += (*q - '0') * scale;
        quantum_s *= 0.1;
      }
      ++fraction_digits;
      ++q;
    }
    if (fraction_digits > 9) fraction_digits = 9;
  }
  if (q < last && *q >= '0' && *q <= '9') return nullptr;
  return q;
}

// Z, +hh:mm, -hh:mm, +hhmm after an ISO time; adds the offset so that ns is UTC.
const char* parseOffset(const char* p, const char* last, std::int64_t& ns) {
  if (p >= last) return p;
  if (*p == 'Z') return p + 1;
  if (*p != '+' && *p != '-') return p;
  const bool minus = *p == '-';
  int h = 0, mi = 0;
  const char* q = digits(p + 1, last, 2, 2, h);
  if (q == nullptr) return p;
  if (q < last && *q == ':') ++q;
  const char* r = digits(q, last, 2, 2, mi);
  if (r == nullptr || h > 23 || mi > 59) return p;
  const std::int64_t offset = (h * 60 + mi) * 60 * kNsPerS;
  ns += minus ? offset : -offset;
  return r;
}

}  // namespace

const char* parseDateTime(const char* first, const char* last, const char* fraction_separators,
                          DateTimeValue& out) {
  int y = 0, m = 0, d = 0;
  std::int64_t tod_ns = 0;
  if (const char* q = parseDate(first, last, y, m, d); q != nullptr) {
    const bool iso = (q - first) >= 10 && first[4] == '-';
    if (q >= last || !(*q == ' ' || (iso && *q == 'T'))) return nullptr;
    ++q;
    while (!iso && q < last && *q == ' ') ++q;  // "13/12/2026  10:31:12"
    q = parseTime(q, last, fraction_separators, tod_ns, out.quantum_s, out.fraction_digits);
    if (q == nullptr) return nullptr;
    out.ns = daysFromCivil(y, m, d) * 86400 * kNsPerS + tod_ns;
    out.has_date = true;
    if (iso) q = parseOffset(q, last, out.ns);
    return q;
  }
  const char* q =
      parseTime(first, last, fraction_separators, tod_ns, out.quantum_s, out.fraction_digits);
  if (q == nullptr) return nullptr;
  out.ns = tod_ns;
  out.has_date = false;
  return q;
}

bool isDateOnly(const char* first, const char* last) {
  int y = 0, m = 0, d = 0;
  return parseDate(first, last, y, m, d) == last;
}

std::string formatDateTime(const DateTimeValue& value) {
  std::int64_t days = value.ns / (86400 * kNsPerS);
  std::int64_t rest = value.ns % (86400 * kNsPerS);
  if (rest < 0) {
    rest += 86400 * kNsPerS;
    --days;
  }
  const std::int64_t s = rest / kNsPerS;
  const std::int64_t frac = rest % kNsPerS;
  char buf[64];
  int n = 0;
  if (value.has_date) {
    int y = 0, m = 0, d = 0;
    civilFromDays(days, y, m, d);
    n = std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT", y, m, d);
  }
  n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%02d:%02d:%02d",
                     static_cast<int>(s / 3600), static_cast<int>(s / 60 % 60),
                     static_cast<int>(s % 60));
  if (value.fraction_digits > 0) {
    char digits_buf[16];
    std::snprintf(digits_buf, sizeof digits_buf, "%09lld", static_cast<long long>(frac));
    digits_buf[value.fraction_digits] = '\0';
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ".%s", digits_buf);
  }
  return buf;
}

}  // namespace geste::io
