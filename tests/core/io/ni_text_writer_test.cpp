// The NI text writer: exact bytes of both variants (the layout the NI text reader is written
// for), locale-free numbers, 7 decimals carrying a 16-bit code, atomic writes, refusals, and
// the round trip through readSession.

#include "core/io/ni_text_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/io/number_parse.h"
#include "core/io/session_reader.h"
#include "test_support/test_support.h"

namespace geste::io {
namespace {

namespace fs = std::filesystem;

Session smallSession(std::size_t rows = 3) {
  Session s;
  s.time = TimeBase::uniform(200.0, 0.0, rows);
  s.time_column = true;
  const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
  for (int c = 0; c < 7; ++c) {
    Channel ch{names[c], "V", "", {}};
    for (std::size_t i = 0; i < rows; ++i) {
      ch.values.push_back(c == 6 ? 5.0 + 0.0001 * static_cast<double>(i)
                                 : 2.4512031 + 0.25 * c - 0.001 * static_cast<double>(i));
    }
    s.channels.push_back(ch);
  }
  return s;
}

std::string render(const Session& s, const NiTextWriteOptions& o = {}) {
  std::ostringstream out;
  const Status st = writeNiText(s, out, o);
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().toString());
  return out.str();
}

TEST(NiTextWriter, EnglishLayoutByteForByte) {
  const std::string expected =
      "Task Name\tGeste simulator\n"
      "Date\t2026-12-13\n"
      "Start Time\t10:31:12.345\n"
      "Sample Rate (Hz)\t200\n"
      "Channels\t7\n"
      "\n"
      "Time (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\tVcc (V)\n"
      "0.000000\t2.4512031\t2.7012031\t2.9512031\t3.2012031\t3.4512031\t3.7012031\t5.0000000\n"
      "0.005000\t2.4502031\t2.7002031\t2.9502031\t3.2002031\t3.4502031\t3.7002031\t5.0001000\n"
      "0.010000\t2.4492031\t2.6992031\t2.9492031\t3.1992031\t3.4492031\t3.6992031\t5.0002000\n";
  EXPECT_EQ(render(smallSession()), expected);
}

TEST(NiTextWriter, FrenchLayoutWindows1252CommaCrlf) {
  NiTextWriteOptions o;
  o.variant = NiTextVariant::kFrench;
  const std::string expected =
      "Nom de la t\xE2" "che\tSimulateur Geste\r\n"
      "Date\t13/12/2026\r\n"
      "Heure de d\xE9" "but\t10:31:12,345\r\n"
      "Fr\xE9quence d'\xE9" "chantillonnage (Hz)\t200\r\n"
      "Voies\t7\r\n"
      "\r\n"
      "Temps (s)\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\tVcc (V)\r\n"
      "0,000000\t2,4512031\t2,7012031\t2,9512031\t3,2012031\t3,4512031\t3,7012031\t5,0000000\r\n"
      "0,005000\t2,4502031\t2,7002031\t2,9502031\t3,2002031\t3,4502031\t3,7002031\t5,0001000\r\n"
      "0,010000\t2,4492031\t2,6992031\t2,9492031\t3,1992031\t3,4492031\t3,6992031\t5,0002000\r\n";
  EXPECT_EQ(render(smallSession(), o), expected);
}

TEST(NiTextWriter, MetadataComesFromTheOptions) {
  NiTextWriteOptions o;
  o.task_name = "Tir \xC3\xA0 l'arc \xE2\x82\xAC";  // "Tir à l'arc €" in UTF-8
  o.year = 2007;
  o.month = 4;
  o.day = 24;
  o.hour = 9;
  o.minute = 5;
  o.second = 7;
  o.millisecond = 3;
  const std::string en = render(smallSession(1), o);
  EXPECT_EQ(en.substr(0, en.find("Sample")),
            "Task Name\tTir \xC3\xA0 l'arc \xE2\x82\xAC\nDate\t2007-04-24\nStart Time\t09:05:07.003\n");
  o.variant = NiTextVariant::kFrench;
  const std::string fr = render(smallSession(1), o);
  EXPECT_NE(fr.find("\tTir \xE0 l'arc \x80\r\nDate\t24/04/2007\r\n"), std::string::npos);
  EXPECT_NE(fr.find("\t09:05:07,003\r\n"), std::string::npos);
}

TEST(NiTextWriter, NumbersIgnoreTheLocaleAndHaveNoNegativeZero) {
  Session s = smallSession(1);
  s.channels[0].values[0] = -0.00000001;  // rounds to zero at 7 decimals
  s.channels[1].values[0] = -1.25;
  NiTextWriteOptions o;
  const std::string text = render(s, o);
  EXPECT_NE(text.find("\t0.0000000\t-1.2500000\t"), std::string::npos) << text;
  o.value_decimals = -1;  // shortest round trip
  const std::string shortest = render(s, o);
  EXPECT_NE(shortest.find("\t-0.00000001\t-1.25\t"), std::string::npos) << shortest;
  o.variant = NiTextVariant::kFrench;
  EXPECT_NE(render(s, o).find("\t-0,00000001\t-1,25\t"), std::string::npos);
}

TEST(NiTextWriter, SevenDecimalsCarryA16BitCodeExactly) {
  const double lsb = 20.0 / 65536.0;
  std::mt19937 prng(42);
  std::uniform_int_distribution<int> code(-32768, 32767);
  Session s = smallSession(1);
  for (int i = 0; i < 2000; ++i) {
    const int c = code(prng);
    s.channels[0].values[0] = c * lsb;
    const std::string text = render(s);
    const std::size_t row = text.rfind('\n', text.size() - 2) + 1;
    const std::size_t a = text.find('\t', row) + 1;
    const std::string cell = text.substr(a, text.find('\t', a) - a);
    const ParsedNumber n = parseNumber(cell, '.');
    ASSERT_EQ(n.status, NumberStatus::kOk) << cell;
    ASSERT_EQ(std::lround(n.value / lsb), c) << cell;
  }
}

TEST(NiTextWriter, RefusesWhatNoReaderCouldRead) {
  Session s = smallSession();
  s.channels[2].values[1] = std::nan("");
  std::ostringstream out;
  Status st = writeNiText(s, out);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("row 2"), std::string::npos);
  s = smallSession();
  s.channels[3].values.pop_back();
  EXPECT_FALSE(writeNiText(s, out).ok());
  NiTextWriteOptions bad;
  bad.month = 13;
  EXPECT_EQ(writeNiText(smallSession(), out, bad).error().kind, ErrorKind::kUsage);
}

