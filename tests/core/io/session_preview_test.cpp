// io::previewSession: what the import dialog shows must be what readSession() does. Each test
// data format reports its delimiter, decimal separator, rate, time column and mapping (values
// from the files' READMEs and their text, not from the code under test), and every readable
// test and sample file read with the preview's roles as --columns gives the same session as a
// plain read.
#include "core/io/session_preview.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/session_reader.h"

namespace geste::io {
namespace {

namespace fs = std::filesystem;

std::string data(const std::string& relative) {
  return std::string(GESTE_TEST_DATA_DIR) + "/" + relative;
}

std::vector<std::string> roles(const SessionPreview& p) { return p.detectedColumns().roles; }

const std::vector<std::string> kTimeAndMedallion = {"time", "ax", "ay", "az", "hx",
                                                    "hy",   "hz", "vcc"};

SessionPreview previewOf(const std::string& path, const PreviewOptions& options = {}) {
  auto p = previewSession(path, options);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().toString());
  return p.ok() ? std::move(p).value() : SessionPreview{};
}

TEST(SessionPreview, EnglishNiText) {
  const SessionPreview p = previewOf(data("ni-text/english_200hz.txt"));
  EXPECT_EQ(p.format, SessionFormat::kNiText);
  EXPECT_EQ(p.encoding, "UTF-8");
  EXPECT_EQ(p.delimiter, '\t');
  EXPECT_EQ(p.decimal, '.');
  EXPECT_EQ(p.names_line, 7u);
  EXPECT_EQ(p.first_data_line, 8u);
  ASSERT_EQ(p.metadata.size(), 5u);
  EXPECT_EQ(p.metadata[3].first, "Sample Rate (Hz)");
  EXPECT_EQ(p.time_column, 0u);
  EXPECT_EQ(p.time_source, TimeSource::kNamedColumn);
  ASSERT_TRUE(p.header_rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.header_rate_hz, 200.0);
  EXPECT_EQ(p.header_rate_key, "Sample Rate (Hz)");
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 200.0);
  EXPECT_FALSE(p.needs_rate);
  EXPECT_EQ(roles(p), kTimeAndMedallion);
  EXPECT_TRUE(p.naming_warnings.empty());
  EXPECT_EQ(p.columns[1].header, "Ax (V)");
  EXPECT_EQ(p.columns[1].unit, "V");
  EXPECT_TRUE(p.columns[1].recognised);
  ASSERT_EQ(p.rows.size(), 12u);  // the whole file: 12 rows (README)
  EXPECT_EQ(p.rows[0].line, 8u);
  EXPECT_EQ(p.rows[1].cells[0], "0.005000");
  EXPECT_DOUBLE_EQ(p.rows[1].values[0], 0.005);
  EXPECT_DOUBLE_EQ(p.rows[1].values[2], 2.5108744);
}

TEST(SessionPreview, FrenchNiTextDecodesTheHeaderAndReadsDecimalCommas) {
  const SessionPreview p = previewOf(data("ni-text/french_200hz.txt"));
  EXPECT_EQ(p.format, SessionFormat::kNiText);
  EXPECT_EQ(p.encoding, "Windows-1252");
  EXPECT_EQ(p.delimiter, '\t');
  EXPECT_EQ(p.decimal, ',');
  ASSERT_FALSE(p.metadata.empty());
  EXPECT_EQ(p.metadata[0].first, "Nom de la t\xC3\xA2" "che");  // UTF-8 "tâche"
  EXPECT_EQ(p.columns[0].header, "Temps (s)");
  EXPECT_EQ(p.time_source, TimeSource::kNamedColumn);
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 200.0);
  EXPECT_EQ(roles(p), kTimeAndMedallion);
  EXPECT_EQ(p.rows[1].cells[1], "2,4515198");
  EXPECT_DOUBLE_EQ(p.rows[1].values[1], 2.4515198);
}

