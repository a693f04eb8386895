#include "core/io/datetime_parse.h"

#include <gtest/gtest.h>

#include <string>

namespace geste::io {
namespace {

constexpr std::int64_t kNs = 1'000'000'000;

// Seconds since 1970 of a few UTC date-times, from Python's calendar.timegm (independent of
// the code under test): 2026-12-13T10:31:12, 2024-02-29T23:59:59, 1900-03-01, 2100-12-31T12:00.
constexpr std::int64_t k20261213T103112 = 1797157872;
constexpr std::int64_t k20240229T235959 = 1709251199;
constexpr std::int64_t k19000301 = -2203891200;
constexpr std::int64_t k21001231T12 = 4133937600;

bool parses(const std::string& text, DateTimeValue& v, const char* seps = ".,") {
  const char* end = text.data() + text.size();
  return parseDateTime(text.data(), end, seps, v) == end;
}

TEST(DateTimeParse, Iso8601WithSpaceOrTAndAnyFraction) {
  DateTimeValue v;
  ASSERT_TRUE(parses("2026-12-13T10:31:12.345", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs + 345'000'000);
  EXPECT_DOUBLE_EQ(v.quantum_s, 1e-3);
  EXPECT_EQ(v.fraction_digits, 3);
  ASSERT_TRUE(parses("2026-12-13 10:31:12,345", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs + 345'000'000);
  ASSERT_TRUE(parses("2026-12-13 10:31:12", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
  EXPECT_DOUBLE_EQ(v.quantum_s, 1.0);
  ASSERT_TRUE(parses("2026-12-13T10:31:12.123456789", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs + 123'456'789);
  EXPECT_NEAR(v.quantum_s, 1e-9, 1e-24);
}

TEST(DateTimeParse, IsoOffsetsGiveUtc) {
  DateTimeValue v;
  ASSERT_TRUE(parses("2026-12-13T11:31:12+01:00", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
  ASSERT_TRUE(parses("2026-12-13T10:31:12Z", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
  ASSERT_TRUE(parses("2026-12-13T05:01:12-0530", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
}

TEST(DateTimeParse, DayMonthYearAsLabviewAndFrenchSpreadsheetsWrite) {
  DateTimeValue v;
  ASSERT_TRUE(parses("13/12/2026 10:31:12,345", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs + 345'000'000);
  ASSERT_TRUE(parses("13.12.2026 10:31:12.345", v));
  EXPECT_EQ(v.ns, k20261213T103112 * kNs + 345'000'000);
  ASSERT_TRUE(parses("13/12/26 10:31:12", v));  // two-digit year
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
  ASSERT_TRUE(parses("29/02/2024 23:59:59", v));
  EXPECT_EQ(v.ns, k20240229T235959 * kNs);
  ASSERT_TRUE(parses("1900-03-01 00:00:00", v));
  EXPECT_EQ(v.ns, k19000301 * kNs);
  ASSERT_TRUE(parses("31/12/2100 12:00:00", v));
  EXPECT_EQ(v.ns, k21001231T12 * kNs);
}

TEST(DateTimeParse, TimeOfDayAlone) {
  DateTimeValue v;
  ASSERT_TRUE(parses("10:31:12.5", v));
  EXPECT_FALSE(v.has_date);
  EXPECT_EQ(v.ns, (10 * 3600 + 31 * 60 + 12) * kNs + 500'000'000);
}

TEST(DateTimeParse, RefusesWhatIsNotADateTime) {
  DateTimeValue v;
  for (const std::string bad :
       {"2026-13-13 10:31:12", "2025-02-29 10:00:00", "32/12/2026 10:31:12", "13/12/2026",
        "2026-12-13", "10:61:00", "24:00:00", "1.5", "13.12", "0,005", "2026-12-13X10:31:12",
        "13/12/2026 10:31", "", "abc", "2026-12-134 10:31:12", "1e5"}) {
    EXPECT_FALSE(parses(bad, v)) << bad;
  }
}

TEST(DateTimeParse, CommaFractionOnlyWhenTheCallerAllowsIt) {
  // In a comma-separated file "10:31:12,345" is a time and the next cell.
  const std::string text = "2026-12-13 10:31:12,345";
  DateTimeValue v;
  const char* end = parseDateTime(text.data(), text.data() + text.size(), ".", v);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(*end, ',');
  EXPECT_EQ(v.ns, k20261213T103112 * kNs);
}

TEST(DateTimeParse, DateOnlyRecognisedForSpaceSplitFiles) {
  const std::string a = "2026-12-13", b = "13/12/2026", c = "10:31:12";
  EXPECT_TRUE(isDateOnly(a.data(), a.data() + a.size()));
  EXPECT_TRUE(isDateOnly(b.data(), b.data() + b.size()));
  EXPECT_FALSE(isDateOnly(c.data(), c.data() + c.size()));
}

TEST(DateTimeParse, FormatsBackAsIso) {
  DateTimeValue v;
  ASSERT_TRUE(parses("13/12/2026 10:31:12,345", v));
  EXPECT_EQ(formatDateTime(v), "2026-12-13T10:31:12.345");
  ASSERT_TRUE(parses("1900-03-01 00:00:00", v));
  EXPECT_EQ(formatDateTime(v), "1900-03-01T00:00:00");
  ASSERT_TRUE(parses("23:59:59.25", v));
  EXPECT_EQ(formatDateTime(v), "23:59:59.25");
}

}  // namespace
}  // namespace geste::io
