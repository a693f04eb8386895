#pragma once
// Helpers of the delimited-text reader and CSV writer tests: the data folders, temporary files
// and folders removed when a test ends, and short accessors on a read Session.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/session_reader.h"

namespace geste::io::text_test {

inline std::string niText(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/ni-text/" + name;
}
inline std::string csvData(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/csv/" + name;
}

// A private folder under the system temp folder, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("geste_text_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path_ / name, std::ios::binary) << bytes;
    return path(name);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      out.push_back(e.path().filename().string());
    }
    return out;
  }

 private:
  std::filesystem::path path_;
};

inline const std::vector<double>& values(const Session& s, const std::string& name) {
  const Channel* c = s.find(name);
  EXPECT_NE(c, nullptr) << "no channel " << name;
  static const std::vector<double> kEmpty;
  return c ? c->values : kEmpty;
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// "FILE:LINE:COLUMN: ..." of an error, for exact position checks.
inline std::string position(const Error& e) {
  return e.file + ":" + std::to_string(e.line) + ":" + std::to_string(e.column);
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline bool anyWarningContains(const Session& s, const std::string& part) {
  for (const auto& w : s.warnings) {
    if (contains(w, part)) return true;
  }
  return false;
}

}  // namespace geste::io::text_test
