// The crash guarantee, on the real `geste record` (GESTE_BINARY): the process is SIGKILLed
// after a random delay (seeded) while it records the paced simulator at 1 kHz; the file must
// then open in the readers (whole rows only), the sidecar must be whole JSON with end_reason
// still null, and the samples missing from the file must be at most 100 ms' worth: the
// simulator paces sample n at start_utc + n / rate, so at the kill the device had made
// (kill − start_utc) · rate samples.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "acquisition_test_support.h"
#include "core/io/session_reader.h"

namespace geste::acq {
namespace {

using testing::TempDir;

class RecordKill : public TempDir {};

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stderr);
    (void)out;
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

// "YYYY-MM-DDTHH:MM:SS.mmmZ" -> system_clock.
std::chrono::system_clock::time_point parseUtc(const std::string& text) {
  std::tm tm{};
  int ms = 0;
  std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
              &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms);
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return std::chrono::system_clock::from_time_t(timegm(&tm)) + std::chrono::milliseconds(ms);
}

TEST_F(RecordKill, AKilledRecordingOpensAndLosesAtMost100Ms) {
  constexpr double kRate = 1000.0;
  std::mt19937 prng(42);
  std::uniform_int_distribution<int> delay_ms(400, 1500);
  for (int run = 0; run < 3; ++run) {
    const std::string session = path("killed" + std::to_string(run) + ".txt");
    const pid_t pid = spawn({GESTE_BINARY, "record", "--source", "simulator:archery", "--rate",
                             "1000", "-o", session},
                            path("stderr" + std::to_string(run) + ".txt"));
    ASSERT_GT(pid, 0);
    // The recording has begun once its sidecar exists (written before any row).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!std::filesystem::exists(session + ".meta.json") &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(std::filesystem::exists(session + ".meta.json"));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(prng)));
    const auto killed_at = std::chrono::system_clock::now();
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));

    std::ifstream side_in(session + ".meta.json");
    const nlohmann::json side = nlohmann::json::parse(side_in);  // whole: replaced atomically
    EXPECT_TRUE(side["end_reason"].is_null());  // how a reader knows it was interrupted
    auto back = io::readSession(session);
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_TRUE(back->warnings.empty()) << back->warnings.front();  // no cut row either
    const double made = std::chrono::duration<double>(killed_at - parseUtc(side["start_utc"])).count() * kRate;
    const double lost = made - static_cast<double>(back->rows());
    std::printf("run %d: killed after %.0f samples made, %zu in the file: %.1f ms lost\n", run,
                made, back->rows(), lost / kRate * 1e3);
    EXPECT_GT(back->rows(), 100u);
    EXPECT_LE(lost, 0.1 * kRate) << "more than 100 ms lost";
    // And it is the recorder's data: 1 kHz from 0, the first rows not overwritten.
    EXPECT_DOUBLE_EQ(back->time.at(0), 0.0);
    EXPECT_NEAR(*back->time.rateHz(), kRate, 1e-9);
  }
}

}  // namespace
}  // namespace geste::acq
