// CSV in another dialect (the workbench's French Excel export): the standard dialect is
// writeCsv's bytes, the French one is the standard file with `,` -> `;` and `.` -> `,` (the
// oracle: a character mapping of writeCsv's output), and every dialect reads back through
// readSession bit for bit.

#include "core/io/csv_dialect_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::sameBits;

using test_support::slurp;

// Finite doubles of every exponent, subnormals, ±0 and ordinary magnitudes.
std::vector<double> awkwardDoubles(std::mt19937_64& prng, std::size_t n) {
  std::vector<double> out = {0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(), 0.1, 1.0 / 3.0, -1e-300};
  while (out.size() < n) {
    double v = 0.0;
    do {
      const std::uint64_t bits = prng();
      std::memcpy(&v, &bits, sizeof v);
    } while (!std::isfinite(v));
    out.push_back(v);
    out.push_back(std::uniform_real_distribution<double>(-200.0, 200.0)(prng));
  }
  out.resize(n);
  return out;
}

struct Table {
  TimeBase time;
  std::vector<std::vector<double>> data;
  std::vector<CsvColumn> columns;
};

Table randomTable(std::mt19937_64& prng, std::size_t rows, bool explicit_times) {
  Table t;
  if (explicit_times) {
    std::vector<double> times = {0.125};
    for (std::size_t i = 1; i < rows; ++i) {
      times.push_back(times.back() + std::uniform_real_distribution<double>(1e-3, 9e-3)(prng));
    }
    t.time = TimeBase::explicitTimes(times);
  } else {
    t.time = TimeBase::uniform(200.0, 3.0, rows);
  }
  const char* names[] = {"roll_deg", "pitch_deg", "yaw_deg", "ax"};
  for (int k = 0; k < 4; ++k) t.data.push_back(awkwardDoubles(prng, rows));
  for (int k = 0; k < 4; ++k) t.columns.push_back({names[k], t.data[k]});
  return t;
}

TEST(CsvDialectWriter, PresetsAreWhatTheyClaim) {
  EXPECT_TRUE(standardCsvDialect().isStandard());
  EXPECT_EQ(standardCsvDialect().delimiter, ',');
  EXPECT_EQ(standardCsvDialect().decimal_separator, '.');
  EXPECT_FALSE(standardCsvDialect().utf8_bom);
  const CsvDialect fr = frenchExcelCsvDialect();
  EXPECT_FALSE(fr.isStandard());
  EXPECT_EQ(fr.delimiter, ';');
  EXPECT_EQ(fr.decimal_separator, ',');
  EXPECT_TRUE(fr.utf8_bom);
  EXPECT_TRUE(fr.isValid(nullptr));
}

TEST(CsvDialectWriter, StandardDialectIsWriteCsvByteForByte) {
  std::mt19937_64 prng(42);
  testing::TempDir dir;
  for (int trial = 0; trial < 4; ++trial) {
    const Table t = randomTable(prng, 300 + 97 * trial, trial % 2 == 1);
    CsvWriteOptions options;
    options.metadata = {{"software", "geste 0.1.0"}, {"filter", "none"}};
    const std::string a = dir.path("a" + std::to_string(trial) + ".csv");
    const std::string b = dir.path("b" + std::to_string(trial) + ".csv");
    ASSERT_TRUE(writeCsv(a, t.time, t.columns, options).ok());
    ASSERT_TRUE(writeCsvInDialect(b, t.time, t.columns, standardCsvDialect(), options).ok());
    EXPECT_EQ(slurp(a), slurp(b)) << trial;
  }
}

TEST(CsvDialectWriter, FrenchIsTheStandardFileWithItsCharactersMapped) {
  std::mt19937_64 prng(7);
  testing::TempDir dir;
  for (int trial = 0; trial < 4; ++trial) {
    const Table t = randomTable(prng, 250 + 61 * trial, trial % 2 == 0);
    const std::string standard = dir.path("std.csv");
    const std::string french = dir.path("fr.csv");
    ASSERT_TRUE(writeCsv(standard, t.time, t.columns).ok());
    ASSERT_TRUE(writeCsvInDialect(french, t.time, t.columns, frenchExcelCsvDialect()).ok());
    std::string expected = slurp(standard);
    for (char& c : expected) {
      if (c == ',') {
        c = ';';
      } else if (c == '.') {
        c = ',';
      }
    }
    EXPECT_EQ(slurp(french), "\xEF\xBB\xBF" + expected) << trial;
  }
}

