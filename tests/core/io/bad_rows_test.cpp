// ReadOptions::skip_bad_rows on the three readers: a generated file is damaged on rows drawn
// by a seeded generator (a cell that is not a number, a cell missing, a cell too many, a line
// emptied, a time going back), and the rows left out must be exactly those, the kept rows'
// values and times exactly the undamaged file's.

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/io/bad_rows.h"
#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::TempFiles;
using testing::values;

struct Row {
  double t_s = 0.0;
  double a = 0.0;
  double b = 0.0;
};

// Rows printed with fixed decimals, so the expected values are what strtod makes of the same
// text (an independent parse), not the reader's.
std::string cell(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}
double reparse(double v) { return std::strtod(cell(v).c_str(), nullptr); }

std::vector<Row> makeRows(std::size_t n, std::mt19937& prng) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Row> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = {static_cast<double>(i) * 0.01, u(prng), u(prng)};
  return rows;
}

// `count` distinct row indices from `first` on, no two adjacent (two emptied lines side by
// side would be one empty stretch, one damaged row).
std::set<std::size_t> pickRows(std::size_t first, std::size_t n, std::size_t count,
                               std::mt19937& prng) {
  std::uniform_int_distribution<std::size_t> pick(first, n - 2);
  std::set<std::size_t> out;
  while (out.size() < count) {
    const std::size_t r = pick(prng);
    if (out.count(r) || out.count(r - 1) || out.count(r + 1)) continue;
    out.insert(r);
  }
  return out;
}

// A damaged version of a row "t<sep>a<sep>b" (or without t).
std::string damage(const std::vector<std::string>& cells, char sep, int kind, double prev_t) {
  std::vector<std::string> c = cells;
  switch (kind) {
    case 0: c[c.size() - 1] = "1.2x3"; break;          // not a number
    case 1: c.pop_back(); break;                        // a cell missing
    case 2: c.push_back("7.5"); break;                  // a cell too many
    case 3: return "";                                  // a line emptied
    default: c[0] = cell(prev_t - 0.5); break;          // a time going back
  }
  std::string out;
  for (std::size_t i = 0; i < c.size(); ++i) out += (i ? std::string(1, sep) : "") + c[i];
  return out;
}

struct Damaged {
  std::string text;
  std::set<std::size_t> lines;  // 1-based file lines damaged
  std::vector<std::size_t> kept;  // indices of the undamaged rows
};

// A delimited file: one names row, then the rows; rows are damaged from row `first_bad` on
// (past the sniffer's window, which must see the layout).
Damaged delimitedFile(const std::vector<Row>& rows, char sep, bool with_time, std::size_t bad,
                      std::mt19937& prng) {
  Damaged d;
  const std::set<std::size_t> damaged = pickRows(1100, rows.size(), bad, prng);
  std::uniform_int_distribution<int> kind(0, with_time ? 4 : 3);
  d.text = with_time ? std::string("time") + sep + "a" + sep + "b\n" : std::string("a") + sep + "b\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> cells;
    if (with_time) cells.push_back(cell(rows[i].t_s));
    cells.push_back(cell(rows[i].a));
    cells.push_back(cell(rows[i].b));
    if (damaged.count(i)) {
      d.text += damage(cells, sep, kind(prng), rows[i - 1].t_s) + "\n";
      d.lines.insert(i + 2);
    } else {
      std::string line;
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? std::string(1, sep) : "") + cells[k];
      d.text += line + "\n";
      d.kept.push_back(i);
    }
  }
  return d;
}

// The lines the warnings list, from "FILE:LINE:COLUMN: skipped a damaged row: ...".
std::vector<std::size_t> listedLines(const Session& s, const std::string& path) {
  std::vector<std::size_t> out;
  for (const std::string& w : s.warnings) {
    if (w.find("skipped a damaged row") == std::string::npos) continue;
    EXPECT_EQ(w.rfind(path + ":", 0), 0u) << w;
    out.push_back(std::stoul(w.substr(path.size() + 1)));
  }
  return out;
}

