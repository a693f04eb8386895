// readLvm on the four real LabVIEW files (values from tests/data/lvm's README and from the
// independent Python parse in lvm_golden.py) and on hand-made files, one per rule of the
// format: X_Columns No/One/Multi, segments, empty channels, Samples counts, names, --columns,
// --rate, progress and cancel.

#include "core/io/lvm_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/io/lvm_parser.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::dataPath;
using testing::fileHeader;
using testing::segmentHeader;
using testing::TempFiles;

struct Golden {
  const char* file;
  std::size_t rows;
  std::size_t channels;
  double rate_hz;
  std::vector<double> first, last, sum;
};
const std::vector<Golden> kGolden = {
#include "lvm_golden.inc"
};

Session readOk(const std::string& path, const ReadOptions& options = {}) {
  auto r = readLvm(path, options);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().toString());
  return r.ok() ? std::move(*r) : Session{};
}

bool anyWarning(const Session& s, const std::vector<std::string>& parts) {
  return std::any_of(s.warnings.begin(), s.warnings.end(), [&](const std::string& w) {
    return std::all_of(parts.begin(), parts.end(),
                       [&](const std::string& p) { return w.find(p) != std::string::npos; });
  });
}

std::string metadata(const Session& s, const std::string& key) {
  for (const auto& [k, v] : s.metadata) {
    if (k == key) return v;
  }
  return "<absent>";
}

TEST(LvmReference, EveryFileMatchesTheIndependentPythonParse) {
  for (const Golden& g : kGolden) {
    SCOPED_TRACE(g.file);
    const Session s = readOk(dataPath(g.file));
    ASSERT_EQ(s.rows(), g.rows);
    ASSERT_EQ(s.channels.size(), g.channels);
    ASSERT_TRUE(s.time.rateHz().has_value());
    EXPECT_NEAR(*s.time.rateHz(), g.rate_hz, 1e-9 * g.rate_hz);
    for (std::size_t c = 0; c < g.channels; ++c) {
      const auto& v = s.channels[c].values;
      ASSERT_EQ(v.size(), g.rows);
      EXPECT_EQ(v.front(), g.first[c]);
      EXPECT_EQ(v.back(), g.last[c]);
      double sum = 0.0;
      for (double x : v) sum += x;
      EXPECT_NEAR(sum, g.sum[c], 1e-9 * std::abs(g.sum[c]) + 1e-12);
    }
    EXPECT_EQ(s.format, "lvm");
    EXPECT_TRUE(s.time_column);
  }
}

// The one entry point the CLI and the GUI use sends LVM files here: by extension, and by the
// signature when LabVIEW saved the file as .txt.
TEST(LvmReference, ReadSessionDispatchesToTheLvmReader) {
  for (const Golden& g : kGolden) {
    SCOPED_TRACE(g.file);
    auto r = readSession(dataPath(g.file));
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->format, "lvm");
    EXPECT_EQ(r->rows(), g.rows);
    EXPECT_EQ(r->channels.size(), g.channels);
  }
  std::ifstream in(dataPath("ladisk_short.lvm"), std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto txt = std::filesystem::temp_directory_path() /
                   ("geste_lvm_as_txt_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(txt, std::ios::binary) << bytes;
  auto r = readSession(txt.string());
  std::filesystem::remove(txt);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_EQ(r->format, "lvm");
  EXPECT_EQ(r->channels[0].values[0], 0.914018);
}

TEST(LvmReference, ShortFileHasDecimalCommasAndTwoNamedChannels) {
  const Session s = readOk(dataPath("ladisk_short.lvm"));
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.channels[0].values[0], 0.914018);
  EXPECT_EQ(s.channels[1].values[0], 1.204792);
  EXPECT_EQ(s.channels[0].name, "Excitation (Trigger)");  // not recognised: kept as written
  EXPECT_EQ(s.channels[0].unit, "Newtons");
  EXPECT_EQ(s.channels[1].unit, "m/s^2");
  ASSERT_TRUE(s.time.isUniform());
  EXPECT_EQ(*s.time.rateHz(), 25600.0);  // 1 / 3,906250E-5, exactly
  EXPECT_EQ(s.time.startS(), 0.0);
  EXPECT_EQ(s.rows(), 10u);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(metadata(s, "Operator"), "JS");
  EXPECT_EQ(metadata(s, "Decimal_Separator"), ",");
  EXPECT_EQ(metadata(s, "Writer_Version"), "2");
}

