// geste record with the device sources on a machine that has none of them: exit 1 and one line
// saying what is missing and how to get it, nothing written; --list-sources shows each kind and
// why it is not available; and NI-DAQmx is not taken from the working directory even when
// LD_LIBRARY_PATH points there and a libnidaqmx.so (the tests' fake, which would serve Dev1)
// sits in it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "cli_test_support.h"

namespace geste::cli::testing {
namespace {

namespace fs = std::filesystem;
using RecordDevicesCli = CliTest;

TEST_F(RecordDevicesCli, MissingDevicesAreExitOneWithOneLine) {
  struct Case {
    const char* source;
    const char* says;
  };
  // libusb may not start at all in a container without /dev/bus/usb: it then says so.
  const Case cases[] = {{"labjack", "LabJack U6"},
                        {"labjack:360012345", "LabJack U6"},
                        {"serial:/dev/ttyACM_geste_absent", "no such port"}};
  for (const Case& c : cases) {
    const std::string out = path("dev.txt");
    const Outcome run = geste({"record", "--source", c.source, "-o", out});
    EXPECT_EQ(run.status, 1) << c.source << ": " << run.err;
    ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_TRUE(run.err.find(c.says) != std::string::npos ||
                run.err.find("libusb") != std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".meta.json"));
  }
  const Outcome labjack = geste({"record", "--source", "labjack", "-o", path("u6.txt")});
  if (labjack.err.find("libusb") == std::string::npos) {
    EXPECT_EQ(labjack.err,
              "geste: no LabJack U6 found (USB 0cd5:0006): is it plugged in and the udev rule "
              "installed?\n");
  }
  EXPECT_EQ(geste({"record", "--source", "nidaqmx", "-o", path("x.txt")}).status, 2);  // no DEVICE
  EXPECT_EQ(geste({"record", "--source", "labjack:abc", "-o", path("x.txt")}).status, 2);
  EXPECT_EQ(
      geste({"record", "--source", "labjack", "--source-option", "gain=3", "-o", path("x.txt")})
          .status,
      2);
}

TEST_F(RecordDevicesCli, NiDaqmxNeverFromTheWorkingDirectory) {
  const fs::path here = fs::path(path("")).parent_path() / "ni";
  fs::create_directories(here);
  fs::copy_file(FAKE_NIDAQMX_PATH, here / "libnidaqmx.so");
  const fs::path before = fs::current_path();
  const char* old = std::getenv("LD_LIBRARY_PATH");
  const std::string saved = old ? old : "";
  fs::current_path(here);
  ::setenv("LD_LIBRARY_PATH", ".", 1);
  const Outcome run = geste({"record", "--source", "nidaqmx:Dev1", "-o", path("ni.txt")});
  const Outcome list = geste({"record", "--list-sources"});
  fs::current_path(before);
  if (old) {
    ::setenv("LD_LIBRARY_PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("LD_LIBRARY_PATH");
  }
  if (run.err.find("NI-DAQmx is not installed") == std::string::npos) {
    GTEST_SKIP() << "a system NI-DAQmx is installed here: " << run.err;
  }
  EXPECT_EQ(run.status, 1);
  ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("install NI-DAQmx for Linux from ni.com"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("ni.txt")));
  EXPECT_EQ(list.status, 0);
  EXPECT_NE(list.out.find("nidaqmx:DEVICE"), std::string::npos);
  EXPECT_NE(list.out.find("not available: NI-DAQmx is not installed"), std::string::npos)
      << list.out;
  EXPECT_EQ(list.out.find("USB-6259"), std::string::npos);  // the fake's device: not loaded
}

TEST_F(RecordDevicesCli, ListSourcesShowsEveryKind) {
  const Outcome list = geste({"record", "--list-sources"});
  ASSERT_EQ(list.status, 0) << list.err;
  for (const char* usage : {"simulator[:SCENARIO]", "replay:FILE", "labjack[:SERIAL]",
                            "nidaqmx:DEVICE", "serial:PORT"}) {
    EXPECT_NE(list.out.find(usage), std::string::npos) << usage;
  }
}

}  // namespace
}  // namespace geste::cli::testing
