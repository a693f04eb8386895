// Plain CSV through readSession: the files of tests/data/csv (README there).

#include <gtest/gtest.h>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::csvData;
using testing::values;

const std::vector<std::string> kMedallion6 = {"ax", "ay", "az", "hx", "hy", "hz"};

TEST(CsvReader, PlainCsvWithTimeS) {
  auto s = readSession(csvData("plain.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "csv");
  EXPECT_TRUE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 50.0);
  EXPECT_EQ(s->channelNames(), kMedallion6);
  EXPECT_EQ(s->rows(), 10u);
  EXPECT_EQ(values(*s, "ax")[0], 2.4512031);
  EXPECT_EQ(values(*s, "hz")[1], 2.2634723);
  EXPECT_TRUE(s->metadata.empty());
  EXPECT_TRUE(s->warnings.empty());
}

TEST(CsvReader, CommentMetadataLinesBeforeTheHeader) {
  auto s = readSession(csvData("with_metadata.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "csv");
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"software", "geste 0.1.0"},
      {"calibration", "calib-2026-12-13.json"},
      {"filter", "lowpass 2 Hz, order 5"}};
  EXPECT_EQ(s->metadata, metadata);
  EXPECT_EQ(s->rows(), 10u);
}

TEST(CsvReader, ExcelUtf8WithBomAndCrlf) {
  auto s = readSession(csvData("excel_utf8_bom_crlf.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channels.size(), 7u);
  EXPECT_EQ(s->channels[0].source_name, "Ax (V)");  // no BOM left in the first name
  EXPECT_EQ(*s->time.rateHz(), 100.0);
  EXPECT_EQ(values(*s, "vcc")[0], 5.0012001);
}

TEST(CsvReader, QuotedHeaderCellsWithCommasAndQuotes) {
  auto s = readSession(csvData("quoted_header.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  ASSERT_EQ(s->channels.size(), 3u);
  EXPECT_EQ(s->channels[0].source_name, "Acc X, raw (V)");
  EXPECT_EQ(s->channels[1].source_name, "Acc \"Y\" (V)");
  EXPECT_EQ(s->channels[1].name, "ay");
  EXPECT_EQ(*s->time.rateHz(), 10.0);
}

TEST(CsvReader, QuotedNumbersAreNumbers) {
  testing::TempDir dir;
  const std::string path = dir.write("q.csv", "\"t\",\"ax\"\n\"0.0\",\"1.25\"\n\"0.5\",\"1.5\"\n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(values(*s, "ax"), (std::vector<double>{1.25, 1.5}));
  EXPECT_EQ(*s->time.rateHz(), 2.0);
}

TEST(CsvReader, NoHeaderAConstantStepFirstColumnIsTime) {
  auto s = readSession(csvData("no_header_time_first.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "csv");
  EXPECT_TRUE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 250.0);
  EXPECT_EQ(s->channelNames(), kMedallion6);
}

TEST(CsvReader, NonMonotonicFirstColumnIsNotTime) {
  testing::TempDir dir;
  const std::string path = dir.write("n.csv", "0.5,1\n0.2,2\n0.9,3\n0.1,4\n");
  ReadOptions options;
  options.rate_hz = 10.0;
  auto s = readSession(path, options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_FALSE(s->time_column);
  EXPECT_EQ(s->channels.size(), 2u);
  EXPECT_EQ(s->channels[0].values, (std::vector<double>{0.5, 0.2, 0.9, 0.1}));
}

TEST(CsvReader, IrregularTimeColumnKeepsItsTimesAndHasNoRate) {
  auto s = readSession(csvData("irregular_time.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_TRUE(s->time_column);
  EXPECT_FALSE(s->time.rateHz().has_value());
  EXPECT_EQ(s->time.explicitTimesS(), (std::vector<double>{0.0, 0.010, 0.023, 0.029, 0.041}));
  EXPECT_TRUE(testing::anyWarningContains(*s, "irregular"));
}

TEST(CsvReader, FrenchExcelSemicolonsInACsvFile) {
  auto s = readSession(csvData("excel_fr_semicolon.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "csv");  // named by its extension
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_EQ(values(*s, "ay")[1], 2.5108744);
}

TEST(CsvReader, TrailingCommaOnEveryLineMakesNoEmptyColumn) {
  auto s = readSession(csvData("trailing_comma.csv"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), (std::vector<std::string>{"ax", "ay"}));
  EXPECT_EQ(s->rows(), 4u);
}

TEST(CsvReader, FormatNaming) {
  testing::TempDir dir;
  const std::string body = "time_s,ax\n0,1\n1,2\n2,3\n";
  auto txt = readSession(dir.write("plain.txt", body));
  ASSERT_TRUE(txt.ok());
  EXPECT_EQ(txt->format, "csv");  // comma-delimited with a one-line header
  auto ni = readSession(dir.write("header.txt", "Operator,Jo\n" + body));
  ASSERT_TRUE(ni.ok());
  EXPECT_EQ(ni->format, "ni-text");  // a metadata block makes it NI text
  auto tab = readSession(dir.write("tab.txt", "time_s\tax\n0\t1\n1\t2\n"));
  ASSERT_TRUE(tab.ok());
  EXPECT_EQ(tab->format, "ni-text");
  ReadOptions forced;
  forced.format = SessionFormat::kCsv;
  auto f = readSession(dir.write("x.dat", "Operator,Jo\n" + body), forced);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->format, "csv");
}

TEST(CsvReader, SpacesAroundCellsAreIgnored) {
  testing::TempDir dir;
  const std::string path = dir.write("s.csv", "t , ax , ay\n0.0, 1.5 ,-2.5\n 0.1 , +1.75, 3e-2 \n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(values(*s, "ax"), (std::vector<double>{1.5, 1.75}));
  EXPECT_EQ(values(*s, "ay"), (std::vector<double>{-2.5, 0.03}));
}

}  // namespace
}  // namespace geste::io
