#pragma once
// The check shared by the writers whose options carry a recording's date, start time and digit
// counts (NiTextWriteOptions, LvmWriteOptions): the same fields, the same ranges, one text.

#include <string>

namespace geste::io {

// `Options` has int year, month, day, hour, minute, second, millisecond, value_decimals and
// time_decimals.
template <typename Options>
bool writeStampIsValid(const Options& o, std::string* why) {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (o.year < 1 || o.year > 9999 || o.month < 1 || o.month > 12 || o.day < 1 || o.day > 31) {
    return fail("date must be a valid year (1-9999), month (1-12) and day (1-31)");
  }
  if (o.hour < 0 || o.hour > 23 || o.minute < 0 || o.minute > 59 || o.second < 0 ||
      o.second > 60 || o.millisecond < 0 || o.millisecond > 999) {
    return fail("start time must be hh (0-23), mm (0-59), ss (0-60), ms (0-999)");
  }
  if (o.value_decimals < -1 || o.value_decimals > 17 || o.time_decimals < 0 ||
      o.time_decimals > 12) {
    return fail("value decimals must be in [-1, 17] and time decimals in [0, 12]");
  }
  return true;
}

}  // namespace geste::io