TEST(LvmReference, LongFileKeepsEveryRowAndWarnsAboutTheSampleCount) {
  const Session s = readOk(dataPath("ladisk_long_single_header_multi_ch.lvm"));
  ASSERT_EQ(s.channels.size(), 3u);
  // The reference README says 16382; the file has 16384 data rows (2 x 8192, two writes
  // under one header): counted by lvm_golden.py and by `awk -F'\t' 'NR>22'`.
  EXPECT_EQ(s.rows(), 16384u);
  EXPECT_TRUE(anyWarning(s, {"8192", "16384", "kept"}));
  // E notation: line 2498 is the data row 2498 - 23 = 2475, "-5.458060E-6" in m_2.
  EXPECT_EQ(s.channels[2].values[2475], -5.458060e-6);
  EXPECT_EQ(s.channels[1].values[8667 - 23], -1.173231e-5);
  // No Decimal_Separator: the data use '.', the header's "09:18:09,71763" is only text.
  EXPECT_EQ(metadata(s, "Time"), "09:18:09,71763");
  EXPECT_EQ(metadata(s, "Decimal_Separator"), "<absent>");
  EXPECT_EQ(s.channels[0].unit, "g");
}

TEST(LvmReference, MultiTimeColumnFirstRow) {
  const Session s = readOk(dataPath("ladisk_multi_time_column.lvm"));
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.time.at(0), 0.0);
  EXPECT_EQ(s.channels[0].values[0], -0.035229);
  EXPECT_EQ(s.channels[1].values[0], 0.532608);
  EXPECT_EQ(s.channels[0].name, "Voltage");
  EXPECT_EQ(s.channels[1].name, "Acceleration");
  EXPECT_EQ(s.channels[1].unit, "g");
  // Both X columns are equal, so they are used once, without a warning about them.
  EXPECT_FALSE(anyWarning(s, {"X values"}));
  EXPECT_TRUE(anyWarning(s, {"51200", "3 rows"}));
  EXPECT_EQ(*s.time.rateHz(), 51200.0);
  EXPECT_NEAR(s.time.at(2), 3.906250e-5, 1e-15);
}

TEST(LvmReference, EmptyFieldsDropFourChannelsAndKeepTheNotes) {
  const Session s = readOk(dataPath("ladisk_with_empty_fields.lvm"));
  ASSERT_EQ(s.channels.size(), 3u);
  // The file's channel 7 ("Dev0/Ai0 1", lvm_read's data[0, 7]) is the third kept one.
  EXPECT_EQ(s.channels[2].source_name, "Dev0/Ai0 1");
  EXPECT_EQ(s.channels[2].values[0], -0.011923);
  EXPECT_EQ(s.channels[0].name, "Dev0/Ai0");
  EXPECT_TRUE(anyWarning(
      s, {"4 empty channels", "'Untitled'", "'Untitled 1'", "'Untitled 2'", "'Untitled 3'"}));
  EXPECT_EQ(metadata(s, "Notes"), "X values guaranteed valid only for Dev0/Ai0");
  EXPECT_EQ(*s.time.rateHz(), 1000.0);
  EXPECT_TRUE(anyWarning(s, {"Samples says 100", "7 rows"}));
}

