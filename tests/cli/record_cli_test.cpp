// geste record through the built binary: a duration gives its samples and ends with
// "duration", a replay gives back the file's values, an existing path is refused (exit 1),
// Ctrl+C (SIGINT) ends the file cleanly (exit 0), progress goes to stderr, the device kinds
// this build lacks say so in one line (exit 1), an unplug ends the file with its reason, a
// gap drill lands in the sidecar, wrong usage is exit 2.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "cli_test_support.h"
#include "core/io/session_reader.h"

namespace geste::cli::testing {
namespace {

class RecordCli : public CliTest {
 protected:
  nlohmann::json sidecar(const std::string& session) const {
    return nlohmann::json::parse(read(session + ".meta.json"));
  }
};

TEST_F(RecordCli, ADurationGivesItsSamplesAndEndsWithDuration) {
  const std::string out = path("s.txt");
  const Outcome run = geste({"record", "--source", "simulator:lifting", "--rate", "500",
                             "--duration", "1.5", "--speed", "10", "-o", out});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty());  // stdout stays clean
  EXPECT_NE(run.err.find("geste: recording "), std::string::npos) << run.err;  // progress
  EXPECT_NE(run.err.find("end: duration"), std::string::npos) << run.err;
  const Outcome info = geste({"info", out, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  const nlohmann::json j = parseJsonOut(info);
  EXPECT_EQ(j["rows"], 750);
  EXPECT_EQ(j["sample_rate_hz"], 500.0);
  EXPECT_EQ(j["format"], "ni-text");
  EXPECT_EQ(j["channels"], nlohmann::json({"ax", "ay", "az", "hx", "hy", "hz", "vcc"}));
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"];
  const nlohmann::json side = sidecar(out);
  EXPECT_EQ(side["end_reason"], "duration");
  EXPECT_EQ(side["samples"], 750);
  EXPECT_EQ(side["dropped"], 0);
  EXPECT_EQ(side["source"], "simulator:lifting");
  EXPECT_EQ(side["rate_hz"], 500.0);
  EXPECT_EQ(files(), (std::vector<std::string>{"s.txt", "s.txt.meta.json"}));  // no temporary
}

TEST_F(RecordCli, AReplayGivesBackTheFilesValues) {
  const std::string original = sampleData("archery-draw.txt");
  for (const char* format : {"ni-text", "lvm"}) {
    const std::string out = path(std::string("replayed.") + (format[0] == 'l' ? "lvm" : "txt"));
    const Outcome run = geste({"record", "--source", "replay:" + original, "--speed", "0",
                               "--format", format, "-o", out, "--quiet"});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;  // --quiet
    EXPECT_EQ(sidecar(out)["end_reason"], "source-end");
    auto a = io::readSession(original);
    auto b = io::readSession(out);
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE(b.ok()) << b.error().toString();
    ASSERT_EQ(b->rows(), a->rows());
    ASSERT_EQ(b->channelNames(), a->channelNames());
    EXPECT_EQ(b->time.rateHz(), a->time.rateHz());
    for (std::size_t c = 0; c < a->channels.size(); ++c) {
      EXPECT_EQ(b->channels[c].values, a->channels[c].values) << format << " " << a->channels[c].name;
    }
  }
}

TEST_F(RecordCli, AnExistingSessionOrSidecarIsNeverOverwritten) {
  const std::string taken = path("taken.txt");
  write(taken, "keep me\n");
  const Outcome run = geste({"record", "--duration", "0.1", "--speed", "0", "-o", taken});
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("never overwrites"), std::string::npos) << run.err;
  EXPECT_EQ(read(taken), "keep me\n");
  const std::string other = path("other.txt");
  write(other + ".meta.json", "{}");
  const Outcome second = geste({"record", "--duration", "0.1", "--speed", "0", "-o", other});
  EXPECT_EQ(second.status, 1);
  EXPECT_FALSE(std::filesystem::exists(other));
  EXPECT_EQ(read(other + ".meta.json"), "{}");
}

TEST_F(RecordCli, CtrlCEndsTheFileCleanlyWithExitZero) {
  const std::string out = path("interrupted.txt");
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* err = std::freopen((dir_ / "stderr.log").c_str(), "w", stderr);
    (void)err;
    ::execl(GESTE_BINARY, GESTE_BINARY, "record", "--source", "simulator", "-o", out.c_str(),
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!std::filesystem::exists(out + ".meta.json") && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read((dir_ / "stderr.log").string());
  const nlohmann::json side = sidecar(out);
  EXPECT_EQ(side["end_reason"], "stopped");
  auto back = io::readSession(out);
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_TRUE(back->warnings.empty());
  EXPECT_GT(back->rows(), 20u);
  EXPECT_EQ(side["samples"], back->rows());
}

TEST_F(RecordCli, AnUnplugEndsTheFileWithTheReason) {
  const std::string out = path("unplugged.txt");
  const Outcome run = geste({"record", "--source", "simulator", "--source-option", "unplug=0.5",
                             "--speed", "10", "-o", out});
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("device-lost"), std::string::npos) << run.err;
  const nlohmann::json side = sidecar(out);
  EXPECT_EQ(side["end_reason"], "device-lost");
  EXPECT_FALSE(side["end_message"].is_null());
  const Outcome info = geste({"info", out, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(parseJsonOut(info)["rows"], 100);
}

TEST_F(RecordCli, GapsLandInTheSidecarWithTheirTime) {
  const std::string out = path("gappy.txt");
  const Outcome run = geste({"record", "--source", "simulator", "--source-option", "gap=0.2:10",
                             "--duration", "1", "--speed", "0", "-o", out});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("gap"), std::string::npos) << run.err;  // the warning line
  const nlohmann::json side = sidecar(out);
  ASSERT_EQ(side["gaps"].size(), 1u);
  EXPECT_DOUBLE_EQ(side["gaps"][0]["time_s"].get<double>(), 0.2);
  EXPECT_EQ(side["gaps"][0]["samples"], 10);
  EXPECT_EQ(side["dropped"], 10);
  EXPECT_EQ(side["samples"], 190);
  const Outcome info = geste({"info", out, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(parseJsonOut(info)["rows"], 190);
}

TEST_F(RecordCli, ALvmNameRecordsLvmUnlessToldOtherwise) {
  const std::string out = path("by-name.lvm");
  const Outcome run = geste({"record", "--duration", "0.2", "--speed", "0", "-o", out, "-q"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(read(out).rfind("LabVIEW Measurement", 0), 0u);
  EXPECT_EQ(sidecar(out)["session_format"], "lvm");
  const Outcome info = geste({"info", out, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(parseJsonOut(info)["format"], "lvm");
  EXPECT_EQ(parseJsonOut(info)["rows"], 40);
  const Outcome clash = geste({"record", "--format", "ni-text", "-o", path("clash.lvm")});
  EXPECT_EQ(clash.status, 2);
  EXPECT_FALSE(std::filesystem::exists(path("clash.lvm")));
}

TEST_F(RecordCli, WrongUsageIsExitTwo) {
  EXPECT_EQ(geste({"record", "--source", "oscilloscope", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(geste({"record", "--source", "simulator"}).status, 2);  // no -o
  EXPECT_EQ(geste({"record", "--format", "tdms", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(geste({"record", "--speed", "-1", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(geste({"record", "--source", "simulator:nope", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(geste({"record", "--source-option", "unplug", "-o", path("x.txt")}).status, 2);
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace geste::cli::testing
