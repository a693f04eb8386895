// The LVM writer: its layout (the header keys LabVIEW writes with one header and X_Columns
// One), the round trip through readSession / readLvm (names, rate, every value to its 7
// decimals), and the NI text pieces the recorder appends with (header + rows = writeNiText).

#include "core/io/lvm_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>
#include <sstream>

#include "core/io/ni_text_writer.h"
#include "core/io/session_reader.h"

namespace geste::io {
namespace {

namespace fs = std::filesystem;

Session randomSession(std::size_t rows, double rate_hz, std::uint32_t seed) {
  std::mt19937 prng(seed);
  std::uniform_real_distribution<double> volts(0.0, 5.0);
  Session s;
  s.time = TimeBase::uniform(rate_hz, 0.0, rows);
  s.time_column = true;
  for (const char* name : {"ax", "ay", "az", "hx", "hy", "hz", "vcc"}) {
    Channel ch{name, "V", "", {}};
    for (std::size_t i = 0; i < rows; ++i) ch.values.push_back(volts(prng));
    s.channels.push_back(ch);
  }
  return s;
}

class LvmWriterFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("geste_lvm_writer_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(LvmWriter, HeaderHasLabViewsKeysForOneHeaderAndOneXColumn) {
  const Session s = randomSession(2, 200.0, 1);
  const std::string h = lvmHeader(s.channels, 200.0, {});
  EXPECT_EQ(h.rfind("LabVIEW Measurement\t\n", 0), 0u);
  for (const char* line : {"\nWriter_Version\t2\n", "\nReader_Version\t2\n", "\nSeparator\tTab\n",
                           "\nDecimal_Separator\t.\n", "\nMulti_Headings\tNo\n",
                           "\nX_Columns\tOne\n", "\nTime_Pref\tRelative\n",
                           "\nDate\t2026/12/13\n", "\nTime\t10:31:12.345\n",
                           "\n***End_of_Header***\t\n\t\nChannels\t7\t\t\t\t\t\t\n",
                           "\nDelta_X\t5E-03\t5E-03", "\nX_Value\tAx (V)\tAy (V)\tAz (V)\tHx (V)\t"
                                                       "Hy (V)\tHz (V)\tVcc (V)\tComment\n"}) {
    EXPECT_NE(h.find(line), std::string::npos) << line;
  }
  std::string row;
  const double values[] = {1.0, -0.0, 2.25};
  appendLvmRow(row, 0.005, values, {});
  EXPECT_EQ(row, "0.005000\t1.0000000\t0.0000000\t2.2500000\n");
}

TEST_F(LvmWriterFiles, RoundTripsThroughTheLvmReader) {
  for (double rate : {200.0, 1000.0, 3000.0}) {
    const Session s = randomSession(500, rate, 7);
    const std::string path = (dir_ / ("s" + std::to_string(static_cast<int>(rate)) + ".lvm")).string();
    ASSERT_TRUE(writeLvm(s, path).ok());
    auto back = readSession(path);
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_EQ(back->format, "lvm");
    EXPECT_TRUE(back->warnings.empty()) << back->warnings.front();
    ASSERT_EQ(back->rows(), 500u);
    ASSERT_TRUE(back->time.rateHz().has_value());
    EXPECT_NEAR(*back->time.rateHz(), rate, 1e-9 * rate);
    ASSERT_EQ(back->channelNames(), s.channelNames());
    for (std::size_t c = 0; c < 7; ++c) {
      for (std::size_t i = 0; i < 500; ++i) {
        ASSERT_NEAR(back->channels[c].values[i], s.channels[c].values[i], 0.5e-7 + 1e-15);
      }
    }
  }
}

TEST_F(LvmWriterFiles, RefusesNonFiniteValuesAndLeavesNothing) {
  Session s = randomSession(3, 200.0, 2);
  s.channels[2].values[1] = std::nan("");
  const std::string path = (dir_ / "bad.lvm").string();
  EXPECT_FALSE(writeLvm(s, path).ok());
  EXPECT_FALSE(fs::exists(path));
}

TEST(NiTextPieces, HeaderPlusRowsIsWriteNiTextByteForByte) {
  for (NiTextVariant variant : {NiTextVariant::kEnglish, NiTextVariant::kFrench}) {
    const Session s = randomSession(50, 200.0, 3);
    NiTextWriteOptions o;
    o.variant = variant;
    std::ostringstream whole;
    ASSERT_TRUE(writeNiText(s, whole, o).ok());
    std::string pieces = niTextHeader(s.channels, 200.0, o);
    std::vector<double> row(7);
    for (std::size_t i = 0; i < s.rows(); ++i) {
      for (std::size_t c = 0; c < 7; ++c) row[c] = s.channels[c].values[i];
      appendNiTextRow(pieces, s.time.at(i), row, o);
    }
    EXPECT_EQ(pieces, whole.str());
  }
}

}  // namespace
}  // namespace geste::io