TEST(SessionPreview, CsvFormats) {
  const SessionPreview plain = previewOf(data("csv/plain.csv"));
  EXPECT_EQ(plain.format, SessionFormat::kCsv);
  EXPECT_EQ(plain.delimiter, ',');
  EXPECT_EQ(plain.decimal, '.');
  ASSERT_TRUE(plain.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*plain.rate_hz, 50.0);
  EXPECT_EQ(roles(plain),
            (std::vector<std::string>{"time", "ax", "ay", "az", "hx", "hy", "hz"}));
  EXPECT_EQ(plain.rows.size(), 10u);

  const SessionPreview fr = previewOf(data("csv/excel_fr_semicolon.csv"));
  EXPECT_EQ(fr.format, SessionFormat::kCsv);  // by its extension
  EXPECT_EQ(fr.delimiter, ';');
  EXPECT_EQ(fr.decimal, ',');
  EXPECT_EQ(fr.columns[0].header, "Temps (s)");
  EXPECT_EQ(fr.time_column, 0u);

  const SessionPreview bom = previewOf(data("csv/excel_utf8_bom_crlf.csv"));
  EXPECT_TRUE(bom.bom);
  EXPECT_EQ(bom.columns[0].header, "Time (s)");
  EXPECT_EQ(roles(bom), kTimeAndMedallion);

  const SessionPreview irregular = previewOf(data("csv/irregular_time.csv"));
  EXPECT_EQ(irregular.time_source, TimeSource::kNamedColumn);
  EXPECT_FALSE(irregular.rate_hz.has_value());  // steps of 10, 13, 6, 12 ms
  EXPECT_FALSE(irregular.needs_rate);
}

TEST(SessionPreview, FirstColumnWithAConstantStepIsTime) {
  const SessionPreview p = previewOf(data("csv/no_header_time_first.csv"));
  EXPECT_EQ(p.names_line, 0u);
  EXPECT_EQ(p.time_column, 0u);
  EXPECT_EQ(p.time_source, TimeSource::kUniformFirst);
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 250.0);  // 0.004 s steps (README)
  EXPECT_TRUE(p.order_guessed);         // no names: medallion order, with a warning
  EXPECT_FALSE(p.naming_warnings.empty());
}

