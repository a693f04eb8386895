// --skip-bad-rows through the binary: a sample session damaged on two known lines is refused
// without the flag and read with it, the two rows left out, counted in info --json and
// announced on stderr by every command that reads a session.

#include <fstream>
#include <sstream>

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

using SkipBadRowsCli = CliTest;

// static-poses.txt with line 2000 given a cell that is not a number and line 5000 a cell
// short; returns the damaged file's path.
std::string damagedSample(const CliTest& test, const std::string& path) {
  std::ifstream in(sampleData("static-poses.txt"), std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  std::vector<std::string> text = lines(all.str());
  EXPECT_GT(text.size(), 5000u);
  text[1999].replace(text[1999].rfind('\t') + 1, std::string::npos, "1.2x3");
  text[4999].erase(text[4999].rfind('\t'));
  std::string out;
  for (const std::string& l : text) out += l + "\n";
  std::ofstream(path, std::ios::binary) << out;
  (void)test;
  return path;
}

TEST_F(SkipBadRowsCli, RefusedWithoutTheFlagReadWithIt) {
  const std::string bad = damagedSample(*this, path("damaged.txt"));
  const Outcome refused = geste({"info", bad, "--json"});
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("damaged.txt:2000:"), std::string::npos) << refused.err;

  const Outcome r = geste({"info", bad, "--json", "--skip-bad-rows"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parseJsonOut(r);
  EXPECT_EQ(j["skipped_rows"], 2);
  EXPECT_EQ(j["rows"], 10800 - 2);
  // The time column is kept: the two gaps make it irregular.
  EXPECT_TRUE(j["sample_rate_hz"].is_null());
  std::string warnings;
  for (const auto& w : j["warnings"]) warnings += w.get<std::string>() + "\n";
  EXPECT_NE(warnings.find("damaged.txt:2000:"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("damaged.txt:5000:"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("2 damaged rows left out (--skip-bad-rows)"), std::string::npos)
      << warnings;
  EXPECT_NE(r.err.find("geste: warning: "), std::string::npos) << r.err;

  const Outcome clean = geste({"info", sampleData("static-poses.txt"), "--json"});
  ASSERT_EQ(clean.status, 0);
  EXPECT_EQ(parseJsonOut(clean)["skipped_rows"], 0);
}

TEST_F(SkipBadRowsCli, EveryCommandThatReadsASessionTakesItAndSaysSo) {
  const std::string bad = damagedSample(*this, path("damaged.txt"));
  const Outcome f = geste({"filter", bad, "--lowpass", "5", "-o", path("f.csv")});
  EXPECT_EQ(f.status, 1) << f.err;
  const Outcome r =
      geste({"filter", bad, "--lowpass", "5", "--skip-bad-rows", "--rate", "200", "-o",
             path("f.csv")});
  // filter refuses an irregular time column; the rows were read, and it says which.
  const Outcome a = geste({"attitude", bad, "--calibration", sampleCalibration(),
                           "--skip-bad-rows", "-o", path("a.csv")});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.err.find("geste: warning: "), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("damaged.txt:5000:"), std::string::npos) << a.err;
  std::size_t data_rows = 0;
  for (const std::string& l : lines(read(path("a.csv")))) data_rows += !l.empty() && l[0] != '#';
  EXPECT_EQ(data_rows, 1 + 10800 - 2);  // the names row, then one row per kept sample
  EXPECT_NE(r.err.find("damaged.txt:2000:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace geste::cli::testing
