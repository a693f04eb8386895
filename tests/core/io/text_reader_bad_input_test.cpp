// Bad input is refused with FILE:LINE:COLUMN: expected ..., found ... (column = the 1-based
// character where the offending cell starts). Never a crash, never a silent skip.

#include <gtest/gtest.h>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::contains;
using testing::niText;
using testing::position;

// Lines 1-7 of the hand-made NI files: five metadata lines, a blank line, the names row.
const std::string kHeader =
    "Task Name\tGeste simulator\nDate\t2026-12-13\nStart Time\t10:31:12.345\n"
    "Sample Rate (Hz)\t200\nChannels\t7\n\n"
    "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\tVcc (V)\n";
const std::string kRow0 =
    "0.000000\t2.4512031\t2.5103320\t3.1405519\t2.7430012\t1.6521987\t2.2629934\t5.0012001\n";
const std::string kRow1 =
    "0.005000\t2.4515198\t2.5108744\t3.1411811\t2.7435953\t1.6527105\t2.2634723\t5.0017692\n";
const std::string kRow2 =
    "0.010000\t2.4517455\t2.5109261\t3.1410308\t2.7437990\t1.6536298\t2.2647306\t5.0028178\n";

Error readError(const std::string& path, const ReadOptions& options = {}) {
  auto s = readSession(path, options);
  EXPECT_FALSE(s.ok()) << path << " was read: " << (s.ok() ? s->rows() : 0) << " rows";
  return s.ok() ? Error() : s.error();
}

TEST(TextReaderBadInput, EmptyFile) {
  testing::TempDir dir;
  const std::string path = dir.write("empty.txt", "");
  const Error e = readError(path);
  EXPECT_EQ(e.toString(), path + ":1:1: expected a header or rows of numbers, found an empty file");
  EXPECT_EQ(e.kind, ErrorKind::kInput);
}

TEST(TextReaderBadInput, OnlyBlankLines) {
  testing::TempDir dir;
  const std::string path = dir.write("blank.txt", "\n  \n\t\n");
  EXPECT_EQ(position(readError(path)), path + ":1:1");
}

TEST(TextReaderBadInput, BinaryBytes) {
  const Error e = readError(niText("bad_binary.txt"));
  EXPECT_EQ(e.toString(),
            niText("bad_binary.txt") + ":3:1: expected text, found binary data (byte 0x00)");
}

TEST(TextReaderBadInput, BinaryByteColumnCountsCharacters) {
  testing::TempDir dir;
  const std::string path = dir.write("b.txt",
                                     "T\xC3\xA2"
                                     "che\x01\n0\t1\n");
  EXPECT_EQ(position(readError(path)), path + ":1:6");
}

TEST(TextReaderBadInput, Utf16IsNamedNotMisread) {
  testing::TempDir dir;
  const std::string path = dir.write("u16.txt", std::string("\xFF\xFET\0i\0m\0e\0\n\0", 12));
  const Error e = readError(path);
  EXPECT_EQ(position(e), path + ":1:1");
  EXPECT_TRUE(contains(e.message, "UTF-16")) << e.toString();
}

TEST(TextReaderBadInput, TextWithoutNumbers) {
  const Error e = readError(niText("bad_no_numbers.txt"));
  EXPECT_EQ(position(e), niText("bad_no_numbers.txt") + ":3:1");
  EXPECT_TRUE(contains(e.message, "expected rows of numbers")) << e.toString();
}

TEST(TextReaderBadInput, HeaderWithoutData) {
  testing::TempDir dir;
  const std::string path = dir.write("h.txt", kHeader);
  EXPECT_EQ(position(readError(path)), path + ":8:1");
}

TEST(TextReaderBadInput, NonNumericCell) {
  const Error e = readError(niText("bad_text_cell.txt"));
  EXPECT_EQ(e.toString(),
            niText("bad_text_cell.txt") + ":9:20: expected a number, found \"2.5O08744\"");
}

TEST(TextReaderBadInput, RaggedRow) {
  const Error e = readError(niText("bad_ragged_row.txt"));
  EXPECT_EQ(e.toString(),
            niText("bad_ragged_row.txt") + ":10:59: expected 8 cells separated by tabs, found 6");
}