void expectKept(const Session& s, const std::vector<Row>& rows, const std::vector<std::size_t>& kept,
                bool times) {
  ASSERT_EQ(s.rows(), kept.size());
  const auto& a = values(s, "a");
  const auto& b = values(s, "b");
  ASSERT_EQ(a.size(), kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    ASSERT_EQ(a[k], reparse(rows[kept[k]].a)) << "row " << kept[k];
    ASSERT_EQ(b[k], reparse(rows[kept[k]].b)) << "row " << kept[k];
    if (times) {
      ASSERT_NEAR(s.time.at(k), rows[kept[k]].t_s, 1e-9) << "row " << kept[k];
    }
  }
}

TEST(SkipBadRows, OffByDefaultTheFirstDamagedRowRefusesTheFile) {
  std::mt19937 prng(42);
  const auto rows = makeRows(2000, prng);
  const Damaged d = delimitedFile(rows, '\t', true, 5, prng);
  TempFiles files;
  const std::string path = files.write(d.text);  // the .lvm name does not matter: sniffed
  ReadOptions options;
  options.format = SessionFormat::kNiText;
  auto r = readSession(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, *d.lines.begin());
  EXPECT_EQ(r.error().fixed_by, Option::kSkipBadRows);
}

TEST(SkipBadRows, AHeaderProblemIsNotOffered) {
  TempFiles files;
  const std::string path = files.write("LabVIEW Measurement\t\nSeparator\tNonsense\n");
  auto r = readSession(path, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().fixed_by, Option::kSkipBadRows);
}

TEST(SkipBadRows, DelimitedFilesLeaveOutExactlyTheDamagedRows) {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 6; ++trial) {
    const char sep = trial % 3 == 0 ? '\t' : (trial % 3 == 1 ? ',' : ';');
    const bool with_time = trial < 4;
    const std::size_t bad = trial == 1 ? 30 : 12;  // 30: more than are listed
    const auto rows = makeRows(3000, prng);
    const Damaged d = delimitedFile(rows, sep, with_time, bad, prng);
    TempFiles files;
    const std::string path = files.write(d.text);
    ReadOptions options;
    options.format = sep == ',' ? SessionFormat::kCsv : SessionFormat::kNiText;
    options.skip_bad_rows = true;
    options.threads = 1;
    if (!with_time) options.rate_hz = 100.0;
    auto r = readSession(path, options);
    ASSERT_TRUE(r.ok()) << "trial " << trial << ": " << r.error().toString();
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(r->skipped_rows, bad);
    const std::vector<std::size_t> want(d.lines.begin(), d.lines.end());
    const std::vector<std::size_t> listed = listedLines(*r, path);
    ASSERT_EQ(listed.size(), std::min(bad, kListedBadRows));
    EXPECT_TRUE(std::equal(listed.begin(), listed.end(), want.begin()));
    EXPECT_TRUE(testing::anyWarningContains(*r, std::to_string(bad) + " damaged rows left out"));
    expectKept(*r, rows, d.kept, with_time);
    // Explicit times are kept (the gaps show); a rate-only file says its times shift.
    EXPECT_EQ(r->time.isUniform(), !with_time);
    EXPECT_EQ(testing::anyWarningContains(*r, "early by one sample period"), !with_time);
  }
}

