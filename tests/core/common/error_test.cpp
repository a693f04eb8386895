#include "core/common/error.h"

#include <gtest/gtest.h>

#include "core/common/result.h"

namespace geste {
namespace {

TEST(Error, FormatsFileLineColumnExpectedFound) {
  const Error e = Error::at("s.txt", 12, 7, "a number", "\"abc\"");
  EXPECT_EQ(e.toString(), "s.txt:12:7: expected a number, found \"abc\"");
  EXPECT_EQ(e.kind, ErrorKind::kInput);
}

TEST(Error, LeavesOutUnknownParts) {
  EXPECT_EQ(Error::io("a.csv", "cannot open").toString(), "a.csv: cannot open");
  EXPECT_EQ(Error::usage("bad option").toString(), "bad option");
  Error no_column = Error::at("f", 3, 0, "x", "y");
  EXPECT_EQ(no_column.toString(), "f:3: expected x, found y");
}

TEST(QuoteFound, EscapesControlAndInvalidBytesAndCuts) {
  EXPECT_EQ(quoteFound(""), "nothing");
  EXPECT_EQ(quoteFound("ab\tc"), "\"ab\\tc\"");
  EXPECT_EQ(quoteFound(std::string("a\0b", 3)), "\"a\\x00b\"");
  EXPECT_EQ(quoteFound("\xE9t\xE9"), "\"\\xE9t\\xE9\"");          // Latin-1, not UTF-8
  EXPECT_EQ(quoteFound("\xC3\xA9t\xC3\xA9"), "\"\xC3\xA9t\xC3\xA9\"");  // UTF-8 kept
  const std::string long_text(10'000'000, 'x');
  const std::string q = quoteFound(long_text, 10);
  EXPECT_EQ(q, "\"xxxxxxxxxx\"... (10000000 bytes)");
}

TEST(Result, HoldsValueOrError) {
  Result<int> good = 3;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  Result<int> bad = Error::input("nope");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "nope");
  Status fine;
  EXPECT_TRUE(fine.ok());
  Status failed = Error::cancelled();
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().kind, ErrorKind::kCancelled);
}

}  // namespace
}  // namespace geste