TEST(NiTextWriter, UnknownChannelsKeepTheirNameAndUnit) {
  EXPECT_EQ(niTextColumnHeader(Channel{"ax", "V", "", {}}), "Ax (V)");
  EXPECT_EQ(niTextColumnHeader(Channel{"vcc", "V", "", {}}), "Vcc (V)");
  EXPECT_EQ(niTextColumnHeader(Channel{"gx", "deg/s", "", {}}), "gx (deg/s)");
  EXPECT_EQ(niTextColumnHeader(Channel{"a\tb", "", "", {}}), "a b");
  EXPECT_EQ(utf8ToWindows1252("\xC3\xA9\xE2\x82\xAC\xC5\x92\xF0\x9F\x98\x80\xFF"),
            "\xE9\x80\x8C??");
}

class NiTextFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("geste_ni_writer_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t filesInDir() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

using test_support::slurp;

TEST_F(NiTextFiles, WritesAtomicallyAndLeavesNothingBehindOnFailure) {
  const fs::path target = dir_ / "session.txt";
  ASSERT_TRUE(writeNiText(smallSession(), target.string()).ok());
  EXPECT_EQ(slurp(target), render(smallSession()));
  EXPECT_EQ(filesInDir(), 1u);
  // A cancelled write leaves the previous file as it was, and no temporary.
  NiTextWriteOptions cancel;
  cancel.progress = [](double f) { return f < 0.5; };
  const Status st = writeNiText(smallSession(1000), target.string(), cancel);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().kind, ErrorKind::kCancelled);
  EXPECT_EQ(slurp(target), render(smallSession()));
  EXPECT_EQ(filesInDir(), 1u);
  // A folder that does not exist is an I/O error naming the file.
  const Status missing = writeNiText(smallSession(), (dir_ / "no" / "x.txt").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
  EXPECT_NE(missing.error().toString().find("x.txt"), std::string::npos);
}

// Written by the NI text reader's engineer at the same time as this writer: until
// session_reader.cpp has a reader, this test says so and skips.
TEST_F(NiTextFiles, RoundTripsThroughReadSession) {
  for (NiTextVariant v : {NiTextVariant::kEnglish, NiTextVariant::kFrench}) {
    const Session original = smallSession(50);
    NiTextWriteOptions o;
    o.variant = v;
    const fs::path file = dir_ / (v == NiTextVariant::kFrench ? "fr.txt" : "en.txt");
    ASSERT_TRUE(writeNiText(original, file.string(), o).ok());
    auto back = readSession(file.string());
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_EQ(back->format, toString(SessionFormat::kNiText));
    EXPECT_TRUE(back->time_column);
    ASSERT_TRUE(back->time.rateHz().has_value());
    EXPECT_NEAR(*back->time.rateHz(), 200.0, 1e-9);
    EXPECT_EQ(back->channelNames(), original.channelNames());
    ASSERT_EQ(back->rows(), original.rows());
    for (std::size_t c = 0; c < 7; ++c) {
      EXPECT_EQ(back->channels[c].unit, "V");
      for (std::size_t i = 0; i < original.rows(); ++i) {
        ASSERT_NEAR(back->channels[c].values[i], original.channels[c].values[i], 5e-8);
      }
    }
  }
}

}  // namespace
}  // namespace geste::io
