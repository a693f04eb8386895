// The recorder against the readers (io::readSession is the independent check of every file it
// writes): values and times back to the printed precision, both formats and both NI variants,
// the sidecar's contract keys in order, gaps with their time, size and cause, the duration
// limit, never overwriting, rows handed to the OS on time, no row across a page boundary, a
// recorder dropped without finish() still ending its files.

#include "acquisition/recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <thread>

#include "acquisition_test_support.h"
#include "core/io/session_reader.h"

namespace geste::acq {
namespace {

using testing::TempDir;

class Recorder_ : public TempDir {};

RecordingInfo info(std::size_t channels = 7, double rate_hz = 200.0) {
  RecordingInfo i;
  i.source = "scripted";
  i.device.model = "scripted test source";
  i.device.serial_number = "T-1";
  static const char* names[] = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
  for (std::size_t c = 0; c < channels; ++c) {
    i.channels.push_back(c < 7 ? names[c] : "c" + std::to_string(c));
  }
  i.rate_hz = rate_hz;
  i.start_utc = std::chrono::system_clock::now();
  return i;
}

// Block k of `scans` scans from sample `first`, values random volts of 7 decimals' worth.
Block block(std::uint64_t sequence, std::uint64_t first, std::uint32_t scans, std::size_t channels,
            std::mt19937& prng) {
  std::uniform_real_distribution<double> volts(0.0, 5.0);
  Block b;
  b.sequence = sequence;
  b.first_sample_index = first;
  b.scans = scans;
  b.channels = static_cast<std::uint32_t>(channels);
  if (b.values() > kBlockCapacityValues) {  // a test mistake: it would write past the block
    ADD_FAILURE() << scans << " scans of " << channels << " channels do not fit a Block";
    b.scans = static_cast<std::uint32_t>(Block::maxScans(channels));
  }
  for (std::size_t v = 0; v < b.values(); ++v) b.volts[v] = volts(prng);
  return b;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST_F(Recorder_, WhatItWritesReadsBackInEveryFormat) {
  struct Case {
    SessionFormat format;
    io::NiTextVariant variant;
    const char* name;
  };
  for (const Case& k : {Case{SessionFormat::kNiText, io::NiTextVariant::kEnglish, "en.txt"},
                        Case{SessionFormat::kNiText, io::NiTextVariant::kFrench, "fr.txt"},
                        Case{SessionFormat::kLvm, io::NiTextVariant::kEnglish, "s.lvm"}}) {
    RecorderOptions o;
    o.format = k.format;
    o.variant = k.variant;
    auto r = Recorder::create(path(k.name), info(), o);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    std::mt19937 prng(42);
    std::vector<Block> blocks;
    std::uint64_t next = 0;
    for (std::uint64_t seq = 0; seq < 40; ++seq) {
      blocks.push_back(block(seq, next, 1 + prng() % 50, 7, prng));
      next = blocks.back().endSampleIndex();
      ASSERT_TRUE((*r)->append(blocks.back()).ok());
      ASSERT_TRUE((*r)->tick().ok());
    }
    ASSERT_TRUE((*r)->finish(EndReason::kStopped).ok());
    auto back = io::readSession(path(k.name));
    ASSERT_TRUE(back.ok()) << k.name << ": " << back.error().toString();
    EXPECT_TRUE(back->warnings.empty()) << k.name << ": " << back->warnings.front();
    EXPECT_EQ(back->format, k.format == SessionFormat::kLvm ? "lvm" : "ni-text");
    ASSERT_EQ(back->rows(), next) << k.name;
    ASSERT_TRUE(back->time.rateHz().has_value());
    EXPECT_DOUBLE_EQ(*back->time.rateHz(), 200.0);
    EXPECT_EQ(back->time.startS(), 0.0);
    ASSERT_EQ(back->channelNames(), info().channels);
    for (const Block& b : blocks) {
      for (std::uint32_t s = 0; s < b.scans; ++s) {
        for (std::size_t c = 0; c < 7; ++c) {
          ASSERT_NEAR(back->channels[c].values[b.first_sample_index + s], b.at(s, c), 0.5e-7 + 1e-15);
        }
      }
    }
    EXPECT_EQ((*r)->samples(), next);
  }
}

TEST_F(Recorder_, TheSidecarHasTheContractsKeysInOrderAndEndsWithTheReason) {
  RecordingInfo i = info();
  i.calibration = nlohmann::ordered_json{{"format", "geste-calibration"}, {"vcc", 5.0}};
  i.calibration_file = "cal.json";
  auto r = Recorder::create(path("s.txt"), i, {});
  ASSERT_TRUE(r.ok());
  nlohmann::json side = readJson(path("s.txt.meta.json"));
  const char* contract[] = {"source", "device", "rate_hz", "channels", "start_utc",
                            "samples", "dropped", "gaps", "end_reason", "software"};
  std::ifstream in(path("s.txt.meta.json"));
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(in);  // as in the file
  std::size_t k = 0;
  for (auto it = ordered.begin(); k < std::size(contract); ++it, ++k) {
    ASSERT_NE(it, ordered.end());
    EXPECT_EQ(it.key(), contract[k]);
  }
  EXPECT_TRUE(side["end_reason"].is_null());  // while recording
  EXPECT_EQ(side["samples"], 0);
  EXPECT_EQ(side["serial_number"], "T-1");
  EXPECT_EQ(side["calibration"]["vcc"], 5.0);
  EXPECT_EQ(side["calibration_file"], "cal.json");
  EXPECT_EQ(side["session_format"], "ni-text");
  const std::string utc = side["start_utc"];
  ASSERT_EQ(utc.size(), 24u);  // YYYY-MM-DDTHH:MM:SS.mmmZ
  EXPECT_EQ(utc[10], 'T');
  EXPECT_EQ(utc.back(), 'Z');
  EXPECT_EQ(side["software"].get<std::string>().rfind("geste ", 0), 0u);
  std::mt19937 prng(1);
  ASSERT_TRUE((*r)->append(block(0, 0, 10, 7, prng)).ok());
  ASSERT_TRUE((*r)->finish(EndReason::kDeviceLost, "unplugged").ok());
  side = readJson(path("s.txt.meta.json"));
  EXPECT_EQ(side["end_reason"], "device-lost");
  EXPECT_EQ(side["end_message"], "unplugged");
  EXPECT_EQ(side["samples"], 10);
  EXPECT_FALSE(side["end_utc"].is_null());
  EXPECT_TRUE((*r)->finish(EndReason::kStopped).ok());  // idempotent: the first end stays
  EXPECT_EQ(readJson(path("s.txt.meta.json"))["end_reason"], "device-lost");
}

TEST_F(Recorder_, NeverOverwritesTheSessionOrTheSidecar) {
  {
    std::ofstream(path("taken.txt")) << "precious";
    auto r = Recorder::create(path("taken.txt"), info(), {});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kIo);
    EXPECT_NE(r.error().message.find("never overwrites"), std::string::npos);
    EXPECT_EQ(slurp(path("taken.txt")), "precious");
    EXPECT_FALSE(std::filesystem::exists(path("taken.txt.meta.json")));
  }
  {
    std::ofstream(path("other.txt.meta.json")) << "{}";
    auto r = Recorder::create(path("other.txt"), info(), {});
    ASSERT_FALSE(r.ok());
    EXPECT_FALSE(std::filesystem::exists(path("other.txt")));  // nothing left behind
    EXPECT_EQ(slurp(path("other.txt.meta.json")), "{}");
  }
  auto nowhere = Recorder::create(path("no/such/folder/s.txt"), info(), {});
  ASSERT_FALSE(nowhere.ok());
  EXPECT_EQ(nowhere.error().kind, ErrorKind::kIo);
}

TEST_F(Recorder_, GapsKeepTheirTimeSizeAndCauseAndTheRowsTheirTrueTimes) {
  auto r = Recorder::create(path("g.txt"), info(), {});
  ASSERT_TRUE(r.ok());
  std::mt19937 prng(3);
  ASSERT_TRUE((*r)->append(block(0, 0, 50, 7, prng)).ok());
  ASSERT_TRUE((*r)->append(block(1, 50, 50, 7, prng)).ok());
  ASSERT_TRUE((*r)->append(block(2, 130, 70, 7, prng)).ok());   // device lost 100..129
  ASSERT_TRUE((*r)->append(block(4, 250, 50, 7, prng)).ok());   // block 3 overran: 200..249
  Block nan = block(5, 300, 10, 7, prng);
  nan.at(4, 2) = std::nan("");
  ASSERT_TRUE((*r)->append(nan).ok());  // sample 304 left out
  ASSERT_TRUE((*r)->finish(EndReason::kStopped).ok());
  ASSERT_EQ((*r)->gaps().size(), 3u);
  const nlohmann::json side = readJson(path("g.txt.meta.json"));
  ASSERT_EQ(side["gaps"].size(), 3u);
  EXPECT_DOUBLE_EQ(side["gaps"][0]["time_s"].get<double>(), 0.5);
  EXPECT_EQ(side["gaps"][0]["samples"], 30);
  EXPECT_EQ(side["gaps"][0]["cause"], "device");
  EXPECT_DOUBLE_EQ(side["gaps"][1]["time_s"].get<double>(), 1.0);
  EXPECT_EQ(side["gaps"][1]["samples"], 50);
  EXPECT_EQ(side["gaps"][1]["cause"], "overrun");
  EXPECT_DOUBLE_EQ(side["gaps"][2]["time_s"].get<double>(), 1.52);
  EXPECT_EQ(side["gaps"][2]["samples"], 1);
  EXPECT_EQ(side["dropped"], 81);
  EXPECT_EQ(side["samples"], 100 + 70 + 50 + 9);
  EXPECT_FALSE(side["warnings"].empty());
  auto back = io::readSession(path("g.txt"));
  ASSERT_TRUE(back.ok()) << back.error().toString();
  ASSERT_EQ(back->rows(), 229u);
  EXPECT_FALSE(back->time.isUniform());  // the holes are in the time column too
  EXPECT_NEAR(back->time.at(99), 0.495, 1e-9);
  EXPECT_NEAR(back->time.at(100), 0.65, 1e-9);
  EXPECT_NEAR(back->time.at(170), 1.25, 1e-9);
}

TEST_F(Recorder_, TheDurationLimitEndsOnItsSample) {
  RecorderOptions o;
  o.end_sample_index = 250;
  auto r = Recorder::create(path("d.txt"), info(), o);
  ASSERT_TRUE(r.ok());
  std::mt19937 prng(4);
  std::uint64_t next = 0;
  for (std::uint64_t seq = 0; !(*r)->complete(); ++seq) {
    ASSERT_LT(seq, 100u);
    ASSERT_TRUE((*r)->append(block(seq, next, 33, 7, prng)).ok());
    next += 33;
  }
  ASSERT_TRUE((*r)->append(block(99, next, 33, 7, prng)).ok());  // ignored once complete
  ASSERT_TRUE((*r)->finish(EndReason::kDuration).ok());
  auto back = io::readSession(path("d.txt"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->rows(), 250u);
  EXPECT_EQ(readJson(path("d.txt.meta.json"))["end_reason"], "duration");
}

TEST_F(Recorder_, RowsReachTheFileWithinTheFlushIntervalButForTheLastOne) {
  RecorderOptions o;
  o.flush_interval_s = 0.02;
  auto r = Recorder::create(path("f.txt"), info(), o);
  ASSERT_TRUE(r.ok());
  const std::size_t header = slurp(path("f.txt")).size();
  std::mt19937 prng(5);
  ASSERT_TRUE((*r)->append(block(0, 0, 20, 7, prng)).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ASSERT_TRUE((*r)->tick().ok());
  const std::string on_disk = slurp(path("f.txt"));  // what another process sees now
  const std::size_t rows = static_cast<std::size_t>(
      std::count(on_disk.begin() + static_cast<std::ptrdiff_t>(header), on_disk.end(), '\n'));
  EXPECT_EQ(rows, 19u);  // the last row waits for the next (it may need padding)
  EXPECT_EQ(on_disk.back(), '\n');
}

TEST_F(Recorder_, NoRowStraddlesAPageBoundary) {
  const long page = ::sysconf(_SC_PAGESIZE);
  ASSERT_GT(page, 0);
  for (SessionFormat format : {SessionFormat::kNiText, SessionFormat::kLvm}) {
    for (io::NiTextVariant variant : {io::NiTextVariant::kEnglish, io::NiTextVariant::kFrench}) {
      if (format == SessionFormat::kLvm && variant == io::NiTextVariant::kFrench) continue;
      RecorderOptions o;
      o.format = format;
      o.variant = variant;
      const std::string name = std::string(format == SessionFormat::kLvm ? "p.lvm" : "p.txt") +
                               (variant == io::NiTextVariant::kFrench ? ".fr" : "");
      auto r = Recorder::create(path(name), info(), o);
      ASSERT_TRUE(r.ok());
      std::mt19937 prng(6);
      std::uint64_t next = 0;
      for (std::uint64_t seq = 0; seq < 300; ++seq) {
        ASSERT_TRUE((*r)->append(block(seq, next, 1 + prng() % 40, 7, prng)).ok());
        next = (*r)->samples();
        if (seq % 7 == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          ASSERT_TRUE((*r)->tick().ok());
        }
      }
      ASSERT_TRUE((*r)->finish(EndReason::kStopped).ok());
      const std::string bytes = slurp(path(name));
      ASSERT_GT(bytes.size(), static_cast<std::size_t>(10 * page));
      for (std::size_t at = static_cast<std::size_t>(page); at < bytes.size();
           at += static_cast<std::size_t>(page)) {
        ASSERT_EQ(bytes[at - 1], '\n') << name << ": page boundary at byte " << at;
      }
      auto back = io::readSession(path(name));  // the padding is read as blanks
      ASSERT_TRUE(back.ok()) << back.error().toString();
      EXPECT_TRUE(back->warnings.empty()) << back->warnings.front();
      EXPECT_EQ(back->rows(), next);
    }
  }
}

TEST_F(Recorder_, EventsAreKeptAndADroppedRecorderStillEndsItsFiles) {
  {
    auto r = Recorder::create(path("e.txt"), info(), {});
    ASSERT_TRUE(r.ok());
    std::mt19937 prng(7);
    ASSERT_TRUE((*r)->append(block(0, 0, 40, 7, prng)).ok());
    (*r)->note(Event::make(EventKind::kOverflow, 20, "device buffer overflow", 0, 55));
  }  // no finish()
  const nlohmann::json side = readJson(path("e.txt.meta.json"));
  EXPECT_EQ(side["end_reason"], "error");
  ASSERT_EQ(side["events"].size(), 1u);
  EXPECT_EQ(side["events"][0]["kind"], "overflow");
  EXPECT_DOUBLE_EQ(side["events"][0]["time_s"].get<double>(), 0.1);
  EXPECT_EQ(side["events"][0]["device_code"], 55);
  auto back = io::readSession(path("e.txt"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->rows(), 40u);
}

}  // namespace
}  // namespace geste::acq
