// The output CSV: round trips through readSession bit for bit, the docs/cli.md layout, and
// "never a partial output file left behind".

#include "core/io/csv_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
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

// Doubles of every kind a computation can produce: random bit patterns (all exponents),
// subnormals, ±0, the extremes, and ordinary magnitudes.
std::vector<double> awkwardDoubles(std::mt19937_64& prng, std::size_t n) {
  std::vector<double> out = {0.0,
                             -0.0,
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::epsilon(),
                             0.1,
                             1.0 / 3.0,
                             2.4512031,
                             -1e-300,
                             1e300,
                             123456789012345678.0};
  while (out.size() < n) {
    double v = 0.0;
    do {
      const std::uint64_t bits = prng();
      std::memcpy(&v, &bits, sizeof v);
    } while (!std::isfinite(v));
    out.push_back(v);
    const double subnormal = std::ldexp(static_cast<double>(prng() >> 12), -1074);
    out.push_back((prng() & 1) ? subnormal : -subnormal);
    out.push_back(std::uniform_real_distribution<double>(-10.0, 10.0)(prng));
  }
  out.resize(n);
  return out;
}

TEST(CsvWriter, RoundTripIsBitIdentical) {
  std::mt19937_64 prng(42);
  testing::TempDir dir;
  for (int trial = 0; trial < 5; ++trial) {
    const std::size_t n = 500 + trial * 301;
    const TimeBase time = TimeBase::uniform(200.0, 0.0, n);
    std::vector<std::vector<double>> data;
    std::vector<CsvColumn> columns;
    const char* names[] = {"ax", "ay", "az", "hx", "hy"};
    for (int k = 0; k < 5; ++k) data.push_back(awkwardDoubles(prng, n));
    for (int k = 0; k < 5; ++k) columns.push_back({names[k], data[k]});
    const std::string path = dir.path("round" + std::to_string(trial) + ".csv");
    ASSERT_TRUE(writeCsv(path, time, columns).ok());
    auto s = readSession(path);
    ASSERT_TRUE(s.ok()) << s.error().toString();
    EXPECT_EQ(s->format, "csv");
    ASSERT_EQ(s->rows(), n);
    ASSERT_TRUE(s->time.rateHz().has_value());
    EXPECT_EQ(*s->time.rateHz(), 200.0);
    for (int k = 0; k < 5; ++k) {
      const std::vector<double>& back = testing::values(*s, names[k]);
      ASSERT_EQ(back.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_TRUE(sameBits(back[i], data[k][i]))
            << names[k] << " row " << i << ": wrote " << data[k][i] << " read " << back[i];
      }
    }
  }
}

TEST(CsvWriter, ExplicitTimesRoundTripBitIdentical) {
  std::mt19937_64 prng(42);
  std::vector<double> t = {0.0};
  for (int i = 1; i < 400; ++i)
    t.push_back(t.back() + std::uniform_real_distribution<double>(1e-3, 9e-3)(prng));
  const std::vector<double> roll = awkwardDoubles(prng, t.size());
  testing::TempDir dir;
  const std::string path = dir.path("attitude.csv");
  ASSERT_TRUE(writeCsv(path, TimeBase::explicitTimes(t), {{"roll_deg", roll}}).ok());
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  ASSERT_FALSE(s->time.isUniform());
  ASSERT_EQ(s->time.explicitTimesS().size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_TRUE(sameBits(s->time.explicitTimesS()[i], t[i])) << i;
    ASSERT_TRUE(sameBits(s->channels[0].values[i], roll[i])) << i;
  }
  EXPECT_EQ(s->channels[0].name, "roll_deg");
}

TEST(CsvWriter, LayoutIsTheInterfacesContract) {
  testing::TempDir dir;
  const std::string path = dir.path("out.csv");
  const std::vector<double> roll = {0.5, -0.0}, pitch = {1e-7, 2.0};
  CsvWriteOptions options;
  options.metadata = {{"software", "geste 0.1.0"}, {"filter", "lowpass 2 Hz\norder 5"}};
  ASSERT_TRUE(writeCsv(path, TimeBase::uniform(4.0, 0.0, 2),
                       {{"roll_deg", roll}, {"pitch_deg", pitch}}, options)
                  .ok());
  EXPECT_EQ(slurp(path),
            "# software: geste 0.1.0\n# filter: lowpass 2 Hz order 5\n"
            "time_s,roll_deg,pitch_deg\n0,0.5,1e-07\n0.25,-0,2\n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->metadata, (std::vector<std::pair<std::string, std::string>>{
                             {"software", "geste 0.1.0"}, {"filter", "lowpass 2 Hz order 5"}}));
}