TEST(LvmReader, XColumnsOneWithDecimalCommasUsesTheExactDeltaX) {
  const Session s = readOk(dataPath("x_one_decimal_comma.lvm"));
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.channels[0].name, "hx");  // "Hx (V)" is recognised
  EXPECT_EQ(s.channels[0].source_name, "Hx (V)");
  EXPECT_EQ(s.channels[1].values, (std::vector<double>{-0.25, -0.26, -0.27, -0.28, -0.29}));
  ASSERT_TRUE(s.time.isUniform());
  EXPECT_EQ(*s.time.rateHz(), 500.0);  // 1 / 0,002 from Delta_X, not a fit of rounded X
  EXPECT_EQ(s.time.startS(), 1.0);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();  // the Comment cells are no error
}

TEST(LvmReader, IrregularXColumnGivesExplicitTimes) {
  const Session s = readOk(dataPath("x_one_irregular.lvm"));
  EXPECT_FALSE(s.time.isUniform());
  EXPECT_EQ(s.time.explicitTimesS(), (std::vector<double>{0.0, 0.1, 0.25, 0.3, 0.42}));
  EXPECT_TRUE(s.time_column);
  EXPECT_EQ(s.channels[0].name, "vcc");
}

TEST(LvmReader, MultiSegmentRestartIsShiftedToKeepTimeIncreasing) {
  const Session s = readOk(dataPath("multi_segment_restart.lvm"));  // CRLF line endings
  ASSERT_EQ(s.rows(), 8u);
  EXPECT_EQ(s.channels[0].values, (std::vector<double>{1.0, 1.1, 1.2, 1.3, 2.0, 2.1, 2.2, 2.3}));
  ASSERT_TRUE(s.time.isUniform());
  EXPECT_DOUBLE_EQ(*s.time.rateHz(), 100.0);
  EXPECT_NEAR(s.time.at(4), 0.04, 1e-12);
  EXPECT_TRUE(anyWarning(s, {"segment 2", "line 29", "shifted by +0.04"}));
}

std::string twoSegments(const std::string& second_x0, const std::string& second_channels = "") {
  std::string text = fileHeader() + segmentHeader({"a", "b"}, "2");
  text += "\t1.0\t2.0\n\t1.1\t2.1\n\t\n";
  if (second_channels.empty()) {
    text += segmentHeader({"a", "b"}, "2", second_x0);
  } else {
    text += segmentHeader({"a", "b", "c"}, "2", second_x0);
  }
  text += "\t1.2\t2.2\n\t1.3\t2.3\n";
  return text;
}

