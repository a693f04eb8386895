// readLvm on bad input: every case is refused with FILE:LINE:COLUMN, expected ..., found ...
// at the exact place (column = 1-based character of the cell), never a crash or a silent skip.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "core/io/lvm_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::dataPath;
using testing::fileHeader;
using testing::kFirstDataLine;
using testing::segmentHeader;
using testing::TempFiles;
using testing::twoChannelFile;

struct Refusal {
  std::size_t line;
  std::size_t column;
  std::string message_part;
};

void expectRefused(const std::string& bytes, const Refusal& want) {
  TempFiles files;
  const std::string path = files.write(bytes);
  auto r = readLvm(path, {});
  ASSERT_FALSE(r.ok()) << "accepted";
  const Error& e = r.error();
  EXPECT_EQ(e.kind, ErrorKind::kInput);
  EXPECT_EQ(e.file, path);
  EXPECT_EQ(e.line, want.line) << e.toString();
  EXPECT_EQ(e.column, want.column) << e.toString();
  EXPECT_NE(e.message.find(want.message_part), std::string::npos) << e.toString();
  EXPECT_EQ(e.message.rfind("expected ", 0), 0u) << e.toString();
  EXPECT_NE(e.message.find(", found "), std::string::npos) << e.toString();
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(LvmBadInput, EmptyFile) { expectRefused("", {1, 1, "found an empty file"}); }

TEST(LvmBadInput, MissingFileIsAnIoError) {
  auto r = readLvm("/nonexistent/geste/none.lvm", {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kIo);
  EXPECT_EQ(r.error().file, "/nonexistent/geste/none.lvm");
}

TEST(LvmBadInput, NotAnLvmFile) {
  expectRefused("time,ax,ay\n0,1,2\n", {1, 1, "found \"time,ax,ay\""});
}

TEST(LvmBadInput, BinaryFile) {
  expectRefused(std::string("\x89PNG\r\n\x1A\n\0\0\0\rIHDR", 16), {1, 1, "LabVIEW Measurement"});
}

TEST(LvmBadInput, BinaryByteInAData) {
  expectRefused(twoChannelFile({"\t1\t2", std::string("\t3.5\0\x01\t4", 8), "\t5\t6"}),
                {kFirstDataLine + 1, 5, "binary byte \\x00"});
}

TEST(LvmBadInput, TextWithoutNumbers) {
  expectRefused(twoChannelFile({"\thello\tworld", "\t3\t4", "\t5\t6"}),
                {kFirstDataLine, 2, "expected a number, found \"hello\""});
}

TEST(LvmBadInput, HeaderWithoutData) {
  expectRefused(fileHeader() + segmentHeader({"a", "b"}), {kFirstDataLine, 1, "data rows"});
}

TEST(LvmBadInput, RaggedRowTooShort) {
  expectRefused(twoChannelFile({"\t1\t2", "\t3", "\t5\t6"}), {kFirstDataLine + 1, 3, "3 cells"});
}

TEST(LvmBadInput, RaggedRowTooLongWithoutACommentColumn) {
  std::string text = fileHeader() + segmentHeader({"a", "b"});
  text.replace(text.find("\tComment"), 8, "");
  text += "\t1\t2\n\t3\t4\t9\n\t5\t6\n";
  expectRefused(text, {kFirstDataLine + 1, 6, "found \"9\""});
}

TEST(LvmBadInput, CellsAfterTheCommentAreRagged) {
  expectRefused(twoChannelFile({"\t1\t2", "\t3\t4\tnote\t7", "\t5\t6"}),
                {kFirstDataLine + 1, 11, "found \"7\""});
}

TEST(LvmBadInput, NonNumericCell) {
  expectRefused(twoChannelFile({"\t1\t2", "\t3\t4.5V", "\t5\t6"}),
                {kFirstDataLine + 1, 4, "found \"4.5V\""});
}

TEST(LvmBadInput, NaN) {
  expectRefused(twoChannelFile({"\t1\t2", "\tNaN\t4", "\t5\t6"}),
                {kFirstDataLine + 1, 2, "found \"NaN\""});
}

TEST(LvmBadInput, Infinity) {
  expectRefused(twoChannelFile({"\t1\t2", "\t3\t-Inf", "\t5\t6"}),
                {kFirstDataLine + 1, 4, "found \"-Inf\""});
}

TEST(LvmBadInput, Overflow) {
  expectRefused(twoChannelFile({"\t1\t2", "\t3\t4", "\t1e999\t6"}),
                {kFirstDataLine + 2, 2, "expected a finite number, found \"1e999\""});
}

TEST(LvmBadInput, WrongDecimalSeparatorSaysWhichOneTheFileDeclares) {
  std::string text = fileHeader("No", ",") + segmentHeader({"a", "b"}, "3", "0", "0,5") +
                     "\t1,5\t2\n\t3.5\t4\n\t5\t6\n";
  expectRefused(text,
                {kFirstDataLine + 1, 2, "',' as decimal separator (Decimal_Separator, line 5)"});
}

TEST(LvmBadInput, TruncatedLastLine) {
  // The reference file cut after 700 bytes: "\t0,394070\t1" (of "1,221011"), no line ending.
  const std::string cut = fileBytes(dataPath("ladisk_short.lvm")).substr(0, 700);
  expectRefused(cut, {31, 11, "truncated"});
  const std::string kept = fileBytes(dataPath("bad_truncated.lvm"));
  EXPECT_EQ(kept, cut);
}

TEST(LvmBadInput, TruncatedHeader) {
  expectRefused(fileHeader().substr(0, 100), {7, 1, "***End_of_Header*** closing the file header"});
}

TEST(LvmBadInput, TenMegabyteLine) {
  std::string text = twoChannelFile({"\t1\t2"});
  text += "\t" + std::string(10 << 20, '7') + "\t1\n";
  expectRefused(text, {kFirstDataLine + 1, (1u << 20) + 1, "a line of at most 1 MiB"});
}

TEST(LvmBadInput, SegmentHeaderWithoutChannels) {
  std::string text = fileHeader() + segmentHeader({"a", "b"}) + "\t1\t2\n";
  text.replace(text.find("Channels\t2\n"), 11, "Notes\tno count\n");
  expectRefused(text, {18, 1, "a Channels line in the segment header that starts at line 13"});
}

TEST(LvmBadInput, ChannelCounts) {
  std::string text = fileHeader() + segmentHeader({"a", "b"}) + "\t1\t2\n";
  text.replace(text.find("Channels\t2"), 10, "Channels\t0");
  expectRefused(text, {13, 10, "a channel count from 1 to 65536"});
  text.replace(text.find("Channels\t0"), 10, "Channels\t9999999999");
  expectRefused(text, {13, 10, "found \"9999999999\""});
}

TEST(LvmBadInput, FileHeaderValues) {
  std::string text = twoChannelFile({"\t1\t2"});
  std::string bad = text;
  bad.replace(bad.find("X_Columns\tNo"), 12, "X_Columns\tTwo");
  expectRefused(bad, {7, 11, "X_Columns No, One or Multi"});
  bad = text;
  bad.replace(bad.find("Decimal_Separator\t."), 19, "Decimal_Separator\t;");
  expectRefused(bad, {5, 19, "Decimal_Separator '.' or ','"});
  bad = text;
  bad.replace(bad.find("Separator\tTab"), 13, "Separator\tPipe");
  expectRefused(bad, {4, 11, "Separator Tab or Comma"});
}

TEST(LvmBadInput, DecimalCommaInACommaSeparatedFile) {
  std::string text = fileBytes(dataPath("comma_separated.lvm"));
  text.replace(text.find("Decimal_Separator,."), 19, "Decimal_Separator,,");
  expectRefused(text, {5, 19, "other than the field separator"});
}

TEST(LvmBadInput, SegmentHeaderNumbers) {
  std::string text = fileHeader() + segmentHeader({"a", "b"}, "three", "0", "0.01") + "\t1\t2\n";
  expectRefused(text, {14, 9, "a sample count (a whole number), found \"three\""});
  text = fileHeader() + segmentHeader({"a", "b"}, "1", "0", "fast") + "\t1\t2\n";
  expectRefused(text, {17, 9, "expected a number, found \"fast\""});
  text = fileHeader() + segmentHeader({"a", "b"}, "1", "0", "-0.01") + "\t1\t2\n";
  expectRefused(text, {17, 9, "a positive Delta_X for 'a'"});
}

TEST(LvmBadInput, TimeGoingBackInAnXColumn) {
  std::string text =
      fileHeader("One") + segmentHeader({"a", "b"}) + "0.00\t1\t2\n0.02\t3\t4\n0.01\t5\t6\n";
  expectRefused(text, {kFirstDataLine + 2, 1, "a time after the previous row's 0.02"});
}

TEST(LvmBadInput, EveryChannelEmpty) {
  // Rows of separators only are blank lines: no data row at all.
  expectRefused(twoChannelFile({"\t\t", "\t\t", "\t\t"}), {kFirstDataLine + 3, 1, "data rows"});
  // X values but no channel value anywhere.
  expectRefused(fileHeader("One") + segmentHeader({"a", "b"}) + "0.00\t\t\n0.01\t\t\n",
                {13, 1, "at least one channel with values"});
}

TEST(LvmBadInput, DataBeforeAnySegmentHeader) {
  expectRefused(fileHeader() + "\t1\t2\n", {13, 1, "a segment header"});
}

TEST(LvmBadInput, UnclosedSpecialBlock) {
  expectRefused(fileHeader() + "***Start_Special***\nPacket_Notes\n",
                {15, 1, "***End_Special*** closing the special block of line 13"});
}

// Random damage to real files: whatever the bytes, the reader returns (no crash, no hang) and
// a refusal always names the file and a line. The fuzzer does this at scale; this loop keeps
// a fixed sample in every test run.
TEST(LvmBadInput, RandomlyDamagedFilesAreReadOrRefusedWithAPosition) {
  std::mt19937 prng(42);
  const std::vector<std::string> sources = {fileBytes(dataPath("ladisk_short.lvm")),
                                            fileBytes(dataPath("ladisk_multi_time_column.lvm")),
                                            fileBytes(dataPath("ladisk_with_empty_fields.lvm")),
                                            fileBytes(dataPath("multi_segment_restart.lvm"))};
  static const char kAlphabet[] =
      "\t\n\r,.-+eE0123456789 X_*\x00\xE9"
      "ChannelsSamplesDelta_X***End_of_Header***";
  const std::string alphabet(kAlphabet, sizeof kAlphabet - 1);
  TempFiles files;
  int accepted = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string bytes = sources[trial % sources.size()];
    const int edits = 1 + static_cast<int>(prng() % 4);
    for (int e = 0; e < edits && !bytes.empty(); ++e) {
      const std::size_t at = prng() % bytes.size();
      switch (prng() % 4) {
        case 0:
          bytes[at] = alphabet[prng() % alphabet.size()];
          break;
        case 1:
          bytes.erase(at, 1 + prng() % 8);
          break;
        case 2:
          bytes.insert(at, 1, alphabet[prng() % alphabet.size()]);
          break;
        default:
          bytes.resize(at);
          break;
      }
    }
    const std::string path = files.write(bytes);
    auto r = readLvm(path, {});
    if (r.ok()) {
      ++accepted;
      for (const auto& ch : r->channels) ASSERT_EQ(ch.values.size(), r->rows());
      ASSERT_GT(r->rows(), 0u);
    } else {
      ASSERT_EQ(r.error().file, path);
      ASSERT_GE(r.error().line, 1u) << r.error().toString();
      ASSERT_FALSE(r.error().message.empty());
    }
  }
  EXPECT_GT(accepted, 0);  // some damage (to a comment, a name) leaves a readable file
}

}  // namespace
}  // namespace geste::io