TEST(SessionPreview, NoTimeColumnTakesTheHeaderRate) {
  const SessionPreview p = previewOf(data("ni-text/no_time_column.txt"));
  EXPECT_FALSE(p.time_column.has_value());
  EXPECT_EQ(p.time_source, TimeSource::kNone);
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 200.0);
  EXPECT_FALSE(p.needs_rate);
  EXPECT_EQ(roles(p), (std::vector<std::string>{"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
}

TEST(SessionPreview, HeaderlessFileNeedsARateAndGuessesTheOrder) {
  const SessionPreview p = previewOf(data("ni-text/headerless_7ch.txt"));
  EXPECT_FALSE(p.time_column.has_value());
  EXPECT_TRUE(p.needs_rate);
  EXPECT_FALSE(p.rate_hz.has_value());
  EXPECT_TRUE(p.order_guessed);
  ASSERT_EQ(p.naming_warnings.size(), 1u);
  EXPECT_NE(p.naming_warnings[0].find("medallion order"), std::string::npos);
  EXPECT_EQ(p.first_data_line, 1u);
}

TEST(SessionPreview, UnrecognisedNamesAreReported) {
  const SessionPreview p = previewOf(data("ni-text/daqmx_dev1_ai.txt"));
  EXPECT_TRUE(p.order_guessed);
  EXPECT_EQ(p.columns[1].header, "Dev1/ai0");
  EXPECT_FALSE(p.columns[1].recognised);
  EXPECT_EQ(roles(p), kTimeAndMedallion);
  ASSERT_TRUE(p.header_rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.header_rate_hz, 1000.0);  // "Sample Rate 1000"
}

TEST(SessionPreview, DateTimesAreSecondsFromTheFirstRow) {
  const SessionPreview p = previewOf(data("ni-text/datetime_iso.txt"));
  EXPECT_EQ(p.time_column, 0u);
  EXPECT_EQ(p.time_source, TimeSource::kNamedColumn);  // "Date/Time" names it
  EXPECT_EQ(p.rows[0].cells[0], "2026-12-13 10:31:12.345");
  EXPECT_DOUBLE_EQ(p.rows[0].values[0], 0.0);
  EXPECT_NEAR(p.rows[1].values[0], 0.010, 1e-12);
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 100.0);
  const SessionPreview fr = previewOf(data("ni-text/datetime_french_excel.txt"));
  EXPECT_EQ(fr.delimiter, ';');
  EXPECT_EQ(fr.decimal, ',');
  EXPECT_EQ(fr.time_column, 0u);
}

TEST(SessionPreview, GraphExportKeepsOneTimeColumn) {
  const SessionPreview p = previewOf(data("ni-text/graph_export_pairs.txt"));
  EXPECT_TRUE(p.graph_export);
  EXPECT_EQ(roles(p), (std::vector<std::string>{"time", "ax", "-", "ay", "-", "az", "-", "hx",
                                                "-", "hy", "-", "hz"}));
}

TEST(SessionPreview, LvmWithoutXColumns) {
  const SessionPreview p = previewOf(data("lvm/daqmx_seven_channels.lvm"));
  EXPECT_EQ(p.format, SessionFormat::kLvm);
  EXPECT_EQ(p.delimiter, '\t');
  EXPECT_EQ(p.decimal, '.');
  EXPECT_EQ(p.time_source, TimeSource::kLvmHeader);
  ASSERT_TRUE(p.rate_hz.has_value());
  EXPECT_DOUBLE_EQ(*p.rate_hz, 200.0);  // Delta_X 0.005
  EXPECT_EQ(p.header_rate_key, "Delta_X");
  EXPECT_TRUE(p.order_guessed);
  EXPECT_EQ(roles(p), kTimeAndMedallion);  // the blank X column carries X0/Delta_X's time
  EXPECT_EQ(p.names_line, 19u);
  EXPECT_EQ(p.first_data_line, 20u);
  ASSERT_EQ(p.rows.size(), 3u);
  EXPECT_TRUE(std::isnan(p.rows[0].values[0]));
  EXPECT_DOUBLE_EQ(p.rows[0].values[1], 2.046);
  EXPECT_EQ(p.rows[2].cells[7], "4.999");
}

TEST(SessionPreview, LvmWithXColumns) {
  const SessionPreview comma = previewOf(data("lvm/x_one_decimal_comma.lvm"));
  EXPECT_EQ(comma.decimal, ',');
  EXPECT_EQ(comma.time_source, TimeSource::kLvmX);
  EXPECT_EQ(comma.time_column, 0u);
  EXPECT_EQ(roles(comma), (std::vector<std::string>{"time", "hx", "hy"}));
  EXPECT_TRUE(comma.naming_warnings.empty());

  const SessionPreview multi = previewOf(data("lvm/ladisk_multi_time_column.lvm"));
  EXPECT_EQ(multi.time_column, 0u);
  // README: first row 0, -0.035229, 0, 0.532608.
  EXPECT_EQ(roles(multi), (std::vector<std::string>{"time", "Voltage", "-", "Acceleration"}));
  ASSERT_FALSE(multi.rows.empty());
  EXPECT_DOUBLE_EQ(multi.rows[0].values[1], -0.035229);
  EXPECT_DOUBLE_EQ(multi.rows[0].values[3], 0.532608);

  const SessionPreview short_file = previewOf(data("lvm/ladisk_short.lvm"));
  EXPECT_EQ(short_file.decimal, ',');
  ASSERT_TRUE(short_file.rate_hz.has_value());
  EXPECT_NEAR(*short_file.rate_hz, 25600.0, 1e-6);  // Delta_X 3,906250E-5
  ASSERT_FALSE(short_file.rows.empty());
  EXPECT_DOUBLE_EQ(short_file.rows[0].values[1], 0.914018);
}

TEST(SessionPreview, RowsAreLimitedToMaxRows) {
  PreviewOptions options;
  options.max_rows = 3;
  const SessionPreview p = previewOf(data("ni-text/english_200hz.txt"), options);
  ASSERT_EQ(p.rows.size(), 3u);
  EXPECT_EQ(p.rows[2].line, 10u);
  EXPECT_DOUBLE_EQ(*p.rate_hz, 200.0);  // still judged on the rate rows
  const SessionPreview lvm = previewOf(data("lvm/ladisk_long_single_header_multi_ch.lvm"), options);
  EXPECT_EQ(lvm.rows.size(), 3u);
  PreviewOptions bad;
  bad.max_rows = 0;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(previewSession(data("csv/plain.csv"), bad).ok());
}

TEST(SessionPreview, RefusesWhatTheReaderRefuses) {
  for (const char* name : {"ni-text/bad_binary.txt", "ni-text/bad_no_numbers.txt"}) {
    const auto preview = previewSession(data(name));
    const auto read = readSession(data(name));
    ASSERT_FALSE(preview.ok()) << name;
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_EQ(preview.error().toString(), read.error().toString()) << name;
  }
  const auto missing = previewSession(data("ni-text/no_such_file.txt"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
  const fs::path empty = fs::temp_directory_path() / "geste_preview_empty.txt";
  std::ofstream(empty).close();
  const auto e = previewSession(empty.string());
  fs::remove(empty);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().line, 1u);
  EXPECT_EQ(e.error().column, 1u);
}

// The preview's roles, given back as --columns, read the same session as no --columns: the
// dialog's unchanged mapping is exactly the reader's. Over every readable file we have.
TEST(SessionPreview, DetectedRolesReadTheSameSession) {
  std::vector<std::string> files;
  for (const char* folder : {"ni-text", "csv", "lvm"}) {
    for (const auto& entry : fs::directory_iterator(data(folder))) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".txt" || ext == ".csv" || ext == ".lvm") files.push_back(entry.path().string());
    }
  }
  for (const auto& entry : fs::directory_iterator(GESTE_SOURCE_DATA_DIR)) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
  }
  int compared = 0;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const auto preview = previewSession(path);
    ReadOptions plain_options;
    if (preview.ok() && preview->needs_rate) plain_options.rate_hz = 100.0;
    const auto plain = readSession(path, plain_options);
    if (!plain.ok()) continue;  // a broken file: the reader's error is the dialog's business
    ASSERT_TRUE(preview.ok()) << preview.error().toString();
    EXPECT_EQ(toString(preview->format), plain->format);
    ReadOptions mapped = plain_options;
    mapped.columns = preview->detectedColumns();
    const auto again = readSession(path, mapped);
    ASSERT_TRUE(again.ok()) << again.error().toString();
    EXPECT_EQ(again->channelNames(), plain->channelNames());
    ASSERT_EQ(again->rows(), plain->rows());
    EXPECT_EQ(again->time.materialize(), plain->time.materialize());
    EXPECT_EQ(again->time_column, plain->time_column);
    for (std::size_t c = 0; c < plain->channels.size(); ++c) {
      EXPECT_EQ(again->channels[c].values, plain->channels[c].values);
    }
    if (preview->rate_hz && plain->time.rateHz()) {
      EXPECT_NEAR(*preview->rate_hz, *plain->time.rateHz(), 1e-9 * *plain->time.rateHz());
    }
    // The rows as parsed are the session's first samples, column by column.
    std::size_t channel = 0;
    for (std::size_t k = 0; k < preview->columns.size(); ++k) {
      const std::string& role = preview->columns[k].role;
      if (role == "-" || role == "time") continue;
      for (std::size_t r = 0; r < preview->rows.size() && r < plain->rows(); ++r) {
        EXPECT_EQ(preview->rows[r].values[k], plain->channels[channel].values[r]) << k << " " << r;
      }
      ++channel;
    }
    ++compared;
  }
  EXPECT_GE(compared, 30);  // 14 NI text + 8 CSV + 10 LVM + 6 samples, minus the broken ones
}

