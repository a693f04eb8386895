// --columns, the --rate rules, progress and cancel, and independence from the C locale.

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <string>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::anyWarningContains;
using testing::contains;
using testing::niText;
using testing::values;

ReadOptions withColumns(const std::string& spec) {
  ReadOptions options;
  auto parsed = parseColumnSpec(spec);
  EXPECT_TRUE(parsed.ok()) << spec;
  if (parsed.ok()) options.columns = *parsed;
  return options;
}

TEST(TextReaderColumns, SpecDecidesRolesExactly) {
  auto s = readSession(niText("english_200hz.txt"), withColumns("time,hx,hy,hz,ax,ay,az,supply"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(),
            (std::vector<std::string>{"hx", "hy", "hz", "ax", "ay", "az", "supply"}));
  EXPECT_EQ(values(*s, "hx")[0], 2.4512031);  // the file's "Ax (V)" column
  EXPECT_EQ(values(*s, "supply")[0], 5.0012001);
  EXPECT_EQ(s->find("hx")->source_name, "Ax (V)");
  EXPECT_EQ(s->find("hx")->unit, "V");
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_TRUE(s->warnings.empty());
}

TEST(TextReaderColumns, DashDropsAColumnAndNoTimeRoleMeansNoTimeColumn) {
  ReadOptions options = withColumns("-,ax,ay,az,hx,hy,hz,-");
  options.rate_hz = 50.0;
  auto s = readSession(niText("english_200hz.txt"), options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_FALSE(s->time_column);
  EXPECT_EQ(s->channels.size(), 6u);
  EXPECT_EQ(s->find("vcc"), nullptr);
  EXPECT_EQ(*s->time.rateHz(), 50.0);
  // The header says 200 Hz: overriding it is said.
  EXPECT_TRUE(anyWarningContains(*s, "{rate_hz=50 Hz} overrides the header's")) << s->warnings[0];
}

TEST(TextReaderColumns, TimeMayBeAnyColumn) {
  testing::TempDir dir;
  const std::string path = dir.write("t.csv", "a,b,c\n1.5,0.00,7\n1.6,0.01,8\n1.7,0.02,9\n");
  auto s = readSession(path, withColumns("ax,time,ay"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_TRUE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 100.0);
  EXPECT_EQ(values(*s, "ax"), (std::vector<double>{1.5, 1.6, 1.7}));
  EXPECT_EQ(values(*s, "ay"), (std::vector<double>{7, 8, 9}));
}

TEST(TextReaderColumns, FewerRolesDropTheLastColumnsWithAWarning) {
  auto s = readSession(niText("english_200hz.txt"), withColumns("time,ax,ay,az,hx,hy"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channels.size(), 5u);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_EQ(s->warnings[0],
            "{columns} gives 6 column roles for the file's 8 columns; the last 2 "
            "columns are not read");
}

TEST(TextReaderColumns, MoreRolesThanColumnsIsAnErrorNamingBothCounts) {
  auto s =
      readSession(niText("english_200hz.txt"), withColumns("time,ax,ay,az,hx,hy,hz,vcc,extra"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_TRUE(contains(s.error().message, "9 column roles")) << s.error().toString();
  EXPECT_TRUE(contains(s.error().message, "8 columns")) << s.error().toString();
  EXPECT_EQ(s.error().file, niText("english_200hz.txt"));
}

TEST(TextReaderColumns, DateTimeColumnCannotBeAChannel) {
  auto s = readSession(niText("datetime_iso.txt"), withColumns("ax,ay,az,hx,hy,hz,vcc"));
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.error().message, "date-times")) << s.error().toString();
  auto ok = readSession(niText("datetime_iso.txt"), withColumns("time,ax,ay,az,hx,hy,hz"));
  ASSERT_TRUE(ok.ok()) << ok.error().toString();
  EXPECT_EQ(*ok->time.rateHz(), 100.0);
}

TEST(TextReaderColumns, WithoutSpecUnitsGoToChannelsAndSourceNamesStayAsWritten) {
  auto s = readSession(niText("english_200hz.txt"));
  ASSERT_TRUE(s.ok());
  for (std::size_t k = 0; k < s->channels.size(); ++k) {
    EXPECT_EQ(s->channels[k].unit, "V");
  }
  EXPECT_EQ(s->find("vcc")->source_name, "Vcc (V)");
}

TEST(TextReaderRate, NoTimeColumnNoHeaderRateNoRateIsAUsageError) {
  auto s = readSession(niText("headerless_7ch.txt"));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(s.error().file, niText("headerless_7ch.txt"));
}

TEST(TextReaderRate, DisagreeingRateWithATimeColumnIsAWarningAndTheFileWins) {
  ReadOptions options;
  options.rate_hz = 100.0;
  auto s = readSession(niText("english_200hz.txt"), options);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_EQ(s->warnings[0],
            "{rate_hz=100 Hz} disagrees with the time column \"Time (s)\" (200 Hz); "
            "the file's times are used");
  options.rate_hz = 200.0;  // agreeing: silent
  auto same = readSession(niText("english_200hz.txt"), options);
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(same->warnings.empty());
}

TEST(TextReaderRate, HeaderRateIsCheckedAgainstTheTimeColumn) {
  testing::TempDir dir;
  const std::string path = dir.write(
      "h.txt", "Sample Rate (Hz)\t250\n\nTime (s)\tAx\n0.000\t1\n0.005\t2\n0.010\t3\n0.015\t4\n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_TRUE(contains(s->warnings[0], "\"Sample Rate (Hz)\" (250 Hz) disagrees"))
      << s->warnings[0];
}

TEST(TextReaderRate, HeaderIntervalAndRateSpellings) {
  testing::TempDir dir;
  const std::pair<std::string, double> cases[] = {
      {"dt\t0.004\n", 250.0},
      {"Delta_X\t1.000000E-3\t1.000000E-3\n", 1000.0},
      {"Sampling interval (ms)\t2\n", 500.0},
      {"Rate\t2 kHz\n", 2000.0},
      {"Fr\xC3\xA9quence d'\xC3\xA9"
       "chantillonnage (Hz)\t128\n",
       128.0},
      {"# sample rate: 64\n", 64.0},
  };
  for (const auto& [line, rate] : cases) {
    const std::string path = dir.write("r.txt", line + "Ax\tAy\n1\t2\n3\t4\n5\t6\n");
    auto s = readSession(path);
    ASSERT_TRUE(s.ok()) << line << s.error().toString();
    ASSERT_TRUE(s->time.rateHz().has_value()) << line;
    EXPECT_DOUBLE_EQ(*s->time.rateHz(), rate) << line;
    EXPECT_FALSE(s->time_column);
  }
}

TEST(TextReaderRate, InvalidRateOrFormatOptionIsAUsageError) {
  ReadOptions options;
  options.rate_hz = -5.0;
  auto s = readSession(niText("english_200hz.txt"), options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  ReadOptions bad_format;
  bad_format.format = SessionFormat::kSimulated;  // no reader makes it
  auto f = readSession(niText("english_200hz.txt"), bad_format);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind, ErrorKind::kUsage);
}

// A file large enough for many progress reports (~200 KB).
std::string bigFile(const testing::TempDir& dir) {
  std::string body = "Time (s)\tAx\tAy\n";
  char row[96];
  for (int i = 0; i < 8000; ++i) {
    std::snprintf(row, sizeof row, "%.6f\t%.7f\t%.7f\n", i / 1000.0, 2.5 + 1e-4 * (i % 97),
                  1.5 - 1e-4 * (i % 89));
    body += row;
  }
  return dir.write("big.txt", body);
}

TEST(TextReaderProgress, FractionsAreNonDecreasingAndEndAtOne) {
  testing::TempDir dir;
  const std::string path = bigFile(dir);
  std::vector<double> seen;
  ReadOptions options;
  options.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  auto s = readSession(path, options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->rows(), 8000u);
  ASSERT_GE(seen.size(), 10u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]) << i;
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(TextReaderProgress, CancelReturnsCancelledAndNoSession) {
  testing::TempDir dir;
  const std::string path = bigFile(dir);
  int calls = 0;
  ReadOptions options;
  options.progress = [&](double f) { return ++calls < 3 && f < 0.5; };
  auto s = readSession(path, options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kCancelled);
  EXPECT_EQ(calls, 3);
}

TEST(TextReaderLocale, ParsingDoesNotDependOnTheCLocale) {
  // Under a French locale strtod would read "2.4512031" as 2; the readers never ask the
  // locale. Without the locale on this machine only the C-locale half runs (and says so).
  const std::string saved = std::setlocale(LC_ALL, nullptr);
  const bool french = std::setlocale(LC_ALL, "fr_FR.UTF-8") != nullptr ||
                      std::setlocale(LC_ALL, "fr_FR.utf8") != nullptr;
  if (!french) {
    std::printf(
        "[ NOTE     ] locale fr_FR.UTF-8 is not installed: the locale half of this "
        "test is skipped, the C-locale half runs\n");
  } else {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", 1.5);
    EXPECT_STREQ(buf, "1,5");  // the locale is really active
  }
  auto en = readSession(niText("english_200hz.txt"));
  auto csv = readSession(testing::csvData("plain.csv"));
  auto fr = readSession(niText("french_200hz.txt"));
  std::setlocale(LC_ALL, saved.c_str());
  ASSERT_TRUE(en.ok()) << en.error().toString();
  ASSERT_TRUE(csv.ok()) << csv.error().toString();
  ASSERT_TRUE(fr.ok()) << fr.error().toString();
  EXPECT_EQ(values(*en, "ax")[1], 2.4515198);
  EXPECT_EQ(values(*csv, "ax")[1], 2.4515198);
  EXPECT_EQ(values(*fr, "ax")[1], 2.4515198);
  EXPECT_EQ(*en->time.rateHz(), 200.0);
}

}  // namespace
}  // namespace geste::io
