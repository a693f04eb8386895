// The readers' in-memory door (LineReaderOptions::bytes, readSessionBytes) against their file
// door: on every test file of the readers, and on seeded random text with every kind of line
// ending, the same lines, the same session bit for bit, or the same error at the same place.

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>

#include "core/io/line_reader.h"
#include "core/io/session_reader.h"
#include "io_test_support.h"

namespace geste::io {
namespace {

std::string slurpFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MemoryReader, SameLinesAsTheFileOnRandomText) {
  std::mt19937 prng(42);
  testing::TempFiles files;
  const char pieces[] = {'a', '1', '\t', ',', '\r', '\n', ' '};
  for (int trial = 0; trial < 200; ++trial) {
    std::string text(std::uniform_int_distribution<std::size_t>(0, 3000)(prng), 'x');
    for (char& c : text) c = pieces[std::uniform_int_distribution<int>(0, 6)(prng)];
    const std::string path = files.write(text);
    LineReaderOptions small;
    small.chunk_bytes = 64;  // chunk edges fall inside CRLF pairs in the file reader
    small.max_line_bytes = trial % 3 == 0 ? 40 : 4096;
    auto from_file = LineReader::open(path, small);
    LineReaderOptions in_memory = small;
    in_memory.bytes = text;
    auto from_memory = LineReader::open(path, in_memory);
    ASSERT_TRUE(from_file.ok() && from_memory.ok());
    std::string_view a, b;
    while (true) {
      const bool more_a = (*from_file)->next(a);
      const bool more_b = (*from_memory)->next(b);
      ASSERT_EQ(more_a, more_b) << "trial " << trial;
      if (!more_a) break;
      ASSERT_EQ(a, b) << "trial " << trial << " line " << (*from_file)->lineNumber();
      ASSERT_EQ((*from_file)->lineNumber(), (*from_memory)->lineNumber());
      ASSERT_EQ((*from_file)->lastLineUnterminated(), (*from_memory)->lastLineUnterminated());
    }
    ASSERT_EQ((*from_file)->hasError(), (*from_memory)->hasError()) << "trial " << trial;
    // The file reader counts the LF of a CRLF split by a chunk edge on the next call, so the
    // counts agree at the end (progress), not after every line.
    if (!(*from_file)->hasError()) {
      EXPECT_EQ((*from_file)->bytesConsumed(), (*from_memory)->bytesConsumed());
      EXPECT_EQ((*from_memory)->bytesConsumed(), text.size());
    }
    if ((*from_file)->hasError()) {
      EXPECT_EQ((*from_file)->error().toString(), (*from_memory)->error().toString());
    }
  }
}

TEST(MemoryReader, SameSessionOrSameErrorOnEveryTestFile) {
  std::size_t compared = 0;
  for (const char* folder : {"ni-text", "csv", "lvm"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(GESTE_TEST_DATA_DIR) + "/" + folder)) {
      const std::string path = entry.path().string();
      if (!entry.is_regular_file() || entry.path().extension() == ".md") continue;
      const std::string bytes = slurpFile(entry.path());
      for (const bool skip : {false, true}) {
        ReadOptions options;
        options.skip_bad_rows = skip;
        options.threads = 1;
        auto from_file = readSession(path, options);
        auto from_memory = readSessionBytes(bytes, path, options);
        ASSERT_EQ(from_file.ok(), from_memory.ok()) << path;
        ++compared;
        if (!from_file.ok()) {
          EXPECT_EQ(from_file.error().toString(), from_memory.error().toString()) << path;
          continue;
        }
        const Session& f = *from_file;
        const Session& m = *from_memory;
        EXPECT_EQ(f.format, m.format) << path;
        EXPECT_EQ(f.warnings, m.warnings) << path;
        EXPECT_EQ(f.metadata, m.metadata) << path;
        EXPECT_EQ(f.skipped_rows, m.skipped_rows) << path;
        ASSERT_EQ(f.rows(), m.rows()) << path;
        ASSERT_EQ(f.channels.size(), m.channels.size()) << path;
        for (std::size_t c = 0; c < f.channels.size(); ++c) {
          EXPECT_EQ(f.channels[c].name, m.channels[c].name);
          EXPECT_EQ(std::memcmp(f.channels[c].values.data(), m.channels[c].values.data(),
                                f.rows() * sizeof(double)),
                    0)
              << path;
        }
        for (std::size_t i = 0; i < f.rows(); ++i) ASSERT_EQ(f.time.at(i), m.time.at(i)) << path;
      }
    }
  }
  EXPECT_GT(compared, 40u);
}

}  // namespace
}  // namespace geste::io