// Found by the fuzz harness: a repeated time (accepted while a uniform step of 0 could explain
// it) then a rising one was refused in a way that broke the time tracker, so every later row
// failed and the session came out with channels of 2 values and 0 times. The tracker now
// leaves a refused time as it was: here every later time is refused by the same rule (a step
// of 0 so far), and the file is refused whole, the session never inconsistent.
TEST(SkipBadRows, ARefusedTimeLeavesTheTrackerAsItWas) {
  TempFiles files;
  const std::string path = files.write(
      "time\ta\n0.000\t1\n0.000\t2\n0.010\t3\n0.015\t4\n0.020\t5\n");
  ReadOptions options;
  options.format = SessionFormat::kNiText;
  options.skip_bad_rows = true;
  auto r = readSession(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(testing::contains(r.error().message, "times that increase")) << r.error().message;
  // A time that goes back after a rising stretch is left out, and the rows after it kept.
  const std::string back = files.write(
      "time\ta\n0.000\t1\n0.010\t2\n0.005\t3\n0.020\t4\n0.030\t5\n");
  auto kept = readSession(back, options);
  ASSERT_TRUE(kept.ok()) << kept.error().toString();
  EXPECT_EQ(kept->skipped_rows, 1u);
  EXPECT_EQ(values(*kept, "a"), (std::vector<double>{1, 2, 4, 5}));
  ASSERT_EQ(kept->rows(), 4u);
  EXPECT_EQ(kept->time.at(2), 0.020);
}

TEST(SkipBadRows, EveryRowDamagedIsStillARefusal) {
  TempFiles files;
  const std::string path = files.write(testing::twoChannelFile({"\tx\t2", "\t1"}));
  ReadOptions options;
  options.skip_bad_rows = true;
  auto r = readSession(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(testing::contains(r.error().message, "all 2 were damaged")) << r.error().message;
  EXPECT_EQ(r.error().line, testing::kFirstDataLine);
}

TEST(SkipBadRows, CleanFileSaysNothing) {
  std::mt19937 prng(7);
  const auto rows = makeRows(1500, prng);
  const Damaged d = delimitedFile(rows, '\t', true, 0, prng);
  TempFiles files;
  const std::string path = files.write(d.text);
  ReadOptions options;
  options.format = SessionFormat::kNiText;
  options.skip_bad_rows = true;
  auto r = readSession(path, options);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->skipped_rows, 0u);
  EXPECT_FALSE(testing::anyWarningContains(*r, "damaged"));
  EXPECT_TRUE(r->time.isUniform());
}

// LVM with X_Columns No (the time from X0 and Delta_X) or One (an X_Value column per row).
TEST(SkipBadRows, LvmLeavesOutExactlyTheDamagedRows) {
  std::mt19937 prng(42);
  for (const bool x_one : {false, true}) {
    SCOPED_TRACE(x_one ? "X_Columns One" : "X_Columns No");
    const std::size_t n = 800, bad = 9;
    const auto rows = makeRows(n, prng);
    const std::set<std::size_t> damaged = pickRows(1, n, bad, prng);
    // Not a number, a cell missing, and with an X column a time going back (an empty line is
    // allowed between LVM rows, and a cell too many is the free-text Comment).
    const std::vector<int> kinds = x_one ? std::vector<int>{0, 1, 4} : std::vector<int>{0, 1};
    std::uniform_int_distribution<std::size_t> kind(0, kinds.size() - 1);
    std::string text = testing::fileHeader(x_one ? "One" : "No") +
                       testing::segmentHeader({"a", "b"}, std::to_string(n));
    std::vector<std::size_t> kept;
    std::vector<std::size_t> lines;
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::string> cells = {x_one ? cell(rows[i].t_s) : std::string(),
                                              cell(rows[i].a), cell(rows[i].b)};
      if (damaged.count(i)) {
        text += damage(cells, '\t', kinds[kind(prng)], i ? rows[i - 1].t_s : 0.0) + "\n";
        lines.push_back(testing::kFirstDataLine + i);
      } else {
        text += cells[0] + "\t" + cells[1] + "\t" + cells[2] + "\n";
        kept.push_back(i);
      }
    }
    TempFiles files;
    const std::string path = files.write(text);
    ReadOptions options;
    options.skip_bad_rows = true;
    auto r = readSession(path, options);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->skipped_rows, bad);
    EXPECT_EQ(listedLines(*r, path), lines);
    expectKept(*r, rows, kept, x_one);
    EXPECT_EQ(testing::anyWarningContains(*r, "early by one sample period"), !x_one);
    options.skip_bad_rows = false;
    auto refused = readSession(path, options);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().line, lines.front());
    EXPECT_EQ(refused.error().fixed_by, Option::kSkipBadRows);
  }
}

}  // namespace
}  // namespace geste::io