TEST(CsvWriter, SessionCsvKeepsNamesAndUnits) {
  Session session;
  session.time = TimeBase::uniform(100.0, 0.0, 3);
  for (const char* name : {"ax", "ay", "az", "hx", "hy", "hz", "vcc"}) {
    session.channels.push_back({name, "V", "", {1.0, 2.0, 3.5}});
  }
  session.channels.push_back({"label, with comma", "", "", {4.0, 5.0, 6.0}});
  testing::TempDir dir;
  const std::string path = dir.path("session.csv");
  ASSERT_TRUE(writeSessionCsv(path, session).ok());
  const std::string text = slurp(path);
  EXPECT_EQ(text.substr(0, text.find("0.01,")),
            "time_s,ax (V),ay (V),az (V),hx (V),hy (V),hz (V),vcc (V),\"label, with comma\"\n"
            "0,1,1,1,1,1,1,1,4\n");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), (std::vector<std::string>{"ax", "ay", "az", "hx", "hy", "hz", "vcc",
                                                         "label, with comma"}));
  EXPECT_EQ(s->channels[0].unit, "V");
  EXPECT_EQ(*s->time.rateHz(), 100.0);
}

TEST(CsvWriter, NonFiniteValueIsRefusedAndNothingIsWritten) {
  testing::TempDir dir;
  const std::string path = dir.path("nan.csv");
  const std::vector<double> v = {1.0, std::nan(""), 3.0};
  const Status s = writeCsv(path, TimeBase::uniform(1.0, 0.0, 3), {{"yaw_deg", v}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kProcessing);
  EXPECT_TRUE(testing::contains(s.error().message, "\"yaw_deg\", row 2")) << s.error().toString();
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CsvWriter, ColumnOfTheWrongLengthIsRefused) {
  testing::TempDir dir;
  const std::vector<double> v = {1.0, 2.0};
  const Status s = writeCsv(dir.path("short.csv"), TimeBase::uniform(1.0, 0.0, 3), {{"a", v}});
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CsvWriter, CancelLeavesNoFileAndKeepsTheOldOne) {
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(std::string("threads ") + std::to_string(threads));
    testing::TempDir dir;
    const std::string path = dir.write("keep.csv", "old contents\n");
    std::vector<double> v(300000, 1.25);
    CsvWriteOptions options;
    options.threads = threads;
    int calls = 0;
    options.progress = [&](double) { return ++calls < 2; };
    const Status s =
        writeCsv(path, TimeBase::uniform(1000.0, 0.0, v.size()), {{"a", v}, {"b", v}}, options);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::kCancelled);
    EXPECT_EQ(calls, 2);  // cancelled at the first report after 0, not at the end
    EXPECT_EQ(slurp(path), "old contents\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.csv"});  // no temporary left
  }
}

// The bytes a single thread writing cell after cell gives, built here independently of the
// writer's blocks: the oracle every thread count must match byte for byte.
std::string expectedBody(const std::vector<double>& time,
                         const std::vector<std::vector<double>>& data) {
  std::string out;
  char buf[32];
  for (std::size_t i = 0; i < time.size(); ++i) {
    out.append(buf, std::to_chars(buf, buf + sizeof buf, time[i]).ptr);
    for (const std::vector<double>& column : data) {
      out += ',';
      out.append(buf, std::to_chars(buf, buf + sizeof buf, column[i]).ptr);
    }
    out += '\n';
  }
  return out;
}

TEST(CsvWriter, ThreadCountDoesNotChangeTheBytes) {
  std::mt19937_64 prng(42);
  testing::TempDir dir;
  // Row counts 0, 1, fewer than the threads, a few per thread, and (with many columns, whose
  // blocks are shorter) several rounds of blocks.
  std::vector<std::size_t> row_counts = {0, 1, 2, 3, 6, 7, 8, 13, 20000, 30011};
  for (int k = 0; k < 6; ++k) row_counts.push_back(prng() % 5000);
  for (std::size_t trial = 0; trial < row_counts.size(); ++trial) {
    const std::size_t rows = row_counts[trial];
    const std::size_t column_count = rows >= 20000 ? 24 : prng() % 9;
    const bool uniform = prng() % 2 == 0;
    SCOPED_TRACE(std::string("rows ") + std::to_string(rows) + ", columns " +
                 std::to_string(column_count) +
                 (uniform ? ", uniform" : ", explicit times"));
    std::vector<double> t;
    for (std::size_t i = 0; i < rows; ++i) {
      t.push_back(i == 0 ? -3.5
                         : t.back() + std::uniform_real_distribution<double>(1e-4, 2e-2)(prng));
    }
    const TimeBase time =
        uniform ? TimeBase::uniform(1000.0, 12.25, rows) : TimeBase::explicitTimes(t);
    if (uniform) {
      for (std::size_t i = 0; i < rows; ++i) t[i] = time.at(i);
    }
    std::vector<std::vector<double>> data;
    std::vector<CsvColumn> columns;
    for (std::size_t k = 0; k < column_count; ++k) data.push_back(awkwardDoubles(prng, rows));
    for (std::size_t k = 0; k < column_count; ++k) {
      columns.push_back({std::string("c") + std::to_string(k), data[k]});
    }
    std::string header = "# software: geste\ntime_s";
    for (const CsvColumn& column : columns) header += std::string(",") + column.name;
    const std::string expected = header + "\n" + expectedBody(t, data);
    for (const int threads : {1, 2, 3, 7, 0}) {
      CsvWriteOptions options;
      options.metadata = {{"software", "geste"}};
      options.threads = threads;
      const std::string path = dir.path(std::string("t") + std::to_string(threads) + ".csv");
      ASSERT_TRUE(writeCsv(path, time, columns, options).ok()) << threads;
      const std::string written = slurp(path);
      ASSERT_EQ(written.size(), expected.size()) << "threads " << threads;
      ASSERT_TRUE(written == expected) << "threads " << threads << ": first difference at byte "
                                       << std::mismatch(written.begin(), written.end(),
                                                        expected.begin())
                                                  .first -
                                              written.begin();
    }
  }
}

