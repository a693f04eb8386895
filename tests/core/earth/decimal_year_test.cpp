#include "core/earth/decimal_year.h"

#include <gtest/gtest.h>

#include <ctime>

namespace geste::earth {
namespace {

TEST(DecimalYear, FollowsNoaasDayOfYearConvention) {
  EXPECT_EQ(*decimalYearFromDate(2025, 1, 1), 2025.0);
  EXPECT_EQ(*decimalYearFromDate(2027, 7, 2), 2027.0 + 182.0 / 365.0);  // day 183
  EXPECT_EQ(*decimalYearFromDate(2028, 3, 1), 2028.0 + 60.0 / 366.0);   // leap year
  EXPECT_EQ(*decimalYearFromDate(2028, 12, 31), 2028.0 + 365.0 / 366.0);
  EXPECT_TRUE(decimalYearFromDate(2000, 2, 29).ok());   // divisible by 400: leap
  EXPECT_FALSE(decimalYearFromDate(2100, 2, 29).ok());  // divisible by 100: not leap
  EXPECT_FALSE(decimalYearFromDate(2025, 2, 29).ok());
  EXPECT_FALSE(decimalYearFromDate(2025, 4, 31).ok());
  EXPECT_FALSE(decimalYearFromDate(2025, 0, 1).ok());
}

TEST(DecimalYear, ParsesDatesAndDecimalYears) {
  EXPECT_EQ(*parseDecimalYear("2026-03-15"), 2026.0 + 73.0 / 365.0);
  EXPECT_EQ(*parseDecimalYear("2027.5"), 2027.5);
  EXPECT_EQ(*parseDecimalYear("2026"), 2026.0);
  for (const char* bad : {"", "27.5", "2027-7-2", "2027/07/02", "-2027", "2.0275e3", "2027.5x",
                          "2026.",
                          "2026-02-30", "20260315", "2026-03-15T12:00"}) {
    auto r = parseDecimalYear(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage) << bad;
  }
  EXPECT_EQ(parseDecimalYear("2026-02-30").error().message,
            "expected a calendar date that exists, found \"2026-02-30\"");
  EXPECT_EQ(parseDecimalYear("2026-3-15").error().message,
            "expected a date YYYY-MM-DD (e.g. 2026-03-15) or a decimal year (e.g. 2027.5), found "
            "\"2026-3-15\"");
}

TEST(DecimalYear, TodayIsTheUtcDate) {
  // Independent of std::chrono: the C library's UTC calendar.
  for (int attempt = 0; attempt < 2; ++attempt) {  // retry once if midnight UTC passed between
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    const double expected = *decimalYearFromDate(utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday);
    const double today = todayDecimalYearUtc();
    if (today == expected || attempt == 1) {
      EXPECT_EQ(today, expected);
      break;
    }
  }
}

}  // namespace
}  // namespace geste::earth
