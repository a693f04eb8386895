#include "core/io/line_reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace geste::io {
namespace {

class LineReaderTest : public ::testing::Test {
 protected:
  std::string write(const std::string& bytes) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("geste_line_reader_" + std::to_string(counter_++) + "_" +
                       std::to_string(::getpid()) + ".txt");
    std::ofstream(path, std::ios::binary) << bytes;
    paths_.push_back(path);
    return path.string();
  }
  void TearDown() override {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  static std::vector<std::string> readAll(const std::string& path, LineReaderOptions options,
                                          bool* unterminated = nullptr) {
    auto reader = LineReader::open(path, options);
    EXPECT_TRUE(reader.ok());
    std::vector<std::string> lines;
    std::string_view line;
    while ((*reader)->next(line)) lines.emplace_back(line);
    EXPECT_FALSE((*reader)->hasError());
    if (unterminated) *unterminated = (*reader)->lastLineUnterminated();
    EXPECT_EQ((*reader)->bytesConsumed(), (*reader)->fileSize());
    return lines;
  }

 private:
  int counter_ = 0;
  std::vector<std::filesystem::path> paths_;
};

TEST_F(LineReaderTest, AllLineEndingsAtEveryChunkBoundary) {
  const std::string text = "a\r\nbb\nccc\rdddd\r\n\r\neeeee";
  const std::vector<std::string> expected = {"a", "bb", "ccc", "dddd", "", "eeeee"};
  const auto path = write(text);
  for (std::size_t chunk = 1; chunk <= text.size() + 1; ++chunk) {
    bool unterminated = false;
    EXPECT_EQ(readAll(path, {chunk, 64}, &unterminated), expected) << "chunk " << chunk;
    EXPECT_TRUE(unterminated);
  }
}

TEST_F(LineReaderTest, RandomTextSplitsLikeAReferenceSplitter) {
  std::mt19937 prng(42);
  const char alphabet[] = "ab1,;\t \r\n";
  for (int trial = 0; trial < 50; ++trial) {
    std::string text;
    const int n = std::uniform_int_distribution<int>(0, 300)(prng);
    for (int i = 0; i < n; ++i) text += alphabet[prng() % (sizeof alphabet - 1)];
    // Reference: CRLF, CR and LF each end one line; a final unterminated piece is a line.
    std::vector<std::string> expected;
    std::string current;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\r' || text[i] == '\n') {
        expected.push_back(current);
        current.clear();
        if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      } else {
        current += text[i];
      }
    }
    if (!current.empty()) expected.push_back(current);
    const auto path = write(text);
    const std::size_t chunk = std::uniform_int_distribution<std::size_t>(1, 40)(prng);
    EXPECT_EQ(readAll(path, {chunk, 400}), expected) << "trial " << trial;
  }
}

TEST_F(LineReaderTest, OverlongLineIsAnErrorWithItsPosition) {
  const auto path = write("ok\n" + std::string(10'000'000, '7') + "\nafter\n");
  auto reader = LineReader::open(path, {});
  ASSERT_TRUE(reader.ok());
  std::string_view line;
  ASSERT_TRUE((*reader)->next(line));
  EXPECT_EQ(line, "ok");
  EXPECT_FALSE((*reader)->next(line));
  ASSERT_TRUE((*reader)->hasError());
  const std::string message = (*reader)->error().toString();
  EXPECT_NE(message.find(":2:"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 1 MiB"), std::string::npos) << message;
}

TEST_F(LineReaderTest, MissingFileAndFolderAreIoErrors) {
  auto missing = LineReader::open("/nonexistent/geste/file.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
  EXPECT_NE(missing.error().toString().find("/nonexistent/geste/file.txt"), std::string::npos);
  auto folder = LineReader::open(std::filesystem::temp_directory_path().string());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("folder"), std::string::npos);
}

TEST_F(LineReaderTest, EmptyFileHasNoLines) {
  EXPECT_TRUE(readAll(write(""), {}).empty());
}

}  // namespace
}  // namespace geste::io
