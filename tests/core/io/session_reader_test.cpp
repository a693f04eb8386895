// readSession's format dispatch: by the forced format, the .lvm extension, the LVM signature,
// and otherwise the delimited-text reader.

#include "core/io/session_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io_test_support.h"

namespace geste::io {
namespace {

std::string lvmFile(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/lvm/" + name;
}

using test_support::slurp;

TEST(SessionReaderDispatch, LvmExtensionGoesToTheLvmReader) {
  auto s = readSession(lvmFile("ladisk_short.lvm"));
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "lvm");
}

TEST(SessionReaderDispatch, LvmSignatureInATxtFileGoesToTheLvmReader) {
  testing::TempDir dir;
  const std::string path = dir.write("saved_by_labview.txt", slurp(lvmFile("ladisk_short.lvm")));
  auto s = readSession(path);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "lvm");
}

TEST(SessionReaderDispatch, ForcedFormatsName) {
  ReadOptions options;
  options.format = SessionFormat::kCsv;
  auto s = readSession(testing::niText("english_200hz.txt"), options);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->format, "csv");
  options.format = SessionFormat::kNiText;
  auto t = readSession(testing::csvData("plain.csv"), options);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->format, "ni-text");
}

TEST(SessionReaderDispatch, EverythingElseIsDelimitedText) {
  auto s = readSession(testing::niText("english_200hz.txt"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->format, "ni-text");
  EXPECT_EQ(s->source_path, testing::niText("english_200hz.txt"));
}

}  // namespace
}  // namespace geste::io
