// The parallel read (row_streamer_parallel.cpp) against its truth, the single pass: the same
// session bit for bit, the same warnings, the same error at the same line and column, for the
// files it reads in parts and for every file it must leave to the single pass.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/io/column_plan.h"
#include "core/io/delimited_reader.h"
#include "core/io/row_streamer.h"
#include "core/io/text_sniffer.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::sameBits;
using testing::TempDir;

Result<Session> readWith(const std::string& path, int threads, ReadOptions options = {}) {
  options.threads = threads;
  DelimitedReadTuning tuning;
  tuning.parallel_min_bytes = 0;  // small test files in parts too
  return readDelimitedText(path, options, {}, tuning);
}

// The parts the parallel read used (0: it left the file to the single pass).
std::size_t partsUsed(const std::string& path, int threads, const ReadOptions& options = {}) {
  auto layout = sniffTextLayout(path, {}, {});
  EXPECT_TRUE(layout.ok());
  if (!layout) return 0;
  auto plan = planColumns(*layout, options, path);
  EXPECT_TRUE(plan.ok());
  if (!plan) return 0;
  RowStreamer streamer(path, *layout, *plan);
  (void)streamer.run({}, {}, ParallelReadOptions{threads, 0});
  return streamer.parallelParts();
}

void expectSameSession(const Session& a, const Session& b) {
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.time_column, b.time_column);
  EXPECT_EQ(a.metadata, b.metadata);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.time.isUniform(), b.time.isUniform());
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_TRUE(sameBits(a.time.startS(), b.time.startS()));
  if (a.time.isUniform()) {
    EXPECT_TRUE(sameBits(*a.time.rateHz(), *b.time.rateHz()));
  } else {
    for (std::size_t i = 0; i < a.time.size(); ++i) {
      ASSERT_TRUE(sameBits(a.time.explicitTimesS()[i], b.time.explicitTimesS()[i])) << i;
    }
  }
  ASSERT_EQ(a.channels.size(), b.channels.size());
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    EXPECT_EQ(a.channels[c].name, b.channels[c].name);
    EXPECT_EQ(a.channels[c].unit, b.channels[c].unit);
    EXPECT_EQ(a.channels[c].source_name, b.channels[c].source_name);
    ASSERT_EQ(a.channels[c].values.size(), b.channels[c].values.size());
    for (std::size_t i = 0; i < a.channels[c].values.size(); ++i) {
      ASSERT_TRUE(sameBits(a.channels[c].values[i], b.channels[c].values[i]))
          << a.channels[c].name << " row " << i;
    }
  }
}

// Reads `path` with 1 thread and with several: the same outcome, session or error.
void expectSameOutcome(const std::string& path, const ReadOptions& options = {}) {
  auto one = readWith(path, 1, options);
  for (const int threads : {2, 3, 5, 0}) {
    SCOPED_TRACE(path + ", " + std::to_string(threads) + " threads");
    auto many = readWith(path, threads, options);
    ASSERT_EQ(one.ok(), many.ok()) << (one.ok() ? many.error().toString() : one.error().toString());
    if (one.ok()) {
      expectSameSession(*one, *many);
    } else {
      EXPECT_EQ(one.error().toString(), many.error().toString());
    }
  }
}

struct Style {
  const char* delimiter = "\t";
  char decimal = ',';
  const char* line_end = "\n";
  bool header_block = true;  // the NI key/value block before the names row
  bool time = true;
  int time_decimals = 6;     // < 0: shortest form (varying decimals)
  bool pair_times = false;   // a LabVIEW graph export: a time column per channel
  bool bom = false;
};

std::string number(double v, int decimals, char decimal) {
  char buf[64];
  if (decimals < 0) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    // Shortest form: the fewest digits that read back.
    for (int p = 1; p <= 17; ++p) {
      std::snprintf(buf, sizeof buf, "%.*g", p, v);
      if (std::strtod(buf, nullptr) == v) {
        s = buf;
        break;
      }
    }
    for (char& c : s) {
      if (c == '.') c = decimal;
    }
    return s;
  }
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  for (char& c : s) {
    if (c == '.') c = decimal;
  }
  return s;
}

std::vector<std::string> rowsOf(const Style& style, std::size_t rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < rows; ++i) {
    std::string row;
    const double t = static_cast<double>(i) / 200.0;
    if (style.time) row += number(t, style.time_decimals, style.decimal);
    for (int c = 0; c < 3; ++c) {
      if (!row.empty()) row += style.delimiter;
      if (style.pair_times && c > 0) {
        row += number(t, style.time_decimals, style.decimal);
        row += style.delimiter;
      }
      row += number(2.5 + 0.5 * std::sin(0.01 * static_cast<double>(i) + c) + noise(rng), 7,
                    style.decimal);
    }
    out.push_back(row);
  }
  return out;
}

std::string fileOf(const Style& style, const std::vector<std::string>& rows) {
  std::string text = style.bom ? "\xEF\xBB\xBF" : "";
  const std::string e = style.line_end;
  if (style.header_block) {
    text += std::string("Nom de la tache") + style.delimiter + "Essai" + e;
    text += std::string("Frequence d'echantillonnage (Hz)") + style.delimiter + "200" + e + e;
  }
  std::string names;
  if (style.time) names += "Temps (s)";
  const char* channels[] = {"Ax (V)", "Ay (V)", "Az (V)"};
  for (int c = 0; c < 3; ++c) {
    if (!names.empty()) names += style.delimiter;
    if (style.pair_times && c > 0) {
      names += "Temps (s)";
      names += style.delimiter;
    }
    names += channels[c];
  }
  text += names + e;
  for (const std::string& row : rows) text += row + e;
  return text;
}