TEST(LvmReader, SegmentThatContinuesItsX0StaysUniformWithoutWarning) {
  TempFiles files;
  const Session s = readOk(files.write(twoSegments("2.0000000000000000E-2")));
  ASSERT_EQ(s.rows(), 4u);
  ASSERT_TRUE(s.time.isUniform());
  EXPECT_NEAR(s.time.at(3), 0.03, 1e-12);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(LvmReader, SegmentAfterAPauseKeepsItsX0AsExplicitTimes) {
  TempFiles files;
  const Session s = readOk(files.write(twoSegments("1.0000000000000000E+0")));
  ASSERT_FALSE(s.time.isUniform());
  EXPECT_EQ(s.time.explicitTimesS(), (std::vector<double>{0.0, 0.01, 1.0, 1.01}));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

TEST(LvmReader, SegmentWithAnotherChannelCountIsAnError) {
  TempFiles files;
  const std::string path = files.write(twoSegments("0", "three"));
  auto r = readLvm(path, {});
  ASSERT_FALSE(r.ok());
  // Segment 1: lines 13-19, two rows, a blank line: segment 2's Channels is line 23.
  EXPECT_EQ(r.error().line, 23u);
  EXPECT_EQ(r.error().column, 10u);
  EXPECT_NE(r.error().message.find("2 channels, as in the first segment (line 13)"),
            std::string::npos)
      << r.error().message;
}

std::string multiFile(const std::string& rows) {
  return fileHeader("Multi") +
         "Channels\t2\t\t\t\nSamples\t2\t\t2\t\nY_Unit_Label\tV\t\tg\t\n"
         "X0\t0.0\t\t0.0\t\nDelta_X\t0.5\t\t0.5\t\n***End_of_Header***\t\n"
         "X_Value\tu\tX_Value\tw\tComment\n" +
         rows;
}

TEST(LvmReader, MultiXColumnsThatDifferUseTheFirstAndNameTheOther) {
  TempFiles files;
  const Session s = readOk(files.write(multiFile("0.0\t1\t0.0\t10\n0.5\t2\t0.7\t20\n")));
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(s.channels[1].values, (std::vector<double>{10, 20}));
  EXPECT_TRUE(anyWarning(s, {"X values of 'w'", "'u'"}));
  EXPECT_EQ(*s.time.rateHz(), 2.0);
}

TEST(LvmReader, PartlyEmptyChannelIsAnErrorAtItsFirstEmptyCell) {
  TempFiles files;
  const std::string path = files.write(testing::twoChannelFile({"\t1\t2", "\t3\t", "\t5\t6"}));
  auto r = readLvm(path, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, testing::kFirstDataLine + 1);
  EXPECT_EQ(r.error().column, 4u);
  EXPECT_NE(r.error().message.find("found an empty cell"), std::string::npos);
}

TEST(LvmReader, ChannelEmptyFirstThenFilledIsAnErrorAtTheFirstEmptyCell) {
  TempFiles files;
  const std::string path = files.write(testing::twoChannelFile({"\t1\t", "\t3\t", "\t5\t6"}));
  auto r = readLvm(path, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, testing::kFirstDataLine);
  EXPECT_EQ(r.error().column, 4u);
  EXPECT_NE(r.error().message.find("line 22"), std::string::npos) << r.error().message;
}

TEST(LvmReader, SamplesThatDisagreeKeepTheDataAndSayBothNumbers) {
  TempFiles files;
  std::string text = fileHeader() + segmentHeader({"a", "b"}, "5") + "\t1\t2\n\t3\t4\n\t5\t6\n";
  const Session s = readOk(files.write(text));
  EXPECT_EQ(s.rows(), 3u);
  EXPECT_TRUE(anyWarning(s, {"Samples says 5", "3 rows follow", "'a', 'b'"}));
}

TEST(LvmReader, MissingDecimalSeparatorKeyWithCommaDataIsDetected) {
  TempFiles files;
  std::string text = fileHeader("No", "") + segmentHeader({"a", "b"}, "2", "0", "0,5") +
                     "\t1,5\t-2,25\n\t3,5\t4\n";
  const Session s = readOk(files.write(text));
  EXPECT_EQ(s.channels[0].values, (std::vector<double>{1.5, 3.5}));
  EXPECT_EQ(s.channels[1].values, (std::vector<double>{-2.25, 4.0}));
  EXPECT_EQ(*s.time.rateHz(), 2.0);
  EXPECT_TRUE(anyWarning(s, {"decimal comma", "line 17"}));
}

TEST(LvmReader, SevenUnrecognisedChannelsTakeTheMedallionOrder) {
  const Session s = readOk(dataPath("daqmx_seven_channels.lvm"));
  EXPECT_EQ(s.channelNames(),
            (std::vector<std::string>{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  EXPECT_EQ(s.channels[6].source_name, "Dev1/ai6");
  EXPECT_TRUE(anyWarning(s, {"medallion order"}));
  EXPECT_EQ(*s.time.rateHz(), 200.0);
}

TEST(LvmReader, CommaSeparatedFile) {
  const Session s = readOk(dataPath("comma_separated.lvm"));
  EXPECT_EQ(s.channelNames(), (std::vector<std::string>{"ax", "ay"}));
  EXPECT_EQ(s.channels[1].values, (std::vector<double>{0.2, 0.4, 0.6}));
  EXPECT_DOUBLE_EQ(*s.time.rateHz(), 500000.0);
}

TEST(LvmReader, Windows1252NamesArriveAsUtf8) {
  TempFiles files;
  std::string text =
      fileHeader() + segmentHeader({"Acc\xE9l\xE9ration", "b"}) + "\t1\t2\n\t3\t4\n\t5\t6\n";
  const Session s = readOk(files.write(text));
  EXPECT_EQ(s.channels[0].name, "Acc\xC3\xA9l\xC3\xA9ration");
}

TEST(LvmReader, SpecialBlocksAreSkippedWithAWarning) {
  TempFiles files;
  std::string text = fileHeader() +
                     "***Start_Special***\nPacket_Notes\nsome\tnotes\n"
                     "***End_Special***\n" +
                     segmentHeader({"a", "b"}) + "\t1\t2\n\t3\t4\n\t5\t6\n";
  const Session s = readOk(files.write(text));
  EXPECT_EQ(s.rows(), 3u);
  EXPECT_TRUE(anyWarning(s, {"line 13", "special block", "Packet_Notes"}));
}

TEST(LvmReader, XValuesInAnXColumnsNoFileAreIgnoredWithAWarning) {
  TempFiles files;
  const Session s =
      readOk(files.write(testing::twoChannelFile({"7\t1\t2", "8\t3\t4", "9\t5\t6"})));
  EXPECT_EQ(s.time.at(1), 0.01);
  EXPECT_TRUE(anyWarning(s, {"line 20", "X_Columns is No", "ignored"}));
}

TEST(LvmReader, ColumnsOptionRenamesAndDrops) {
  ReadOptions options;
  options.columns = *parseColumnSpec("-,ax,-");
  const Session s = readOk(dataPath("ladisk_short.lvm"), options);
  ASSERT_EQ(s.channelNames(), (std::vector<std::string>{"ax"}));
  EXPECT_EQ(s.channels[0].values[0], 0.914018);
  EXPECT_EQ(*s.time.rateHz(), 25600.0);  // the time still comes from X0 and Delta_X
}

TEST(LvmReader, ColumnsOptionCanMakeAValueColumnTheTime) {
  ReadOptions options;
  options.columns = *parseColumnSpec("-,time,vcc");
  TempFiles files;
  const Session s =
      readOk(files.write(testing::twoChannelFile({"\t0.0\t5", "\t0.5\t6", "\t1.5\t7"})), options);
  EXPECT_EQ(s.channelNames(), (std::vector<std::string>{"vcc"}));
  EXPECT_EQ(s.time.explicitTimesS(), (std::vector<double>{0.0, 0.5, 1.5}));
}

TEST(LvmReader, ColumnsOptionWithTheWrongCountIsAnError) {
  ReadOptions options;
  options.columns = *parseColumnSpec("ax,ay");
  auto r = readLvm(dataPath("ladisk_short.lvm"), options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 14u);
  EXPECT_NE(r.error().message.find("3 roles"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("found 2 roles"), std::string::npos) << r.error().message;
}

TEST(LvmReader, RateOptionGivesTheTimeWhenDeltaXIsMissing) {
  TempFiles files;
  std::string text =
      fileHeader() + segmentHeader({"a", "b"}, "3", "0", "") + "\t1\t2\n\t3\t4\n\t5\t6\n";
  const std::string path = files.write(text);
  auto refused = readLvm(path, {});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().line, 17u);  // the Delta_X line
  EXPECT_NE(refused.error().message.find("{rate_hz}"), std::string::npos);
  ReadOptions options;
  options.rate_hz = 50.0;
  const Session s = readOk(path, options);
  EXPECT_EQ(*s.time.rateHz(), 50.0);
  EXPECT_FALSE(s.time_column);
}

TEST(LvmReader, RateOptionThatDisagreesWithTheFileIsAWarning) {
  ReadOptions options;
  options.rate_hz = 100.0;
  const Session s = readOk(dataPath("ladisk_short.lvm"), options);
  EXPECT_EQ(*s.time.rateHz(), 25600.0);
  EXPECT_TRUE(anyWarning(s, {"{rate_hz=100 Hz} ignored", "25600"}));
  options.rate_hz = 25600.0;
  EXPECT_TRUE(readOk(dataPath("ladisk_short.lvm"), options).warnings.empty());
}

TEST(LvmReader, ProgressIsNonDecreasingAndEndsAtOne) {
  std::vector<double> seen;
  ReadOptions options;
  options.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  readOk(dataPath("ladisk_long_single_header_multi_ch.lvm"), options);
  ASSERT_GE(seen.size(), 6u);  // 461 kB in 64 KiB steps, plus the start and the end
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

TEST(LvmReader, CancelStopsWithCancelled) {
  int calls = 0;
  ReadOptions options;
  options.progress = [&](double) { return ++calls < 3; };
  auto r = readLvm(dataPath("ladisk_long_single_header_multi_ch.lvm"), options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kCancelled);
  EXPECT_EQ(calls, 3);
}

// The reader streams: where the line reader's chunks end must not change what is read
// (a CRLF split between chunks, a number split in two).
TEST(LvmReader, ChunkEdgesDoNotChangeTheSession) {
  for (const char* name : {"ladisk_short.lvm", "multi_segment_restart.lvm",
                           "ladisk_with_empty_fields.lvm", "x_one_decimal_comma.lvm"}) {
    SCOPED_TRACE(name);
    const Session whole = readOk(dataPath(name));
    for (std::size_t chunk : {1u, 2u, 3u, 7u, 64u, 4096u}) {
      LineReaderOptions line_options;
      line_options.chunk_bytes = chunk;
      line_options.max_line_bytes = 4096;
      auto r = lvm::readLvmStream(dataPath(name), {}, line_options);
      ASSERT_TRUE(r.ok()) << r.error().toString();
      ASSERT_EQ(r->channels.size(), whole.channels.size());
      for (std::size_t c = 0; c < whole.channels.size(); ++c) {
        EXPECT_EQ(r->channels[c].values, whole.channels[c].values) << "chunk " << chunk;
      }
      EXPECT_EQ(r->time.materialize(), whole.time.materialize());
      EXPECT_EQ(r->warnings, whole.warnings);
    }
  }
}

TEST(LvmReader, RateOptionMustBePositive) {
  ReadOptions options;
  for (double rate : {0.0, -5.0, std::nan("")}) {
    options.rate_hz = rate;
    auto r = readLvm(dataPath("ladisk_short.lvm"), options);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  }
}

TEST(LvmReader, ColumnsOptionOnAMultiFilePicksOneXColumnAsTime) {
  ReadOptions options;
  options.columns = *parseColumnSpec("-,u,time,w");
  TempFiles files;
  const std::string text =
      fileHeader("Multi") +
      "Channels\t2\t\t\t\nSamples\t2\t\t2\t\nX0\t0.0\t\t0.0\t\nDelta_X\t0.5\t\t0.5\t\n"
      "***End_of_Header***\t\nX_Value\tu\tX_Value\tw\tComment\n"
      "0.0\t1\t0.0\t10\n0.5\t2\t0.75\t20\n";
  const Session s = readOk(files.write(text), options);
  EXPECT_EQ(s.channelNames(), (std::vector<std::string>{"u", "w"}));
  EXPECT_EQ(s.time.at(1), 0.75);  // the second X column, as asked
  EXPECT_FALSE(anyWarning(s, {"X values"}));
}

TEST(LvmReader, LooksLikeLvm) {
  EXPECT_TRUE(looksLikeLvm("LabVIEW Measurement\t\nWriter_Version\t2\n"));
  EXPECT_TRUE(looksLikeLvm("\xEF\xBB\xBFLabVIEW Measurement"));
  EXPECT_FALSE(looksLikeLvm("LabVIEW"));
  EXPECT_FALSE(looksLikeLvm("time,ax,ay\n"));
  EXPECT_FALSE(looksLikeLvm(""));
}

}  // namespace
}  // namespace geste::io