TEST(TextReaderBadInput, RowWithAnExtraCell) {
  testing::TempDir dir;
  const std::string path =
      dir.write("x.txt", kHeader + kRow0 + kRow1.substr(0, kRow1.size() - 1) + "\t9.9\n" + kRow2);
  const Error e = readError(path);
  EXPECT_EQ(position(e), path + ":9:80") << e.toString();
  EXPECT_TRUE(contains(e.message, "expected 8 cells")) << e.toString();
}

TEST(TextReaderBadInput, NanInfAndOverflow) {
  EXPECT_EQ(readError(niText("bad_nan.txt")).toString(),
            niText("bad_nan.txt") + ":9:40: expected a finite number, found \"NaN\"");
  EXPECT_EQ(readError(niText("bad_overflow.txt")).toString(),
            niText("bad_overflow.txt") +
                ":9:50: expected a finite number (within \xC2\xB1"
                "1.8e308), found \"1e999\"");
  testing::TempDir dir;
  for (const std::string cell : {"inf", "-Inf", "+infinity", "1.#INF", "-1e400"}) {
    std::string row = kRow1;
    row.replace(row.find("2.5108744"), 9, cell);
    const std::string path = dir.write("inf.txt", kHeader + kRow0 + row + kRow2);
    const Error e = readError(path);
    EXPECT_EQ(position(e), path + ":9:20") << cell;
    EXPECT_TRUE(contains(e.message, "expected a finite number")) << e.toString();
  }
}

TEST(TextReaderBadInput, EmptyCellAndWrongDecimalSeparator) {
  testing::TempDir dir;
  std::string row = kRow1;
  row.replace(row.find("2.5108744"), 9, "");
  const std::string a = dir.write("a.txt", kHeader + kRow0 + row + kRow2);
  EXPECT_EQ(readError(a).toString(), a + ":9:20: expected a number, found an empty cell");
  row = kRow1;
  row.replace(row.find("2.5108744"), 9, "2,5108744");
  const std::string b = dir.write("b.txt", kHeader + kRow0 + row + kRow2);
  EXPECT_EQ(readError(b).toString(),
            b + ":9:20: expected a number with '.' as decimal separator, found \"2,5108744\"");
}

TEST(TextReaderBadInput, TruncatedLastLineKeepsTheCompleteRowsWithAPositionedWarning) {
  // The brief allows either refusing or keeping the complete rows with a warning; a cut
  // recording is still worth its complete rows, so the reader keeps them and says where.
  auto fewer = readSession(niText("bad_truncated_last_line.txt"));
  ASSERT_TRUE(fewer.ok()) << fewer.error().toString();
  EXPECT_EQ(fewer->rows(), 3u);
  for (const Channel& c : fewer->channels) EXPECT_EQ(c.values.size(), 3u);  // never padded
  ASSERT_EQ(fewer->warnings.size(), 1u);
  EXPECT_EQ(fewer->warnings[0].rfind(niText("bad_truncated_last_line.txt") +
                                         ":11:50: expected 8 cells separated by tabs, found 5",
                                     0),
            0u)
      << fewer->warnings[0];

  auto cut = readSession(niText("bad_truncated_mid_number.txt"));
  ASSERT_TRUE(cut.ok()) << cut.error().toString();
  EXPECT_EQ(cut->rows(), 3u);
  ASSERT_EQ(cut->warnings.size(), 1u);
  EXPECT_EQ(cut->warnings[0].rfind(niText("bad_truncated_mid_number.txt") + ":11:70: expected a "
                                                                            "complete last number",
                                   0),
            0u)
      << cut->warnings[0];
}

TEST(TextReaderBadInput, LastLineWithoutNewlineButCompleteIsKept) {
  testing::TempDir dir;
  const std::string path =
      dir.write("ok.txt", kHeader + kRow0 + kRow1 + kRow2.substr(0, kRow2.size() - 1));
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->rows(), 3u);
  EXPECT_TRUE(s->warnings.empty());
}

TEST(TextReaderBadInput, CutNumberWithAnExponentAtTheEnd) {
  testing::TempDir dir;
  const std::string path = dir.write("e.txt", "t,a\n0,1.5e-3\n1,2.5e-3\n2,3.5e-");
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->rows(), 2u);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_EQ(s->warnings[0].rfind(path + ":4:3: expected a complete number", 0), 0u)
      << s->warnings[0];
}

