#pragma once
// Running the built `geste` binary from a test: a fresh folder per test, the command's exit
// status, stdout and stderr, and the checks every command shares.

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace geste::cli::testing {

struct Outcome {
  int status = -1;  // the exit status; -1 when the process did not exit (a crash, a signal)
  std::string out;  // stdout
  std::string err;  // stderr
};

// The shipped sample data (data/) and the tests' own (tests/data/).
std::string sampleData(const std::string& name);
std::string sampleCalibration();  // data/calibration-tumble.truth-calibration.json

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // `geste ARGS...`: each argument passed as one word (quoted for the shell).
  Outcome geste(std::initializer_list<std::string> args) const;
  Outcome geste(const std::vector<std::string>& args) const;
  // A path inside this test's folder.
  std::string path(const std::string& name) const;
  // The names of the files in this test's folder (temporaries included), sorted.
  std::vector<std::string> files() const;
  std::string read(const std::string& file) const;
  void write(const std::string& file, const std::string& text) const;

  std::filesystem::path dir_;
};

// stdout holds one JSON object and nothing else; returns it (a null json when not).
nlohmann::json parseJsonOut(const Outcome& run);
// stderr has a line "geste: FILE:LINE:COLUMN: ..." naming `file`.
bool hasFileLineColumn(const std::string& err, const std::string& file);
// The lines of a text (no line ends).
std::vector<std::string> lines(const std::string& text);
// The first line of a CSV that is not a "# key: value" line.
std::string csvHeader(const std::string& text);

}  // namespace geste::cli::testing
