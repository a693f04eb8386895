// The --source registry: parsing KIND[:ARGUMENT], the built-in kinds, what an unknown or an
// unavailable kind says, factories replaced by kind, the simulator's and replay's options.

#include "acquisition/source_registry.h"

#include <gtest/gtest.h>

#include "acquisition/simulator_source.h"

namespace geste::acq {
namespace {

TEST(SourceRequest, ParsesKindAndArgumentAtTheFirstColon) {
  auto a = SourceRequest::parse("simulator");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->kind, "simulator");
  EXPECT_EQ(a->argument, "");
  auto b = SourceRequest::parse("replay:C:/data/s.txt");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->kind, "replay");
  EXPECT_EQ(b->argument, "C:/data/s.txt");
  EXPECT_EQ(b->text(), "replay:C:/data/s.txt");
  auto c = SourceRequest::parse(":x");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::kUsage);
  EXPECT_FALSE(SourceRequest::parse("").ok());
}

TEST(SourceRegistry, BuiltinKnowsEverySourceWord) {
  const SourceRegistry& r = SourceRegistry::builtin();
  for (const char* kind : {"simulator", "replay", "labjack", "nidaqmx", "serial"}) {
    EXPECT_NE(r.find(kind), nullptr) << kind;
  }
  EXPECT_EQ(r.find("oscilloscope"), nullptr);
}

TEST(SourceRegistry, AnUnknownKindIsAUsageErrorNamingTheKnownOnes) {
  SourceRequest q;
  q.kind = "oscilloscope";
  auto s = SourceRegistry::builtin().create(q);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_NE(s.error().message.find("simulator[:SCENARIO]"), std::string::npos);
  EXPECT_NE(s.error().message.find("replay:FILE"), std::string::npos);
}

TEST(SourceRegistry, DevicesThatAreNotThereSayWhatIsMissingInOneLine) {
  // No USB device, NI-DAQmx or serial board on this machine: each kind says, in one line, what
  // is missing and how to get it, as an input error (exit status 1), not a usage one.
  auto opened = [](const char* kind, const char* argument) -> Status {
    SourceRequest q;
    q.kind = kind;
    q.argument = argument;
    auto s = SourceRegistry::builtin().create(q);
    if (!s) return s.error();
    return (*s)->open();
  };
  const Status labjack = opened("labjack", "");
  ASSERT_FALSE(labjack.ok());
  EXPECT_TRUE(labjack.error().message.rfind("no LabJack U6 found (USB 0cd5:0006)", 0) == 0 ||
              labjack.error().message.find("libusb") != std::string::npos)
      << labjack.error().message;
  const Status serial = opened("serial", "/dev/ttyUSB_geste_absent");
  ASSERT_FALSE(serial.ok());
  EXPECT_NE(serial.error().message.find("no such port"), std::string::npos);
  const Status nidaqmx = opened("nidaqmx", "Dev1");
  ASSERT_FALSE(nidaqmx.ok());
  EXPECT_NE(nidaqmx.error().message.find("NI"), std::string::npos);
  for (const Status* s : {&labjack, &serial, &nidaqmx}) {
    EXPECT_NE(s->error().kind, ErrorKind::kUsage) << s->error().message;
    EXPECT_EQ(s->error().message.find('\n'), std::string::npos) << s->error().message;
  }
  // Wrong arguments are usage errors before any device is touched.
  SourceRequest bad;
  bad.kind = "labjack";
  bad.argument = "12ab";
  EXPECT_EQ(SourceRegistry::builtin().create(bad).error().kind, ErrorKind::kUsage);
  bad.kind = "nidaqmx";
  bad.argument = "";
  EXPECT_EQ(SourceRegistry::builtin().create(bad).error().kind, ErrorKind::kUsage);
}

TEST(SourceRegistry, ReplayNeedsAFileAndTheSimulatorAKnownScenario) {
  SourceRequest replay;
  replay.kind = "replay";
  auto r = SourceRegistry::builtin().create(replay);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  SourceRequest sim;
  sim.kind = "simulator";
  sim.argument = "trampoline";
  auto s = SourceRegistry::builtin().create(sim);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::kUsage);
  EXPECT_NE(s.error().message.find("archery"), std::string::npos);  // the known ones
  sim.argument = "archery";
  auto ok = SourceRegistry::builtin().create(sim);
  ASSERT_TRUE(ok.ok()) << ok.error().toString();
  EXPECT_EQ((*ok)->kind(), "simulator");
  EXPECT_EQ((*ok)->device().id, "archery");
}

TEST(SourceRegistry, AddReplacesAFactoryOfTheSameKind) {
  SourceRegistry r;
  registerBuiltinSources(r);
  const std::size_t n = r.factories().size();
  SourceFactory f = *r.find("labjack");
  f.description = "the real driver";
  f.available = [] { return Status{}; };
  r.add(f);
  EXPECT_EQ(r.factories().size(), n);
  EXPECT_EQ(r.find("labjack")->description, "the real driver");
}

TEST(SimulatorOptions, KeysAreParsedAndUnknownOnesRefused) {
  SimulatorSourceOptions o;
  ASSERT_TRUE(applySimulatorOptions({{"seed", "7"},
                                     {"unplug", "2.5"},
                                     {"gap", "1:40"},
                                     {"gap", "3.5:2"},
                                     {"no_noise", "1"},
                                     {"duration", "30"}},
                                    o)
                  .ok());
  EXPECT_EQ(o.scenario.seed, 7u);
  ASSERT_TRUE(o.unplug_at_s.has_value());
  EXPECT_EQ(*o.unplug_at_s, 2.5);
  ASSERT_EQ(o.gaps.size(), 2u);
  EXPECT_EQ(o.gaps[0].at_s, 1.0);
  EXPECT_EQ(o.gaps[0].samples, 40u);
  EXPECT_FALSE(o.scenario.chain.noise);
  EXPECT_EQ(*o.scenario.duration_s, 30.0);
  SimulatorSourceOptions bad;
  EXPECT_FALSE(applySimulatorOptions({{"colour", "red"}}, bad).ok());
  EXPECT_FALSE(applySimulatorOptions({{"gap", "12"}}, bad).ok());
  EXPECT_FALSE(applySimulatorOptions({{"unplug", "soon"}}, bad).ok());
  SimulatorSourceOptions unordered;
  EXPECT_FALSE(applySimulatorOptions({{"gap", "3:1"}, {"gap", "1:1"}}, unordered).ok());
}

}  // namespace
}  // namespace geste::acq
