#include "core/earth/decimal_year.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <string>

namespace geste::earth {
namespace {

bool isLeap(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int daysInMonth(int year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && isLeap(year) ? 29 : kDays[month - 1];
}

bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

int toInt(std::string_view digits) {
  int v = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), v);
  return v;
}

Error dateUsage(std::string_view text) {
  return Error::usage("expected a date YYYY-MM-DD (e.g. 2026-03-15) or a decimal year (e.g. "
                      "2027.5), found " + quoteFound(text));
}

}  // namespace

Result<double> decimalYearFromDate(int year, int month, int day) {
  if (year < 1 || year > 9999 || month < 1 || month > 12 || day < 1 ||
      day > daysInMonth(year, month)) {
    return Error::input("expected a calendar date, found " + std::to_string(year) + "-" +
                        std::to_string(month) + "-" + std::to_string(day) +
                        " (no such day)");
  }
  int day_of_year = day;
  for (int m = 1; m < month; ++m) day_of_year += daysInMonth(year, m);
  const double days_in_year = isLeap(year) ? 366.0 : 365.0;
  return year + (day_of_year - 1) / days_in_year;
}

Result<double> parseDecimalYear(std::string_view text) {
  if (text.size() == 10 && text[4] == '-' && text[7] == '-' && allDigits(text.substr(0, 4)) &&
      allDigits(text.substr(5, 2)) && allDigits(text.substr(8, 2))) {
    auto year = decimalYearFromDate(toInt(text.substr(0, 4)), toInt(text.substr(5, 2)),
                                    toInt(text.substr(8, 2)));
    if (!year) {
      return Error::usage("expected a calendar date that exists, found " + quoteFound(text));
    }
    return year;
  }
  // A decimal year: digits, optionally a point and more digits (no sign, no exponent: a date
  // written "2.0275e3" is more likely a mistake than a wish).
  const std::size_t point = text.find('.');
  const std::string_view whole = text.substr(0, point);
  const std::string_view fraction =
      point == std::string_view::npos ? std::string_view() : text.substr(point + 1);
  if (whole.size() != 4 || !allDigits(whole) ||
      (point != std::string_view::npos && !allDigits(fraction))) {
    return dateUsage(text);
  }
  double value = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

double todayDecimalYearUtc() {
  using namespace std::chrono;
  const year_month_day today{floor<days>(system_clock::now())};
  auto value = decimalYearFromDate(int(today.year()), int(unsigned(today.month())),
                                   int(unsigned(today.day())));
  return value.ok() ? *value : std::nan("");
}

}  // namespace geste::earth