TEST(SessionPreview, CorrectedRolesNameTheChannels) {
  const std::string path = data("ni-text/daqmx_dev1_ai.txt");
  auto spec = columnSpecFromRoles({"time", "ax", "ay", "az", "-", "hy", "hz", "supply"});
  ASSERT_TRUE(spec.ok());
  ReadOptions options;
  options.columns = *spec;
  const auto s = readSession(path, options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->channelNames(), (std::vector<std::string>{"ax", "ay", "az", "hy", "hz", "supply"}));
}

TEST(SessionPreview, ColumnSpecFromRolesRefusesBadMappings) {
  EXPECT_TRUE(columnSpecFromRoles({"time", "ax", "-", "temp"}).ok());
  const auto twice = columnSpecFromRoles({"time", "ax", "ax"});
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().kind, ErrorKind::kUsage);
  EXPECT_NE(twice.error().message.find("column 3"), std::string::npos);
  EXPECT_FALSE(columnSpecFromRoles({"time", "ax", "time"}).ok());
  EXPECT_FALSE(columnSpecFromRoles({"time", ""}).ok());
  EXPECT_FALSE(columnSpecFromRoles({"time", "a,b"}).ok());
  EXPECT_FALSE(columnSpecFromRoles({"time", "-", "-"}).ok());
  EXPECT_TRUE(columnSpecFromRoles({"-", "-", "x"}).ok());
}

TEST(SessionPreview, Names) {
  EXPECT_EQ(delimiterName('\t'), "tab");
  EXPECT_EQ(delimiterName(';'), "semicolon");
  EXPECT_EQ(delimiterName(','), "comma");
  EXPECT_EQ(delimiterName(' '), "spaces");
  EXPECT_EQ(decimalName(','), "comma");
  EXPECT_EQ(decimalName('.'), "point");
}

}  // namespace
}  // namespace geste::io