TEST(ParallelRead, WellFormedFilesAreReadInPartsWithTheSinglePassBits) {
  TempDir dir;
  struct Case {
    const char* name;
    Style style;
  };
  Style crlf;
  crlf.line_end = "\r\n";
  Style csv;
  csv.delimiter = ",";
  csv.decimal = '.';
  csv.header_block = false;
  csv.time_decimals = 3;
  Style semicolons;
  semicolons.delimiter = ";";
  semicolons.bom = true;
  semicolons.header_block = false;
  Style no_time;
  no_time.time = false;
  Style pairs;
  pairs.pair_times = true;
  const Case cases[] = {{"ni.txt", Style{}},      {"crlf.txt", crlf},     {"dot.csv", csv},
                        {"semi.txt", semicolons}, {"rate.txt", no_time}, {"pairs.txt", pairs}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir.write(c.name, fileOf(c.style, rowsOf(c.style, 5000, 7)));
    EXPECT_GT(partsUsed(path, 3), 3u);  // parts of a few rows each, handed to 3 threads
    EXPECT_EQ(partsUsed(path, 1), 0u);
    expectSameOutcome(path);
    auto read = readWith(path, 3);
    ASSERT_TRUE(read.ok()) << read.error().toString();
    EXPECT_EQ(read->rows(), 5000u);
  }
}

// Everything the fast path does not take, anywhere in the file: the single pass reads it (or
// refuses it) exactly as it always has.
TEST(ParallelRead, WhatOnlyTheSinglePassHandlesGivesItsSessionOrItsError) {
  TempDir dir;
  const Style style;
  const std::vector<std::string> good = rowsOf(style, 6000, 11);
  struct Case {
    std::string name;
    std::string text;
    bool parts;  // read in parts all the same
  };
  std::vector<Case> cases;
  auto with_row = [&](std::size_t at, const std::string& row) {
    std::vector<std::string> rows = good;
    rows[at] = row;
    return fileOf(style, rows);
  };
  cases.push_back({"bad_cell.txt", with_row(4000, "20,000000\tabc\t2,5\t2,5"), false});
  cases.push_back({"nan.txt", with_row(5990, "29,950000\tnan\t2,5\t2,5"), false});
  cases.push_back({"extra_cell.txt", with_row(100, "0,500000\t2,5\t2,5\t2,5\t2,5"), false});
  cases.push_back({"backwards.txt", with_row(4500, "1,000000\t2,5\t2,5\t2,5"), false});
  // A late, irregular time: read in parts, the tracker (fed in row order) finds it.
  cases.push_back({"jitter.txt", with_row(3500, "17,500300\t2,5\t2,5\t2,5"), true});
  cases.push_back({"quoted.txt", with_row(5000, "25,000000\t\"2,5\"\t2,5\t2,5"), false});
  {
    std::vector<std::string> rows = good;
    rows.insert(rows.begin() + 3000, "");
    cases.push_back({"blank_inside.txt", fileOf(style, rows), false});
  }
  cases.push_back({"blank_at_end.txt", fileOf(style, good) + "\n\n", false});
  {
    std::string text = fileOf(style, good);
    text.pop_back();  // complete, but no final line ending
    cases.push_back({"unterminated.txt", text, false});
    text.resize(text.size() - 3);  // "2,49" of "2,4912345": cut short
    cases.push_back({"truncated.txt", text, false});
  }
  {
    std::string text = fileOf(style, good);
    for (char& c : text) {
      if (c == '\n') c = '\r';  // an old Mac's line ends
    }
    cases.push_back({"lone_cr.txt", text, false});
  }
  {
    Style shortest = style;
    shortest.time_decimals = -1;  // 0, 0,005, 0,01: no fixed count of decimals
    cases.push_back({"shortest_times.txt", fileOf(shortest, rowsOf(shortest, 6000, 3)), false});
  }
  {
    // A time printed with one decimal less: the window saw trailing zeros, so every row's
    // precision is its own printed one, in parts as in one pass.
    std::vector<std::string> rows = good;
    rows[4200] = "21,00000\t2,5\t2,5\t2,5";
    cases.push_back({"decimals_change.txt", fileOf(style, rows), true});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir.write(c.name, c.text);
    EXPECT_EQ(partsUsed(path, 3) > 0, c.parts);
    expectSameOutcome(path);
  }
}

TEST(ParallelRead, DateTimeColumnsAndSmallFilesStayWithTheSinglePass) {
  TempDir dir;
  std::string text = "Date,Ax (V)\n";
  for (int i = 0; i < 3000; ++i) {
    char row[96];
    std::snprintf(row, sizeof row, "2007-04-24 10:12:%02d.%03d,%.4f\n", i / 1000, i % 1000,
                  2.5 + 0.001 * i);
    text += row;
  }
  const std::string path = dir.write("datetime.csv", text);
  EXPECT_EQ(partsUsed(path, 3), 0u);
  expectSameOutcome(path);

  const Style style;
  const std::string small = dir.write("small.txt", fileOf(style, rowsOf(style, 500, 1)));
  ReadOptions options;
  options.threads = 4;
  auto read = readDelimitedText(small, options);  // the default threshold: 16 MB
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->rows(), 500u);
}

TEST(ParallelRead, CancellingStopsEveryPartAndLeavesNoSession) {
  TempDir dir;
  const Style style;
  const std::string path = dir.write("long.txt", fileOf(style, rowsOf(style, 200000, 5)));
  ReadOptions options;
  int calls = 0;
  options.progress = [&](double f) {
    ++calls;
    return f < 0.2;
  };
  auto read = readWith(path, 2, options);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().kind, ErrorKind::kCancelled);
  EXPECT_GT(calls, 1);

  options.progress = {};
  options.threads = -1;
  auto refused = readSession(path, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::kUsage);
}

}  // namespace
}  // namespace geste::io
