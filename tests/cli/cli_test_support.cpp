#include "cli_test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace geste::cli::testing {

namespace fs = std::filesystem;

namespace {
std::string quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string sampleData(const std::string& name) {
  return std::string(GESTE_SOURCE_DATA_DIR) + "/" + name;
}

std::string sampleCalibration() { return sampleData("calibration-tumble.truth-calibration.json"); }

void CliTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  std::replace(name.begin(), name.end(), '/', '_');
  dir_ = fs::temp_directory_path() /
         ("geste_cli_" + name + "_" + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(dir_);
  fs::create_directories(dir_ / "work");
}

void CliTest::TearDown() {
  if (!HasFailure()) fs::remove_all(dir_);  // kept on failure, to look at
}

Outcome CliTest::geste(std::initializer_list<std::string> args) const {
  return geste(std::vector<std::string>(args));
}

Outcome CliTest::geste(const std::vector<std::string>& args) const {
  std::string command = quote(GESTE_BINARY);
  // Appended piece by piece, not " " + quote(a): GCC 12 -Wrestrict false positive.
  for (const std::string& a : args) {
    command += ' ';
    command += quote(a);
  }
  const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
  command += " > ";
  command += quote(out.string());
  command += " 2> ";
  command += quote(err.string());
  command += " < /dev/null";
  const int raw = std::system(command.c_str());
  Outcome run;
  run.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  run.out = slurp(out);
  run.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

std::string CliTest::path(const std::string& name) const { return (dir_ / "work" / name).string(); }

std::vector<std::string> CliTest::files() const {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "work")) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string CliTest::read(const std::string& file) const {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file;
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void CliTest::write(const std::string& file, const std::string& text) const {
  std::ofstream(file, std::ios::binary) << text;
}

nlohmann::json parseJsonOut(const Outcome& run) {
  try {
    return nlohmann::json::parse(run.out);  // throws on anything after the object, too
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON object: " << e.what() << "\n" << run.out;
    return nullptr;
  }
}

bool hasFileLineColumn(const std::string& err, const std::string& file) {
  const std::regex line("^geste: (.+):([0-9]+):([0-9]+): .+$");
  for (const std::string& l : lines(err)) {
    std::smatch m;
    if (std::regex_match(l, m, line) && m[1].str().find(file) != std::string::npos &&
        std::stoul(m[2].str()) > 0 && std::stoul(m[3].str()) > 0) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string csvHeader(const std::string& text) {
  for (const std::string& l : lines(text)) {
    if (l.rfind("#", 0) != 0) return l;
  }
  return {};
}

}  // namespace geste::cli::testing
