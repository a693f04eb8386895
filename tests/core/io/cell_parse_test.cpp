#include "core/io/cell_parse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

const char* parsedEnd(const std::string& text, char decimal, double& v) {
  return parseNumberPrefix(text.data(), text.data() + text.size(), decimal, v);
}

TEST(CellParse, NumberPrefixAcceptsWhatSpreadsheetsWrite) {
  struct Case {
    std::string text;
    char decimal;
    double value;
    std::size_t length;
  };
  const Case cases[] = {{"2.4512031", '.', 2.4512031, 9},
                        {"+1.5", '.', 1.5, 4},
                        {"-0.25", '.', -0.25, 5},
                        {".5", '.', 0.5, 2},
                        {"-.5", '.', -0.5, 3},
                        {"5.", '.', 5.0, 2},
                        {"1E-3", '.', 1e-3, 4},
                        {"2,45", ',', 2.45, 4},
                        {"2,45;3", ',', 2.45, 4},
                        {"7\t8", '.', 7.0, 1},
                        {"4.9e-324", '.', 4.9e-324, 8},
                        {"1.5.3", '.', 1.5, 3}};
  for (const Case& c : cases) {
    double v = 0.0;
    const char* end = parsedEnd(c.text, c.decimal, v);
    ASSERT_NE(end, nullptr) << c.text;
    EXPECT_EQ(static_cast<std::size_t>(end - c.text.data()), c.length) << c.text;
    EXPECT_EQ(v, c.value) << c.text;
  }
  double negative_zero = 1.0;
  ASSERT_NE(parsedEnd("-0", '.', negative_zero), nullptr);
  EXPECT_TRUE(std::signbit(negative_zero));
}

TEST(CellParse, FastPathGivesFastFloatsBitsOnEveryShapeOfDecimal) {
  // The oracle is fast_float itself (correctly rounded), called directly.
  std::mt19937_64 prng(42);
  const char tails[] = {'\0', '\t', ';', ' ', 'x', 'e', '.', ','};
  int checked = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const char decimal = (prng() & 1) ? '.' : ',';
    std::string text;
    if (prng() % 4 == 0) text += '-';
    const int int_digits = static_cast<int>(prng() % 12);
    const int frac_digits = static_cast<int>(prng() % 24);
    for (int i = 0; i < int_digits; ++i) {
      text += static_cast<char>('0' + (i == 0 && prng() % 3 ? 0 : prng() % 10));
    }
    if (frac_digits > 0 || prng() % 8 == 0) text += decimal;
    for (int i = 0; i < frac_digits; ++i) text += static_cast<char>('0' + prng() % 10);
    const char tail = tails[prng() % std::size(tails)];
    std::string cell = text;
    if (tail != '\0') cell += tail;
    if (tail != '\0' && prng() % 2) cell += "123456789";  // more bytes after the cell
    double mine = 0.0, oracle = 0.0;
    const char* end = parseNumberPrefix(cell.data(), cell.data() + cell.size(), decimal, mine);
    const fast_float::parse_options options(fast_float::chars_format::general, decimal);
    const auto r =
        fast_float::from_chars_advanced(cell.data(), cell.data() + cell.size(), oracle, options);
    if (r.ec != std::errc() || !std::isfinite(oracle)) {
      EXPECT_EQ(end, nullptr) << cell;
      continue;
    }
    ASSERT_EQ(end, r.ptr) << cell;
    ASSERT_TRUE(testing::sameBits(mine, oracle)) << cell << ": " << mine << " vs " << oracle;
    ++checked;
  }
  EXPECT_GT(checked, 150000);
}

TEST(CellParse, NumberPrefixRefusesNonNumbersAndNonFinite) {
  for (const std::string bad : {"", "nan", "NaN", "inf", "-inf", "+-5", "-", "+", "e5", "abc",
                                "1e999", "-1e400", ".", "0x10"}) {
    double v = 0.0;
    const char* end = parsedEnd(bad, '.', v);
    // "0x10" reads "0" and leaves "x10": the caller sees the cell does not end there.
    if (bad == "0x10") {
      ASSERT_NE(end, nullptr);
      EXPECT_EQ(end - bad.data(), 1);
      continue;
    }
    EXPECT_EQ(end, nullptr) << bad;
  }
}

