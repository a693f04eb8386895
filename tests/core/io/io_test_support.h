#pragma once
// Shared pieces of the io tests: the data folders, short accessors on a read Session, and
// an LVM text builder.

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/io/lvm_reader.h"
#include "core/io/session_reader.h"
#include "test_support/test_support.h"

namespace geste::io::testing {

// Helpers of the delimited-text reader and CSV writer tests: the data folders, temporary files
// and folders removed when a test ends, and short accessors on a read Session.

inline std::string niText(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/ni-text/" + name;
}
inline std::string csvData(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/csv/" + name;
}

using test_support::contains;
using test_support::TempDir;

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


inline bool anyWarningContains(const Session& s, const std::string& part) {
  for (const auto& w : s.warnings) {
    if (contains(w, part)) return true;
  }
  return false;
}

// Helpers of the LVM reader tests: temporary files, the reference data folder, and a small
// LVM text builder whose line numbers are fixed, so the tests can state exact positions.

inline std::string dataPath(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/lvm/" + name;
}

// Temporary files removed when the test ends.
class TempFiles {
 public:
  ~TempFiles() {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  std::string write(const std::string& bytes) {
    const auto path =
        std::filesystem::temp_directory_path() /
        ("geste_lvm_" + std::to_string(::getpid()) + "_" + std::to_string(paths_.size()) + ".lvm");
    std::ofstream(path, std::ios::binary) << bytes;
    paths_.push_back(path);
    return path.string();
  }

 private:
  std::vector<std::filesystem::path> paths_;
};

// Lines 1-12: the file header (line 5 is Decimal_Separator, or "Project" when `decimal` is
// empty; line 7 is X_Columns), then a blank line.
inline std::string fileHeader(const std::string& x_columns = "No",
                              const std::string& decimal = ".") {
  return "LabVIEW Measurement\t\n"
         "Writer_Version\t2\n"
         "Reader_Version\t2\n"
         "Separator\tTab\n" +
         (decimal.empty() ? std::string("Project\tgeste\n")
                          : "Decimal_Separator\t" + decimal + "\n") +
         "Multi_Headings\tNo\n"
         "X_Columns\t" +
         x_columns +
         "\n"
         "Time_Pref\tRelative\n"
         "Date\t2024/05/02\n"
         "Time\t10:00:00\n"
         "***End_of_Header***\t\n"
         "\t\n";
}

// Seven lines: Channels, Samples, Y_Unit_Label, X0, Delta_X, ***End_of_Header***, and the
// column-name row (X_Value, the names, Comment). After fileHeader() they are lines 13-19,
// so the first data row is line 20.
inline std::string segmentHeader(const std::vector<std::string>& names,
                                 const std::string& samples = "3",
                                 const std::string& x0 = "0.0000000000000000E+0",
                                 const std::string& delta_x = "0.010000") {
  auto repeat = [&](const std::string& v) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) out += "\t" + v;
    return out + "\t\n";
  };
  std::string out = "Channels\t" + std::to_string(names.size()) + "\n";
  out += "Samples" + repeat(samples);
  out += "Y_Unit_Label" + repeat("V");
  out += "X0" + repeat(x0);
  out += "Delta_X" + repeat(delta_x);
  out += "***End_of_Header***\t\n";
  out += "X_Value";
  for (const auto& n : names) out += "\t" + n;
  return out + "\tComment\n";
}

inline constexpr std::size_t kFirstDataLine = 20;

// A two-channel X_Columns No file with the given data rows (each without its line ending).
inline std::string twoChannelFile(const std::vector<std::string>& rows) {
  std::string out = fileHeader() + segmentHeader({"a", "b"}, std::to_string(rows.size()));
  for (const auto& r : rows) out += r + "\n";
  return out;
}

}  // namespace geste::io::testing