TEST(TextReaderBadInput, ATenMegabyteLine) {
  testing::TempDir dir;
  const std::string path =
      dir.write("long.txt", kHeader + kRow0 + std::string(10'000'000, '7') + "\n" + kRow1);
  const Error e = readError(path);
  EXPECT_EQ(position(e), path + ":9:1048577") << e.toString();
  EXPECT_TRUE(contains(e.message, "at most 1 MiB")) << e.toString();
}

TEST(TextReaderBadInput, ATenMegabyteLineAfterTheSniffWindow) {
  std::string body = kHeader;
  for (int i = 0; i < 3000; ++i) body += std::to_string(i) + "\t1\n";
  body += std::string(10'000'000, '7') + "\n";
  testing::TempDir dir;
  const std::string path = dir.write("late.txt", body);
  const Error e = readError(path);
  EXPECT_EQ(position(e), path + ":3008:1048577") << e.toString();
}

TEST(TextReaderBadInput, BlankLineInsideTheDataIsNotSkipped) {
  testing::TempDir dir;
  const std::string path = dir.write("gap.txt", kHeader + kRow0 + "\n" + kRow1 + kRow2);
  const Error e = readError(path);
  EXPECT_EQ(e.toString(), path +
                              ":9:1: expected a row of 8 numbers (or the end of the file), "
                              "found an empty line (the data goes on at line 10)");
  // Blank lines (and delimiter-only lines) at the end are fine.
  const std::string tail = dir.write("tail.txt", kHeader + kRow0 + kRow1 + "\n\t\t\n\n");
  auto s = readSession(tail);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->rows(), 2u);
}

TEST(TextReaderBadInput, FirstDataRowDamagedIsReportedNotTakenForHeader) {
  testing::TempDir dir;
  std::string row = kRow0;
  row.replace(row.find("2.5103320"), 9, "2.51x3320");
  const std::string path = dir.write("first.txt", kHeader + row + kRow1 + kRow2);
  EXPECT_EQ(readError(path).toString(), path + ":8:20: expected a number, found \"2.51x3320\"");
  // ... and a first row with missing cells too.
  const std::string short_row =
      dir.write("short.txt", kHeader + "0.000000\t2.4512031\n" + kRow1 + kRow2);
  EXPECT_EQ(position(readError(short_row)), short_row + ":8:19");
}

TEST(TextReaderBadInput, NamedTimeColumnGoingBackwards) {
  testing::TempDir dir;
  std::string row = kRow2;
  row.replace(0, 8, "0.004000");
  const std::string path = dir.write("back.txt", kHeader + kRow0 + kRow1 + row);
  const Error e = readError(path);
  EXPECT_EQ(position(e), path + ":10:1") << e.toString();
  EXPECT_TRUE(contains(e.message, "expected a time after the previous row's (0.005 s)"))
      << e.toString();
}

TEST(TextReaderBadInput, DateTimeColumnWithANumberInIt) {
  testing::TempDir dir;
  const std::string path = dir.write(
      "dt.csv", "when,ax\n2026-12-13 10:31:12.000,1\n2026-12-13 10:31:12.010,2\n12.02,3\n");
  const Error e = readError(path);
  EXPECT_EQ(e.toString(), path + ":4:1: expected a date-time like the rows above, found \"12.02\"");
}

TEST(TextReaderBadInput, OnlyATimeColumnHasNoChannel) {
  // Found by the fuzzer: a session with a time base and no channel reached the callers.
  testing::TempDir dir;
  const std::string path = dir.write("t.txt", "Time (s)\n0.0\n0.1\n0.2\n");
  EXPECT_EQ(readError(path).toString(),
            path +
                ":2:1: expected at least one data column besides the time column, found only "
                "1 column of times");
}

TEST(TextReaderBadInput, MissingFileIsAnIoError) {
  const Error e = readError("/nonexistent/geste/session.txt");
  EXPECT_EQ(e.kind, ErrorKind::kIo);
  EXPECT_EQ(e.file, "/nonexistent/geste/session.txt");
}

}  // namespace
}  // namespace geste::io
