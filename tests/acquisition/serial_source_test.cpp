// The serial-board source over a pseudo-terminal pair (posix_openpt): a fake board on the
// master side (its own thread) writes Geste frames — good ones, garbled ones, dropped ones,
// reordered ones, garbage between them — and the source reads the slave side as it would a
// /dev/ttyACM0. Checked: it learns the board's format at open(), resynchronises, delivers
// exactly the scans of the frames that arrived intact and in order with their own volts, counts
// every lost scan in a gap, drops late frames by the documented rule, and reports a hang-up as
// the device lost.

#include "acquisition/serial_source.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "acquisition/acquisition.h"

namespace geste::acq {
namespace {

using serial::encodeFrame;
using serial::Frame;
using serial::FrameHeader;

std::int32_t countOf(std::uint32_t counter, std::size_t channel) {
  return static_cast<std::int32_t>((counter * 7u + channel * 1013u) % 4096u);
}

std::vector<std::uint8_t> boardFrame(std::uint32_t first, std::uint8_t scans,
                                     std::uint32_t rate_mhz = 10000000) {
  FrameHeader h;
  h.bits = 12;
  h.channels = 7;
  h.scans = scans;
  h.first_scan = first;
  h.rate_mhz = rate_mhz;
  h.vref_uv = 3300000;
  std::vector<std::int32_t> counts;
  for (std::uint8_t s = 0; s < scans; ++s) {
    for (std::size_t c = 0; c < 7; ++c) counts.push_back(countOf(first + s, c));
  }
  return encodeFrame(h, counts);
}

// The board: a pseudo-terminal whose master side it writes. Before go() it repeats a hello
// frame (so open() can learn the format); after go() it writes the script once.
class FakeBoard {
 public:
  FakeBoard() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master_, 0);
    EXPECT_EQ(::grantpt(master_), 0);
    EXPECT_EQ(::unlockpt(master_), 0);
    path_ = ::ptsname(master_);
    // Hold the slave open and raw, so no line discipline touches bytes written before the
    // source opens it, and closing the source does not hang the pair up.
    slave_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
  }
  ~FakeBoard() {
    stopThread();
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
  }
  const std::string& path() const { return path_; }

  struct Step {
    std::vector<std::uint8_t> bytes;
    bool hangup = false;
  };
  std::vector<Step> script;

