// The NI text reader on the hand-made files of tests/data/ni-text (README there) and on
// generated variants of one table in every delimiter, decimal separator, line ending,
// encoding and header style.

#include <gtest/gtest.h>

#include <charconv>
#include <random>

#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

using testing::niText;
using testing::values;

// The closed form of tests/data/ni-text/make_files.py, printed with 7 decimals as there, read
// back with std::from_chars (the oracle: not the reader's parser).
double fileValue(int channel, int row) {
  const double v = 2.4512031 * (channel == 0) + 2.5103320 * (channel == 1) +
                   3.1405519 * (channel == 2) + 2.7430012 * (channel == 3) +
                   1.6521987 * (channel == 4) + 2.2629934 * (channel == 5) +
                   5.0012001 * (channel == 6) + 0.0001234 * (channel + 1) * row +
                   0.0003 * std::sin(0.7 * (channel + 1) * row);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7f", v);
  double out = 0.0;
  std::from_chars(buf, buf + std::strlen(buf), out);
  return out;
}

void expectTable(const Session& s, int rows, int channels) {
  ASSERT_EQ(s.rows(), static_cast<std::size_t>(rows));
  ASSERT_EQ(s.channels.size(), static_cast<std::size_t>(channels));
  for (int k = 0; k < channels; ++k) {
    ASSERT_EQ(s.channels[k].values.size(), static_cast<std::size_t>(rows));
    for (int i = 0; i < rows; ++i) {
      ASSERT_EQ(s.channels[k].values[i], fileValue(k, i)) << "channel " << k << " row " << i;
    }
  }
}

const std::vector<std::string> kMedallion7 = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
const std::vector<std::string> kMedallion6 = {"ax", "ay", "az", "hx", "hy", "hz"};

TEST(NiTextReader, EnglishVariantAsTheSimulatorWritesIt) {
  auto s = readSession(niText("english_200hz.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "ni-text");
  EXPECT_TRUE(s->time_column);
  ASSERT_TRUE(s->time.rateHz().has_value());
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_EQ(s->time.startS(), 0.0);
  EXPECT_EQ(s->channelNames(), kMedallion7);
  for (const Channel& c : s->channels) EXPECT_EQ(c.unit, "V");
  EXPECT_EQ(s->channels[0].source_name, "Ax (V)");
  expectTable(*s, 12, 7);
  EXPECT_TRUE(s->warnings.empty()) << s->warnings.front();
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"Task Name", "Geste simulator"},
      {"Date", "2026-12-13"},
      {"Start Time", "10:31:12.345"},
      {"Sample Rate (Hz)", "200"},
      {"Channels", "7"}};
  EXPECT_EQ(s->metadata, metadata);
}

