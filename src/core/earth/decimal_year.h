#pragma once
// Dates for the magnetic model, as decimal years (2027.5 = the middle of 2027).
//
// Convention (NOAA's WMM software, MAG_DateToYear): a calendar date at 0 h UTC is
//     year + (day_of_year - 1) / days_in_year,
// so 2025-01-01 is 2025.0 and 2028-12-31 is 2028 + 365/366. The time of day is not used: the
// field changes by ~0.1 nT a day, far below the model's own uncertainty.

#include <string_view>

#include "core/common/result.h"

namespace geste::earth {

// The decimal year of a valid Gregorian date; an input Error for 2025-02-29, month 13, ...
Result<double> decimalYearFromDate(int year, int month, int day);

// Parses "YYYY-MM-DD" (ISO 8601 calendar date) or a decimal year ("2027.5", "2026"). Any
// other text is a usage Error that shows both accepted forms. The range is not checked here
// (the model refuses the dates it does not cover).
Result<double> parseDecimalYear(std::string_view text);

// Today's date in UTC, as a decimal year (the default date of `geste site` and `--site`).
double todayDecimalYearUtc();

}  // namespace geste::earth