  void startHello() {
    thread_ = std::thread([this] {
      const auto hello = boardFrame(0, 10);
      std::uint32_t counter = 0;
      while (!go_.load() && !quit_.load()) {
        const auto f = boardFrame(counter, 10);
        counter += 10;
        writeAll(f);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      paused_.store(true);
      while (!released_.load() && !quit_.load())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      for (const Step& s : script) {
        if (quit_.load()) break;
        if (s.hangup) {
          // A pty's hang-up discards what the slave has not read yet: let the source read it.
          for (int i = 0; i < 2000 && !quit_.load(); ++i) {
            int queued = 0;
            if (::ioctl(slave_, TIOCINQ, &queued) != 0 || queued == 0) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          ::close(master_);
          master_ = -1;
          break;
        }
        writeAll(s.bytes);
      }
      done_.store(true);
    });
  }
  // Stops the hello frames and waits until the board is quiet.
  void pause() {
    go_.store(true);
    while (!paused_.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void release() { released_.store(true); }
  bool done() const { return done_.load(); }
  void stopThread() {
    quit_.store(true);
    go_.store(true);
    released_.store(true);
    if (thread_.joinable()) thread_.join();
  }

 private:
  void writeAll(const std::vector<std::uint8_t>& bytes) {
    std::size_t at = 0;
    while (at < bytes.size() && !quit_.load() && master_ >= 0) {
      const ssize_t n = ::write(master_, bytes.data() + at, bytes.size() - at);
      if (n > 0) {
        at += static_cast<std::size_t>(n);
      } else {
        pollfd p{master_, POLLOUT, 0};
        ::poll(&p, 1, 10);
      }
    }
  }
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  std::thread thread_;
  std::atomic<bool> go_{false}, paused_{false}, released_{false}, done_{false}, quit_{false};
};

struct StreamRun {
  std::map<std::uint64_t, std::vector<double>> scans;
  std::vector<std::uint64_t> order;
  std::vector<Event> events;
  std::optional<Event> final;
};

StreamRun readUntil(Source& source, const FakeBoard& board, std::size_t scans) {
  StreamRun run;
  Block block;
  Event event;
  int idle = 0;
  while (run.scans.size() < scans && idle < (board.done() ? 10 : 500)) {
    const ReadStatus s = source.read(block, event, std::chrono::milliseconds(20));
    if (s == ReadStatus::kTimeout) {
      ++idle;
      continue;
    }
    idle = 0;
    if (s == ReadStatus::kEvent) {
      if (isFinal(event.kind)) {
        run.final = event;
        break;
      }
      run.events.push_back(event);
      continue;
    }
    for (std::uint32_t i = 0; i < block.scans; ++i) {
      const std::uint64_t index = block.first_sample_index + i;
      if (!run.order.empty()) {
        EXPECT_GT(index, run.order.back());
      }
      run.order.push_back(index);
      run.scans[index] = std::vector<double>(block.volts.begin() + i * block.channels,
                                             block.volts.begin() + (i + 1) * block.channels);
    }
  }
  return run;
}

class SerialSourceTest : public ::testing::Test {
 protected:
  std::unique_ptr<SerialSource> openedSource() {
    board_.startHello();
    SerialSourceOptions o;
    o.port = board_.path();
    auto s = std::make_unique<SerialSource>(o);
    const Status ok = s->open();
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
    return s;
  }
  // Opens, configures with the board's defaults, quiets the hello frames, starts, then lets
  // the board play its script.
  std::unique_ptr<SerialSource> started() {
    auto s = openedSource();
    auto applied = s->configure(s->defaultConfig());
    EXPECT_TRUE(applied) << (applied ? "" : applied.error().message);
    board_.pause();
    EXPECT_TRUE(s->start());
    board_.release();
    return s;
  }
  FakeBoard board_;
};

constexpr std::uint32_t kScriptStart = 5000000;
const double kVpc = 3.3 / 4096.0;

void expectVolts(const StreamRun& run, std::uint32_t first_counter) {
  for (const auto& [index, volts] : run.scans) {
    const auto counter = static_cast<std::uint32_t>(first_counter + index);
    for (std::size_t c = 0; c < 7; ++c) {
      ASSERT_EQ(volts[c], static_cast<double>(countOf(counter, c)) * kVpc)
          << "scan " << index << " channel " << c;
    }
  }
}

TEST_F(SerialSourceTest, LearnsTheBoardsFormatAtOpen) {
  auto s = openedSource();
  ASSERT_TRUE(s->format());
  EXPECT_EQ(s->format()->channels, 7);
  EXPECT_EQ(s->format()->bits, 12);
  const AcquisitionConfig d = s->defaultConfig();
  EXPECT_DOUBLE_EQ(d.rate_hz, 10000.0);
  ASSERT_EQ(d.channels.size(), 7u);
  EXPECT_EQ(d.channels[0].name, "ax");
  EXPECT_EQ(d.channels[6].name, "vcc");
  EXPECT_EQ(s->device().physical_channels.size(), 7u);
  EXPECT_NE(s->device().description.find("12-bit unipolar"), std::string::npos);
  // Refusals: another rate, a channel the board does not send.
  AcquisitionConfig c = d;
  c.rate_hz = 200.0;
  auto e = s->configure(c);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("firmware sets the rate"), std::string::npos);
  c = d;
  c.channels[2].physical = "ch9";
  e = s->configure(c);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("ch0 to ch6"), std::string::npos);
  c = d;
  c.channels.resize(2);
  c.channels[0].physical = "ch6";
  auto ok = s->configure(c);
  ASSERT_TRUE(ok) << ok.error().message;
}

TEST_F(SerialSourceTest, GoodFramesArriveWhole) {
  for (std::uint32_t k = 0; k < 400; ++k)
    board_.script.push_back({boardFrame(kScriptStart + k * 10, 10), false});
  auto s = started();
  const StreamRun run = readUntil(*s, board_, 4000);
  ASSERT_FALSE(run.final);
  EXPECT_TRUE(run.events.empty());
  ASSERT_EQ(run.scans.size(), 4000u);
  EXPECT_EQ(run.order.front(), 0u);
  EXPECT_EQ(run.order.back(), 3999u);
  expectVolts(run, kScriptStart);
}

TEST_F(SerialSourceTest, GarbledDroppedReorderedAndGarbage) {
  // Frames of 10 scans: 0-4 good, 5 dropped, 6 garbled, garbage, 7-8 swapped, 9.. good.
  auto frame = [](std::uint32_t k) { return boardFrame(kScriptStart + k * 10, 10); };
  for (std::uint32_t k = 0; k < 5; ++k) board_.script.push_back({frame(k), false});
  auto garbled = frame(6);
  garbled[40] ^= 0x08;
  board_.script.push_back({garbled, false});
  board_.script.push_back({{0xA5, 0x5A, 0x00, 0x13, 0x37, 0xA5, 0x00, 0xFF}, false});
  board_.script.push_back({frame(8), false});
  board_.script.push_back({frame(7), false});
  for (std::uint32_t k = 9; k < 40; ++k) board_.script.push_back({frame(k), false});
  auto s = started();
  const StreamRun run = readUntil(*s, board_, 100000);
  ASSERT_FALSE(run.final);
  // Delivered: frames 0-4, 8, 9-39; lost: 5, 6, 7 (late) = 30 scans in one gap (50..79).
  std::set<std::uint64_t> expected;
  for (std::uint64_t k : {0, 1, 2, 3, 4, 8}) {
    for (std::uint64_t i = 0; i < 10; ++i) expected.insert(k * 10 + i);
  }
  for (std::uint64_t i = 90; i < 400; ++i) expected.insert(i);
  std::set<std::uint64_t> got(run.order.begin(), run.order.end());
  EXPECT_EQ(got, expected);
  expectVolts(run, kScriptStart);
  std::uint64_t gap = 0;
  int crc_warnings = 0, late = 0;
  for (const Event& e : run.events) {
    if (e.kind == EventKind::kGap) {
      gap += e.samples;
      EXPECT_EQ(e.sample_index, 50u);
    }
    if (e.kind == EventKind::kWarning && e.textView().find("bad CRC") != std::string_view::npos) {
      ++crc_warnings;
    }
    if (e.kind == EventKind::kWarning && e.textView().find("late") != std::string_view::npos)
      ++late;
  }
  EXPECT_EQ(gap, 30u);
  EXPECT_EQ(crc_warnings, 1);
  EXPECT_EQ(late, 1);
  EXPECT_EQ(s->sequencerStats().late_frames, 1u);
  EXPECT_GE(s->decoderStats().bad_crc, 1u);
}

TEST_F(SerialSourceTest, HangupIsTheDeviceLost) {
  for (std::uint32_t k = 0; k < 20; ++k)
    board_.script.push_back({boardFrame(kScriptStart + k * 10, 10), false});
  board_.script.push_back({{}, true});
  auto s = started();
  const StreamRun run = readUntil(*s, board_, 100000);
  ASSERT_TRUE(run.final);
  EXPECT_EQ(run.final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(run.scans.size(), 200u);
  Block b;
  Event e;
  EXPECT_EQ(s->read(b, e, std::chrono::milliseconds(5)), ReadStatus::kEvent);
  EXPECT_EQ(e.kind, EventKind::kDeviceLost);
}

TEST_F(SerialSourceTest, ThroughTheAcquisitionThread) {
  for (std::uint32_t k = 0; k < 300; ++k)
    board_.script.push_back({boardFrame(kScriptStart + k * 10, 10), false});
  board_.script.push_back({{}, true});
  board_.startHello();
  SerialSourceOptions o;
  o.port = board_.path();
  auto source = std::make_unique<SerialSource>(o);
  ASSERT_TRUE(source->open());
  const AcquisitionConfig config = source->defaultConfig();
  auto a = Acquisition::open(std::move(source), config);
  ASSERT_TRUE(a) << a.error().message;
  Consumer& c = (*a)->addConsumer("test");
  board_.pause();
  ASSERT_TRUE((*a)->start());
  board_.release();
  std::uint64_t scans = 0, next = 0;
  std::optional<Event> final;
  while (!final) {
    c.waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kBlock) {
            EXPECT_EQ(p.block.first_sample_index, next);
            next = p.block.endSampleIndex();
            scans += p.block.scans;
            EXPECT_EQ(
                p.block.at(0, 3),
                static_cast<double>(countOf(
                    kScriptStart + static_cast<std::uint32_t>(p.block.first_sample_index), 3)) *
                    kVpc);
          } else if (isFinal(p.event.kind)) {
            final = p.event;
          }
        },
        std::chrono::milliseconds(50));
    if (c.drained() && !final) final = (*a)->finalEvent();
  }
  (*a)->join();
  EXPECT_EQ(final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(scans, 3000u);
}

TEST(SerialSourceErrors, NoFramesMissingPortAndOptions) {
  // A port that sends only garbage: refused after the timeout, saying what to check.
  FakeBoard board;
  SerialSourceOptions o;
  o.port = board.path();
  o.first_frame_timeout_s = 0.2;
  SerialSource s(o);
  Status e = s.open();
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("no Geste serial frame within 0.2 s"), std::string::npos)
      << e.error().message;
  o.port = "/dev/ttyACM_geste_missing";
  SerialSource missing(o);
  e = missing.open();
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("no such port"), std::string::npos);
  o.port = "/dev/null";
  SerialSource not_tty(o);
  e = not_tty.open();
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("not a serial port"), std::string::npos);
  EXPECT_FALSE(serialOptionsFor("/dev/ttyACM0", {{"baud", "12345"}}));
  EXPECT_FALSE(serialOptionsFor("/dev/ttyACM0", {{"parity", "even"}}));
  EXPECT_TRUE(serialOptionsFor("/dev/ttyACM0", {{"baud", "115200"}}));
}

TEST(SerialPorts, ListingShowsOnlyWhatExists) {
  for (const SerialPortInfo& p : listSerialPorts()) {
    EXPECT_TRUE(std::filesystem::exists(p.path)) << p.path;
    if (!p.stable_path.empty()) {
      EXPECT_EQ(p.stable_path.rfind("/dev/serial/by-id/", 0), 0u);
    }
  }
}

}  // namespace
}  // namespace geste::acq