TEST(CsvDialectWriter, EveryDialectReadsBackBitForBit) {
  std::mt19937_64 prng(42);
  testing::TempDir dir;
  const CsvDialect dialects[] = {
      frenchExcelCsvDialect(),
      CsvDialect{.delimiter = ';', .decimal_separator = ',', .utf8_bom = false},
      CsvDialect{.delimiter = '\t', .decimal_separator = '.', .utf8_bom = false},
      CsvDialect{.delimiter = '\t', .decimal_separator = ',', .utf8_bom = true},
      CsvDialect{.delimiter = ';', .decimal_separator = '.', .utf8_bom = false},
  };
  int trial = 0;
  for (const CsvDialect& dialect : dialects) {
    const bool explicit_times = trial % 2 == 1;
    const Table t = randomTable(prng, 400, explicit_times);
    const std::string path = dir.path("d" + std::to_string(trial++) + ".csv");
    ASSERT_TRUE(writeCsvInDialect(path, t.time, t.columns, dialect).ok());
    auto s = readSession(path);
    ASSERT_TRUE(s.ok()) << s.error().toString();
    ASSERT_EQ(s->rows(), t.time.size());
    for (std::size_t i = 0; i < t.time.size(); ++i) {
      ASSERT_TRUE(sameBits(s->time.at(i), t.time.at(i)) || !explicit_times) << i;
    }
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      const std::vector<double>& back = testing::values(*s, t.columns[k].name);
      ASSERT_EQ(back.size(), t.time.size());
      for (std::size_t i = 0; i < back.size(); ++i) {
        ASSERT_TRUE(sameBits(back[i], t.data[k][i]))
            << "dialect " << trial << " column " << t.columns[k].name << " row " << i;
      }
    }
  }
}

TEST(CsvDialectWriter, MetadataLinesComeAfterTheBomAndReadBack) {
  testing::TempDir dir;
  const std::string path = dir.path("meta.csv");
  const std::vector<double> roll = {0.5, -1.25};
  CsvWriteOptions options;
  options.metadata = {{"software", "geste 0.1.0"}, {"site", "48.85,2.35,35\nParis"}};
  ASSERT_TRUE(writeCsvInDialect(path, TimeBase::uniform(4.0, 0.0, 2), {{"roll_deg", roll}},
                                frenchExcelCsvDialect(), options)
                  .ok());
  EXPECT_EQ(slurp(path),
            "\xEF\xBB\xBF# software: geste 0.1.0\n# site: 48.85,2.35,35 Paris\n"
            "time_s;roll_deg\n0;0,5\n0,25;-1,25\n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->metadata.front(), (std::pair<std::string, std::string>{"software", "geste 0.1.0"}));
}

TEST(CsvDialectWriter, HeaderCellHoldingTheDelimiterIsQuoted) {
  EXPECT_EQ(csvHeaderCellInDialect("a;b", standardCsvDialect()), "a;b");
  EXPECT_EQ(csvHeaderCellInDialect("a;b", frenchExcelCsvDialect()), "\"a;b\"");
  EXPECT_EQ(csvHeaderCellInDialect("a,b", frenchExcelCsvDialect()), "\"a,b\"");
  EXPECT_EQ(csvHeaderCellInDialect("roll_deg", frenchExcelCsvDialect()), "roll_deg");
  const CsvDialect tab{.delimiter = '\t', .decimal_separator = '.', .utf8_bom = false};
  EXPECT_EQ(csvHeaderCellInDialect("a\tb", tab), "\"a\tb\"");
}

TEST(CsvDialectWriter, InvalidDialectIsRefusedAndNothingIsWritten) {
  testing::TempDir dir;
  const std::vector<double> v = {1.0};
  const CsvDialect bad[] = {
      CsvDialect{.delimiter = ',', .decimal_separator = ',', .utf8_bom = false},
      CsvDialect{.delimiter = '|', .decimal_separator = '.', .utf8_bom = false},
      CsvDialect{.delimiter = ';', .decimal_separator = ' ', .utf8_bom = false},
  };
  for (const CsvDialect& dialect : bad) {
    std::string why;
    EXPECT_FALSE(dialect.isValid(&why));
    EXPECT_FALSE(why.empty());
    const Status s = writeCsvInDialect(dir.path("x.csv"), TimeBase::uniform(1.0, 0.0, 1),
                                       {{"a", v}}, dialect);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CsvDialectWriter, NonFiniteValueIsRefusedNamingColumnAndRow) {
  testing::TempDir dir;
  const std::vector<double> v = {1.0, 2.0, std::numeric_limits<double>::infinity()};
  const Status s = writeCsvInDialect(dir.path("inf.csv"), TimeBase::uniform(1.0, 0.0, 3),
                                     {{"yaw_deg", v}}, frenchExcelCsvDialect());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kProcessing);
  EXPECT_TRUE(testing::contains(s.error().message, "\"yaw_deg\", row 3, is infinite"))
      << s.error().toString();
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CsvDialectWriter, CancelLeavesTheOldFileAndNoTemporary) {
  testing::TempDir dir;
  const std::string path = dir.write("keep.csv", "old contents\n");
  std::vector<double> v(300000, 1.25);
  CsvWriteOptions options;
  int calls = 0;
  options.progress = [&](double) { return ++calls < 2; };
  const Status s = writeCsvInDialect(path, TimeBase::uniform(1000.0, 0.0, v.size()),
                                     {{"a", v}, {"b", v}}, frenchExcelCsvDialect(), options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kCancelled);
  EXPECT_EQ(slurp(path), "old contents\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.csv"});
}

}  // namespace
}  // namespace geste::io