TEST(CsvWriter, ProgressGoesFromZeroToOneWithAnyThreadCount) {
  // 24 columns: blocks of ~6 700 rows, so 60 000 rows take several rounds even on 7 threads.
  std::vector<double> v(60000, -0.0625);
  std::vector<CsvColumn> columns;
  for (int k = 0; k < 24; ++k) columns.push_back({std::string("c") + std::to_string(k), v});
  for (const int threads : {1, 2, 3, 7}) {
    SCOPED_TRACE(std::string("threads ") + std::to_string(threads));
    testing::TempDir dir;
    std::vector<double> seen;
    CsvWriteOptions options;
    options.threads = threads;
    options.progress = [&](double f) {
      seen.push_back(f);
      return true;
    };
    ASSERT_TRUE(writeCsv(dir.path("p.csv"), TimeBase::uniform(1000.0, 0.0, v.size()), columns,
                         options)
                    .ok());
    ASSERT_GE(seen.size(), 4u);  // 0, at least two rounds, 1
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    for (std::size_t i = 1; i < seen.size(); ++i) {
      EXPECT_GE(seen[i], seen[i - 1]) << i;
      EXPECT_LE(seen[i], 1.0) << i;
    }
  }
}

TEST(CsvWriter, NonFiniteErrorNamesTheSameCellWithAnyThreadCount) {
  // Column order first, then row: "a" row 9 although "b" is bad from row 5.
  std::vector<double> a(20, 1.0), b(20, 2.0);
  a[8] = std::numeric_limits<double>::infinity();
  b[4] = std::nan("");
  for (const int threads : {1, 2, 3, 7, 0}) {
    testing::TempDir dir;
    CsvWriteOptions options;
    options.threads = threads;
    const Status s =
        writeCsv(dir.path("bad.csv"), TimeBase::uniform(1.0, 0.0, 20), {{"a", a}, {"b", b}},
                 options);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::kProcessing);
    EXPECT_EQ(s.error().message,
              "column \"a\", row 9, is infinite; a CSV file holds finite numbers only")
        << threads;
    EXPECT_TRUE(dir.entries().empty());
  }
}

TEST(CsvWriter, NegativeThreadCountIsAUsageError) {
  CsvWriteOptions options;
  options.threads = -1;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_TRUE(testing::contains(why, "threads")) << why;
  EXPECT_TRUE(CsvWriteOptions{}.isValid(nullptr));
  testing::TempDir dir;
  const std::vector<double> v = {1.0};
  const Status s = writeCsv(dir.path("x.csv"), TimeBase::uniform(1.0, 0.0, 1), {{"a", v}}, options);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CsvWriter, MissingFolderIsAnIoErrorNamingThePath) {
  const std::vector<double> v = {1.0};
  const Status s =
      writeCsv("/nonexistent/geste/out.csv", TimeBase::uniform(1.0, 0.0, 1), {{"a", v}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kIo);
  EXPECT_EQ(s.error().file, "/nonexistent/geste/out.csv");
}

TEST(CsvWriter, HeaderCellQuoting) {
  EXPECT_EQ(csvHeaderCell("roll_deg"), "roll_deg");
  EXPECT_EQ(csvHeaderCell("a,b"), "\"a,b\"");
  EXPECT_EQ(csvHeaderCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvHeaderCell(" padded"), "\" padded\"");
  EXPECT_EQ(csvHeaderCell("2.7447"), "\"2.7447\"");  // a name that reads as a number
  EXPECT_EQ(csvHeaderCell("2026-12-13 10:31:12"), "\"2026-12-13 10:31:12\"");
  EXPECT_EQ(csvHeaderCell("3d_acc"), "3d_acc");
}

TEST(CsvWriter, NamesThatLookLikeNumbersSurviveTheRoundTrip) {
  // From a decimal-comma file, "2.5" is a name; in the CSV (decimal point) it must stay one.
  Session session;
  session.time = TimeBase::uniform(10.0, 0.0, 3);
  session.channels.push_back({"2.5", "", "", {7.0, 8.0, 9.0}});
  session.channels.push_back({"ax", "", "", {1.0, 2.0, 3.0}});
  testing::TempDir dir;
  const std::string path = dir.path("numbers.csv");
  ASSERT_TRUE(writeSessionCsv(path, session).ok());
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), (std::vector<std::string>{"2.5", "ax"}));
  EXPECT_EQ(s->channels[0].values, (std::vector<double>{7.0, 8.0, 9.0}));
}

}  // namespace
}  // namespace geste::io