TEST(NiTextReader, FrenchVariantWindows1252DecimalCommaCrlf) {
  auto s = readSession(niText("french_200hz.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "ni-text");
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_EQ(s->channelNames(), kMedallion7);
  expectTable(*s, 12, 7);
  ASSERT_EQ(s->metadata.size(), 5u);
  EXPECT_EQ(s->metadata[0].first,
            "Nom de la t\xC3\xA2"
            "che");  // decoded to UTF-8
  EXPECT_EQ(s->metadata[2], std::make_pair(std::string("Heure de d\xC3\xA9"
                                                       "but"),
                                           std::string("10:31:12,345")));
  EXPECT_EQ(s->metadata[3].first,
            "Fr\xC3\xA9quence d'\xC3\xA9"
            "chantillonnage (Hz)");
  EXPECT_TRUE(s->warnings.empty());
}

TEST(NiTextReader, BothVariantsGiveTheSameSessionBitForBit) {
  auto en = readSession(niText("english_200hz.txt"));
  auto fr = readSession(niText("french_200hz.txt"));
  ASSERT_TRUE(en.ok() && fr.ok());
  ASSERT_EQ(en->channels.size(), fr->channels.size());
  for (std::size_t k = 0; k < en->channels.size(); ++k) {
    EXPECT_EQ(en->channels[k].values, fr->channels[k].values);
  }
  EXPECT_EQ(en->time.rateHz(), fr->time.rateHz());
}

TEST(NiTextReader, NoTimeColumnUsesTheHeaderRate) {
  auto s = readSession(niText("no_time_column.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_FALSE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_EQ(s->time.startS(), 0.0);
  expectTable(*s, 10, 7);
}

TEST(NiTextReader, DaqmxChannelNamesAreReadInMedallionOrderWithAWarning) {
  auto s = readSession(niText("daqmx_dev1_ai.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), kMedallion7);
  EXPECT_EQ(s->channels[0].source_name, "Dev1/ai0");
  EXPECT_EQ(s->channels[6].source_name, "Dev1/ai6");
  EXPECT_EQ(*s->time.rateHz(), 1000.0);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_TRUE(testing::contains(s->warnings[0], "medallion order"));
  expectTable(*s, 8, 7);
}

TEST(NiTextReader, IsoDateTimeFirstColumnIsTimeFromTheFirstRow) {
  auto s = readSession(niText("datetime_iso.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_TRUE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 100.0);
  EXPECT_EQ(s->time.startS(), 0.0);
  EXPECT_EQ(s->channelNames(), kMedallion6);
  expectTable(*s, 10, 6);
  ASSERT_FALSE(s->metadata.empty());
  EXPECT_EQ(s->metadata.back(),
            std::make_pair(std::string("start_datetime"), std::string("2026-12-13T10:31:12.345")));
}

TEST(NiTextReader, FrenchSpreadsheetDateTimesAcrossASecondBoundary) {
  auto s = readSession(niText("datetime_french_excel.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(*s->time.rateHz(), 200.0);  // 12,990 .. 13,035 in 5 ms steps
  EXPECT_EQ(s->channelNames(), kMedallion6);
  expectTable(*s, 10, 6);
  EXPECT_EQ(s->metadata.back().second, "2026-12-13T10:31:12.990");
}

TEST(NiTextReader, LabviewGraphExportPairsShareOneTimeBase) {
  auto s = readSession(niText("graph_export_pairs.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), kMedallion6);
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  EXPECT_EQ(s->channels[1].source_name, "Ay");
  expectTable(*s, 9, 6);
}

TEST(NiTextReader, GraphExportWhoseTimesDisagreeIsRefusedWithThePosition) {
  testing::TempDir dir;
  const std::string path = dir.write("g.txt",
                                     "0.0\t1.0\t0.0\t2.0\t0.0\t3.0\t0.0\t4.0\n"
                                     "0.1\t1.1\t0.1\t2.1\t0.1\t3.1\t0.1\t4.1\n"
                                     "0.2\t1.2\t0.2\t2.2\t0.2\t3.2\t0.2\t4.2\n"
                                     "0.3\t1.3\t0.3\t2.3\t0.3\t3.3\t0.3\t4.3\n"
                                     "0.4\t1.4\t0.4\t2.4\t0.9\t3.4\t0.4\t4.4\n");
  auto s = readSession(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(testing::position(s.error()), path + ":5:17") << s.error().toString();
}

TEST(NiTextReader, SpaceAlignedColumnsWithNamesContainingSpaces) {
  auto s = readSession(niText("spaces_aligned.txt"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), kMedallion6);
  EXPECT_EQ(s->channels[0].unit, "V");
  EXPECT_EQ(*s->time.rateHz(), 200.0);
  expectTable(*s, 8, 6);
}

TEST(NiTextReader, HeaderlessFileNeedsRateAndReadsMedallionOrder) {
  auto none = readSession(niText("headerless_7ch.txt"));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::kUsage);
  // The error names the option that would fix it, for a door to ask for it.
  EXPECT_EQ(none.error().fixed_by, Option::kRateHz);
  EXPECT_EQ(none.error().options(), std::vector<Option>{Option::kRateHz});
  EXPECT_TRUE(testing::contains(none.error().toString(), "with the sample rate"));
  ReadOptions options;
  options.rate_hz = 100.0;
  auto s = readSession(niText("headerless_7ch.txt"), options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_FALSE(s->time_column);
  EXPECT_EQ(*s->time.rateHz(), 100.0);
  EXPECT_EQ(s->channelNames(), kMedallion7);
  EXPECT_TRUE(testing::anyWarningContains(*s, "no channel names"));
  expectTable(*s, 6, 7);
}

// --- one table, every way of writing it ---

struct Variant {
  char delimiter;
  char decimal;
  bool crlf;
  int encoding;  // 0 UTF-8, 1 UTF-8 with BOM, 2 Windows-1252
  int header;    // 0 none, 1 a names row, 2 an NI header block and a names row
  bool time;
};

std::string writeVariant(const Variant& v, const std::vector<std::vector<std::string>>& table,
                         const std::vector<std::string>& time_cells) {
  const std::string eol = v.crlf ? "\r\n" : "\n";
  const std::string sep = v.delimiter == ' ' ? "  " : std::string(1, v.delimiter);
  auto number = [&](std::string s) {
    if (v.decimal == ',') std::replace(s.begin(), s.end(), '.', ',');
    return s;
  };
  std::string out;
  if (v.encoding == 1) out += "\xEF\xBB\xBF";
  const std::string kv = v.delimiter == ' ' ? "  " : sep;
  if (v.header == 2) {
    const std::string e_acute = v.encoding == 2 ? "\xE9" : "\xC3\xA9";
    out += "Nom de la t" + std::string(v.encoding == 2 ? "\xE2" : "\xC3\xA2") + "che" + kv +
           "Essai" + eol;
    out += "Fr" + e_acute + "quence d'" + e_acute + "chantillonnage (Hz)" + kv + "200" + eol;
    out += eol;
  }
  if (v.header >= 1) {
    std::vector<std::string> names;
    if (v.time) names.push_back("Temps (s)");
    for (const char* n : {"Ax (V)", "Ay (V)", "Az (V)", "Hx (V)", "Hy (V)", "Hz (V)"}) {
      names.emplace_back(n);
    }
    for (std::size_t k = 0; k < names.size(); ++k) out += (k ? sep : "") + names[k];
    out += eol;
  }
  for (std::size_t i = 0; i < table.size(); ++i) {
    std::string row = v.time ? number(time_cells[i]) : "";
    for (std::size_t k = 0; k < table[i].size(); ++k) {
      row += (k || v.time ? sep : "") + number(table[i][k]);
    }
    out += row + eol;
  }
  return out;
}

TEST(NiTextReader, EveryDelimiterDecimalEndingEncodingAndHeaderReadsTheSameTable) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> volts(-4.9, 4.9);
  std::vector<std::vector<std::string>> table(25);
  std::vector<std::vector<double>> expected(6);
  std::vector<std::string> time_cells;
  for (std::size_t i = 0; i < table.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", static_cast<double>(i) / 200.0);
    time_cells.emplace_back(buf);
    for (int k = 0; k < 6; ++k) {
      std::snprintf(buf, sizeof buf, "%.7f", volts(prng));
      table[i].emplace_back(buf);
      double x = 0.0;
      std::from_chars(buf, buf + std::strlen(buf), x);
      expected[k].push_back(x);
    }
  }
  testing::TempDir dir;
  int files = 0;
  for (char delimiter : {'\t', ';', ',', ' '}) {
    for (char decimal : {'.', ','}) {
      if (delimiter == ',' && decimal == ',') continue;
      for (bool crlf : {false, true}) {
        for (int encoding : {0, 1, 2}) {
          for (int header : {0, 1, 2}) {
            for (bool time : {false, true}) {
              const Variant v{delimiter, decimal, crlf, encoding, header, time};
              std::string name = std::to_string(files++);  // not "v" + ...: GCC 12 -Wrestrict
              name += ".txt";
              const std::string path = dir.write(name, writeVariant(v, table, time_cells));
              ReadOptions options;
              if (!time && header < 2) options.rate_hz = 200.0;
              auto s = readSession(path, options);
              const std::string what = "delimiter '" + std::string(1, delimiter) + "' decimal '" +
                                       decimal + "' crlf " + std::to_string(crlf) + " encoding " +
                                       std::to_string(encoding) + " header " +
                                       std::to_string(header) + " time " + std::to_string(time);
              ASSERT_TRUE(s.ok()) << what << ": " << s.error().toString();
              EXPECT_EQ(s->time_column, time) << what;
              ASSERT_TRUE(s->time.rateHz().has_value()) << what;
              EXPECT_EQ(*s->time.rateHz(), 200.0) << what;
              ASSERT_EQ(s->channelNames(), kMedallion6) << what;
              for (int k = 0; k < 6; ++k) {
                ASSERT_EQ(s->channels[k].values, expected[k]) << what << " channel " << k;
              }
              if (header >= 1) {
                EXPECT_EQ(s->channels[0].unit, "V") << what;
              }
              if (header == 2) {
                ASSERT_EQ(s->metadata.size(), 2u) << what;
                EXPECT_EQ(s->metadata[0].first,
                          "Nom de la t\xC3\xA2"
                          "che")
                    << what;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(files, 7 * 2 * 3 * 3 * 2);
}

}  // namespace
}  // namespace geste::io