TEST(CellParse, DiagnosisNamesTheProblem) {
  EXPECT_EQ(diagnoseCell("", '.').found, "an empty cell");
  EXPECT_EQ(diagnoseCell("NaN", '.').expected, "a finite number");
  EXPECT_EQ(diagnoseCell("-Infinity", '.').expected, "a finite number");
  EXPECT_EQ(diagnoseCell("1e999", '.').expected,
            "a finite number (within \xC2\xB1"
            "1.8e308)");
  EXPECT_EQ(diagnoseCell("2,5", '.').expected, "a number with '.' as decimal separator");
  EXPECT_EQ(diagnoseCell("2.5", ',').expected, "a number with ',' as decimal separator");
  const CellProblem text = diagnoseCell("abc", '.');
  EXPECT_EQ(text.expected, "a number");
  EXPECT_EQ(text.found, "\"abc\"");
}

TEST(CellParse, NumberShapes) {
  auto shape = [](const std::string& s) { return numberShape(s.data(), s.data() + s.size(), '.'); };
  NumberShape a = shape("0.005000");
  EXPECT_EQ(a.fraction_digits, 6);
  EXPECT_EQ(a.significant_digits, 4);
  EXPECT_EQ(a.leading_exponent, -3);
  EXPECT_TRUE(a.trailing_zero);
  NumberShape b = shape("3599.995");
  EXPECT_EQ(b.significant_digits, 7);
  EXPECT_EQ(b.leading_exponent, 3);
  EXPECT_FALSE(b.trailing_zero);
  NumberShape c = shape("1.25E-3");
  EXPECT_EQ(c.exponent, -3);
  EXPECT_EQ(c.leading_exponent, -3);
  EXPECT_EQ(c.fraction_digits, 2);
  EXPECT_TRUE(shape("0").zero);
  EXPECT_FALSE(shape("0.0").trailing_zero);  // Python's repr of 0.0
  EXPECT_EQ(shape("-12.5").leading_exponent, 1);
}

TEST(CellParse, ResolutionOfFixedAndOfZeroDroppingWriters) {
  auto observeAll = [](PrintResolution& r, std::initializer_list<const char*> cells) {
    for (const char* c : cells) r.observe(numberShape(c, c + std::strlen(c), '.'));
  };
  auto q = [](const PrintResolution& r, const char* c) {
    return r.quantum(numberShape(c, c + std::strlen(c), '.'));
  };
  PrintResolution fixed;  // "%.6f"
  observeAll(fixed, {"0.000000", "0.005000", "0.010000"});
  EXPECT_TRUE(fixed.fixedDecimals());
  EXPECT_DOUBLE_EQ(q(fixed, "0.000000"), 1e-6);
  EXPECT_DOUBLE_EQ(q(fixed, "3599.995000"), 1e-6);
  PrintResolution excel;  // general format: 0, 0.005, 0.01, 0.015
  observeAll(excel, {"0", "0.005", "0.01", "0.015"});
  EXPECT_FALSE(excel.fixedDecimals());
  EXPECT_DOUBLE_EQ(q(excel, "0"), 1e-3);
  EXPECT_DOUBLE_EQ(q(excel, "0.01"), 1e-3);
  PrintResolution shortest;  // 17 significant digits
  observeAll(shortest, {"0.0", "0.0027341182935424216", "0.0093358771543254"});
  EXPECT_LT(q(shortest, "0.0"), 1e-18);
  EXPECT_LT(q(shortest, "0.01"), 1e-17);
}

TEST(CellParse, TimesFromEveryKindOfWriterAreJudgedRight) {
  testing::TempDir dir;
  // Excel's general format: uniform 200 Hz.
  std::string excel = "t,ax\n";
  // Python's repr of random steps: irregular, although "0.0" alone would allow ±0.1 s.
  std::string python = "t,ax\n";
  double t = 0.0;
  std::uint32_t state = 12345;
  for (int i = 0; i < 200; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.15g,%d\n", i / 200.0, i % 7);
    excel += buf;
    std::snprintf(buf, sizeof buf, "%.17g,%d\n", t, i % 7);
    python += i == 0 ? "0.0," + std::to_string(i % 7) + "\n" : std::string(buf);
    state = state * 1664525u + 1013904223u;
    t += 0.001 + 0.008 * (state >> 8) / 16777216.0;
  }
  auto e = readSession(dir.write("excel.csv", excel));
  ASSERT_TRUE(e.ok()) << e.error().toString();
  ASSERT_TRUE(e->time.rateHz().has_value());
  EXPECT_EQ(*e->time.rateHz(), 200.0);
  auto p = readSession(dir.write("python.csv", python));
  ASSERT_TRUE(p.ok()) << p.error().toString();
  EXPECT_FALSE(p->time.rateHz().has_value());
}

}  // namespace
}  // namespace geste::io
