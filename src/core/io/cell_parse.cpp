#include "core/io/cell_parse.h"

#include <algorithm>
#include <cctype>

#include "core/common/error.h"

namespace geste::io {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool isNonFiniteSpelling(std::string_view cell) {
  std::string s = lower(cell);
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  static const char* const kSpellings[] = {"nan",     "inf",    "infinity", "1.#inf",
                                           "1.#qnan", "1.#ind", "nan(ind)", "-nan(ind)"};
  return std::any_of(std::begin(kSpellings), std::end(kSpellings),
                     [&](const char* k) { return s == k; });
}

}  // namespace

std::string_view cellText(const char* p, const char* end, char delimiter) {
  const char* q = p;
  if (delimiter == ' ') {
    while (q < end && *q != ' ' && *q != '\t') ++q;
  } else {
    while (q < end && *q != delimiter) ++q;
  }
  while (q > p && (q[-1] == ' ' || q[-1] == '\t')) --q;
  return {p, static_cast<std::size_t>(q - p)};
}

CellProblem diagnoseCell(std::string_view cell, char decimal) {
  CellProblem out;
  if (cell.empty()) {
    out.expected = "a number";
    out.found = "an empty cell";
    return out;
  }
  out.found = quoteFound(cell);
  if (isNonFiniteSpelling(cell)) {
    out.expected = "a finite number";
    return out;
  }
  // fast_float itself tells a number too large for a double (1e999) from text.
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first < last && *first == '+') ++first;
  double value = 0.0;
  const fast_float::parse_options options(fast_float::chars_format::general, decimal);
  const auto r = fast_float::from_chars_advanced(first, last, value, options);
  const bool starts_like_number =
      first < last && ((*first >= '0' && *first <= '9') || *first == decimal ||
                       (*first == '-' && last - first > 1));
  if (starts_like_number && r.ptr == last &&
      (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && !std::isfinite(value)))) {
    out.expected = "a finite number (within ±1.8e308)";
    return out;
  }
  const char other = decimal == '.' ? ',' : '.';
  if (starts_like_number && r.ec == std::errc() && r.ptr < last && *r.ptr == other) {
    out.expected = std::string("a number with '") + decimal + "' as decimal separator";
    return out;
  }
  out.expected = "a number";
  return out;
}

}  // namespace geste::io
