// The LabJack U6 source over a fake U6 (fake_u6.h) at its lowest boundary, the USB transport:
// identification, the calibration read from the device's flash and used (volts within a count
// of the simulator's, and visibly different from nominal constants), the StreamConfig it sends,
// and each failure a real stream has — a corrupt checksum, a packet the host never gets, a short
// read, auto-recovery, a scan overlap, a fatal errorcode, an unplug mid-stream — with the
// events it gives, every delivered scan checked against what the device made, and every scan
// it did not deliver counted in a gap.

#include "acquisition/labjack_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "acquisition/acquisition.h"
#include "fake_u6.h"

namespace geste::acq {
namespace {

using testing::FakeU6;
using testing::FakeU6Options;
using testing::FakeUsbBus;

struct StreamRun {
  std::map<std::uint64_t, std::vector<double>> scans;
  std::vector<std::uint64_t> order;
  std::vector<Event> events;
  std::optional<Event> final;
  std::uint64_t gap_samples() const {
    std::uint64_t n = 0;
    for (const Event& e : events) {
      if (e.kind == EventKind::kGap || e.kind == EventKind::kOverflow) n += e.samples;
    }
    return n;
  }
};

// Reads until `scans` scans, a final event, or 200 empty reads.
StreamRun readSome(Source& source, std::size_t scans) {
  StreamRun run;
  Block block;
  Event event;
  int idle = 0;
  std::uint64_t expected = 0;
  while (run.scans.size() < scans && idle < 200) {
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
    EXPECT_GE(block.first_sample_index, expected) << "the index went back";
    EXPECT_GE(block.scans, 1u);
    EXPECT_LE(block.scans, Block::maxScans(block.channels));
    expected = block.endSampleIndex();
    for (std::uint32_t i = 0; i < block.scans; ++i) {
      const std::uint64_t index = block.first_sample_index + i;
      run.order.push_back(index);
      run.scans[index] = std::vector<double>(block.volts.begin() + i * block.channels,
                                             block.volts.begin() + (i + 1) * block.channels);
    }
  }
  return run;
}

// The scans the fake made whose every sample went out in a packet the host could use, before
// `until` (the last scan the test looked at).
std::set<std::uint64_t> deliverable(const FakeU6& fake, std::uint64_t until) {
  std::set<std::uint64_t> out;
  const std::size_t n = fake.settings()->channels.size();
  for (const testing::FakeScan& s : fake.scans()) {
    if (s.dummy || s.samples_sent != n || s.index > until) continue;
    bool ok = true;
    for (std::uint64_t p = s.first_packet; p <= s.last_packet; ++p)
      ok = ok && !fake.lostPackets().count(p);
    if (ok) out.insert(s.index);
  }
  return out;
}

// Every delivered scan is one the device made, with the volts of its counts through the
// device's own constants; every made-and-deliverable scan up to the last delivered one came;
// the scans not delivered are all counted in the events.
void expectFaithful(const StreamRun& run, const FakeU6& fake) {
  ASSERT_FALSE(run.order.empty());
  const std::uint64_t last = run.order.back();
  const std::set<std::uint64_t> expected = deliverable(fake, last);
  std::set<std::uint64_t> got(run.order.begin(), run.order.end());
  EXPECT_EQ(got, expected);
  const auto& cal = fake.options().calibration;
  for (const testing::FakeScan& s : fake.scans()) {
    auto it = run.scans.find(s.index);
    if (it == run.scans.end()) continue;
    ASSERT_FALSE(s.dummy) << "the dummy scan was delivered as data";
    for (std::size_t c = 0; c < s.counts.size(); ++c) {
      ASSERT_EQ(it->second[c], cal.volts(s.counts[c], fake.settings()->channels[c].gain_index))
          << "scan " << s.index << " channel " << c;
    }
  }
  EXPECT_EQ(run.gap_samples() + got.size(), last + 1) << "lost scans not all counted";
}

class LabJackSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_ = std::make_shared<FakeU6>();
    bus_ = std::make_shared<FakeUsbBus>();
    bus_->u6.push_back(fake_);
  }
  std::unique_ptr<LabJackSource> openSource(const std::string& serial = "") {
    LabJackSourceOptions o;
    o.serial = serial;
    auto s = std::make_unique<LabJackSource>(bus_, o);
    const Status ok = s->open();
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
    return s;
  }
  std::unique_ptr<LabJackSource> startedMedallion(double rate_hz) {
    auto s = openSource();
    auto applied = s->configure(AcquisitionConfig::medallion(rate_hz));
    EXPECT_TRUE(applied) << (applied ? "" : applied.error().message);
    const Status ok = s->start();
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
    return s;
  }
  std::shared_ptr<FakeU6> fake_;
  std::shared_ptr<FakeUsbBus> bus_;
};

TEST_F(LabJackSourceTest, OpensIdentifiesAndReadsTheFlashCalibration) {
  auto s = openSource();
  ASSERT_TRUE(s->identity());
  EXPECT_EQ(s->identity()->serial_number, 360012345u);
  EXPECT_EQ(s->device().model, "LabJack U6");
  EXPECT_EQ(s->device().serial_number, "360012345");
  EXPECT_NE(s->device().description.find("firmware 1.43"), std::string::npos);
  const auto& read = s->calibration();
  const auto& truth = fake_->options().calibration;
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_EQ(read.positive_slope_V[g], truth.positive_slope_V[g]);
    EXPECT_EQ(read.negative_slope_V[g], truth.negative_slope_V[g]);
    EXPECT_EQ(read.center_counts[g], truth.center_counts[g]);
    EXPECT_NE(read.center_counts[g], labjack::U6Calibration::nominal().center_counts[g]);
  }
  // ConfigU6, four ReadCal blocks, then a StreamStop to clear a stream left running.
  ASSERT_GE(fake_->commands.size(), 6u);
  EXPECT_EQ(fake_->commands[0][3], 0x08);
  for (int b = 0; b < 4; ++b) {
    EXPECT_EQ(fake_->commands[1 + b][3], 0x2D);
    EXPECT_EQ(fake_->commands[1 + b][7], b);
  }
  EXPECT_EQ(fake_->commands[5][1], 0xB0);
}

TEST_F(LabJackSourceTest, StreamConfigOfTheMedallion) {
  auto s = openSource();
  AcquisitionConfig c = AcquisitionConfig::medallion(1000.0);
  c.driver_options = {{"resolution_index", "3"}, {"settling_us", "25"}};
  auto applied = s->configure(c);
  ASSERT_TRUE(applied) << applied.error().message;
  EXPECT_DOUBLE_EQ(applied->rate_hz, 1000.0);
  EXPECT_TRUE(applied->warnings.empty());
  ASSERT_TRUE(fake_->settings());
  const auto& st = *fake_->settings();
  ASSERT_EQ(st.channels.size(), 7u);
  for (std::uint8_t k = 0; k < 7; ++k) {
    EXPECT_EQ(st.channels[k].number, k);
    EXPECT_EQ(st.channels[k].gain_index, 0);    // ±10 V
    EXPECT_FALSE(st.channels[k].differential);  // single-ended
  }
  EXPECT_EQ(st.resolution_index, 3);
  EXPECT_EQ(st.settling_factor, 3);  // 25 µs rounded up to 10 µs steps
  EXPECT_EQ(st.samples_per_packet, 25);
  EXPECT_DOUBLE_EQ(st.clock.rateHz(), 1000.0);
}

TEST_F(LabJackSourceTest, RefusalsAndCoercions) {
  auto s = openSource();
  auto with = [&](auto change) {
    AcquisitionConfig c = AcquisitionConfig::medallion(200.0);
    change(c);
    return s->configure(c);
  };
  auto e = with([](AcquisitionConfig& c) { c.channels[0].terminal = TerminalConfig::kNrse; });
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("NRSE"), std::string::npos);
  e = with([](AcquisitionConfig& c) { c.channels[2].physical = "AIN14"; });
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("AIN0 to AIN13"), std::string::npos);
  e = with([](AcquisitionConfig& c) { c.channels[1].range_V = 20.0; });
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("±10 V"), std::string::npos);
  e = with([](AcquisitionConfig& c) {
    c.channels[1].physical = "AIN3";
    c.channels[1].terminal = TerminalConfig::kDifferential;
  });
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("even AIN"), std::string::npos);
  e = with([](AcquisitionConfig& c) { c.driver_options = {{"gain", "2"}}; });
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("'gain'"), std::string::npos);
  e = with([](AcquisitionConfig& c) { c.driver_options = {{"resolution_index", "9"}}; });
  ASSERT_FALSE(e);
  auto ok = with([](AcquisitionConfig& c) {
    c.rate_hz = 333.0;
    c.channels[3].range_V = 0.5;  // -> ±1 V, gain x10
  });
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_NEAR(ok->rate_hz, 333.0, 0.01);
  EXPECT_NE(ok->rate_hz, 333.0);
  EXPECT_EQ(ok->ranges_V[3], 1.0);
  EXPECT_EQ(ok->warnings.size(), 2u);
  EXPECT_EQ(fake_->settings()->channels[3].gain_index, 1);
  auto fast = with([](AcquisitionConfig& c) { c.rate_hz = 10000.0; });
  ASSERT_TRUE(fast);
  ASSERT_EQ(fast->warnings.size(), 1u);
  EXPECT_NE(fast->warnings[0].find("50 000 samples/s"), std::string::npos);
}

TEST_F(LabJackSourceTest, StreamsTheSimulatorWithinACountThroughTheDevicesConstants) {
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 3000);
  ASSERT_FALSE(run.final) << run.final->textView();
  EXPECT_TRUE(run.events.empty());
  ASSERT_GE(run.scans.size(), 3000u);
  expectFaithful(run, *fake_);
  // Against the simulator itself: the same scenario read directly.
  sim::ScenarioOptions o;
  o.seed = fake_->options().seed;
  o.rate_hz = 1000.0;
  o.record_truth_samples = false;
  auto stream = sim::SampleStream::create(o);
  ASSERT_TRUE(stream);
  const auto& cal = fake_->options().calibration;
  const auto nominal = labjack::U6Calibration::nominal();
  double worst = 0.0, worst_nominal = 0.0;
  std::array<double, 7> v{};
  for (std::uint64_t i = 0; i < 3000; ++i) {
    stream->next(v);
    const auto& got = run.scans.at(i);
    for (std::size_t c = 0; c < 7; ++c) {
      worst = std::max(worst, std::fabs(got[c] - v[c]));
      const double as_nominal = nominal.volts(cal.counts(v[c], 0), 0);
      worst_nominal = std::max(worst_nominal, std::fabs(as_nominal - v[c]));
    }
  }
  EXPECT_LE(worst, 0.6 * cal.positive_slope_V[0] * 1.001);   // half a count, and rounding
  EXPECT_GT(worst_nominal, 20.0 * cal.positive_slope_V[0]);  // nominal constants would be off
  EXPECT_TRUE(s->stop());
  EXPECT_FALSE(fake_->streaming());
}

TEST_F(LabJackSourceTest, CorruptChecksumIsAWarningAndItsScansAGap) {
  fake_->faults.corrupt_packets = {10, 11, 40};
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 1000);
  ASSERT_FALSE(run.final);
  int warnings = 0, gaps = 0;
  for (const Event& e : run.events) {
    if (e.kind == EventKind::kWarning) {
      ++warnings;
      EXPECT_NE(e.textView().find("bad Checksum"), std::string_view::npos) << e.textView();
    }
    gaps += e.kind == EventKind::kGap;
  }
  EXPECT_EQ(warnings, 3);
  EXPECT_EQ(gaps, 2);  // 10-11 together, then 40
  expectFaithful(run, *fake_);
}

TEST_F(LabJackSourceTest, DroppedPacketAndShortRead) {
  fake_->faults.dropped_packets = {7, 100};
  fake_->faults.short_read_at = 9;
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 1500);
  ASSERT_FALSE(run.final);
  bool short_seen = false;
  for (const Event& e : run.events) {
    short_seen =
        short_seen || e.textView().find("bytes into a stream packet") != std::string_view::npos;
  }
  EXPECT_TRUE(short_seen);
  EXPECT_EQ(fake_->lostPackets().size(), 3u);
  expectFaithful(run, *fake_);
}

TEST_F(LabJackSourceTest, AutoRecoveryBecomesAnOverflowWithTheDiscardedCount) {
  fake_->faults.auto_recovery = testing::FakeU6Faults::Recovery{20, 4, 123};
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 1200);
  ASSERT_FALSE(run.final);
  std::vector<Event> kinds;
  for (const Event& e : run.events) kinds.push_back(e);
  ASSERT_EQ(kinds.size(), 2u);
  EXPECT_EQ(kinds[0].kind, EventKind::kWarning);
  EXPECT_EQ(kinds[0].device_code, 59);
  EXPECT_EQ(kinds[1].kind, EventKind::kOverflow);
  EXPECT_EQ(kinds[1].device_code, 60);
  EXPECT_EQ(kinds[1].samples, 123u);
  // The dummy scan's index is where the overflow is, and the data resumes 123 scans on.
  std::uint64_t dummy = 0;
  for (const auto& sc : fake_->scans()) {
    if (sc.dummy) dummy = sc.index;
  }
  EXPECT_EQ(kinds[1].sample_index, dummy);
  EXPECT_FALSE(run.scans.count(dummy));
  EXPECT_TRUE(run.scans.count(dummy - 1));
  EXPECT_TRUE(run.scans.count(dummy + 123));
  EXPECT_FALSE(run.scans.count(dummy + 122));
  expectFaithful(run, *fake_);
}

TEST_F(LabJackSourceTest, ScanOverlapIsReportedAndAFatalErrorcodeEndsTheStream) {
  fake_->faults.errorcodes = {{5, labjack::kErrorStreamScanOverlap},
                              {30, labjack::kErrorStreamAutoRecoverOverflow}};
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 100000);
  ASSERT_TRUE(run.final);
  EXPECT_EQ(run.final->kind, EventKind::kError);
  EXPECT_EQ(run.final->device_code, 63);
  EXPECT_NE(run.final->textView().find("STREAM_AUTORECOVER_OVERFLOW"), std::string_view::npos);
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].kind, EventKind::kOverflow);
  EXPECT_EQ(run.events[0].device_code, 55);
  // Final: the same event again.
  Block b;
  Event e;
  EXPECT_EQ(s->read(b, e, std::chrono::milliseconds(5)), ReadStatus::kEvent);
  EXPECT_EQ(e.kind, EventKind::kError);
  // Nothing of packet 30 or after was delivered.
  EXPECT_LT(run.order.back(), 30u * 25u / 7u);
  EXPECT_TRUE(s->stop());
}

TEST_F(LabJackSourceTest, UnplugMidStreamIsDeviceLostAndFinal) {
  fake_->faults.unplug_at_packet = 250;
  fake_->faults.dropped_packets = {100};
  auto s = startedMedallion(1000.0);
  const StreamRun run = readSome(*s, 100000);
  ASSERT_TRUE(run.final);
  EXPECT_EQ(run.final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(run.final->device_code, kUsbErrorNoDevice);
  EXPECT_NE(run.final->textView().find("LIBUSB_ERROR_NO_DEVICE"), std::string_view::npos);
  EXPECT_NE(run.final->textView().find("360012345"), std::string_view::npos);
  expectFaithful(run, *fake_);
  // Every complete scan of the 250 packets made before the unplug was delivered or counted.
  EXPECT_EQ(run.order.back(), 250u * 25u / 7u - 1);
  Block b;
  Event e;
  EXPECT_EQ(s->read(b, e, std::chrono::milliseconds(5)), ReadStatus::kEvent);
  EXPECT_EQ(e.kind, EventKind::kDeviceLost);
  EXPECT_TRUE(s->stop());  // valid after a final event, and does not talk to a lost device
}

TEST_F(LabJackSourceTest, StartsAgainAfterAStop) {
  auto s = startedMedallion(500.0);
  StreamRun first = readSome(*s, 200);
  ASSERT_TRUE(s->stop());
  ASSERT_TRUE(s->start());
  StreamRun second = readSome(*s, 200);
  EXPECT_EQ(second.order.front(), 0u);
  EXPECT_EQ(fake_->streamStarts(), 2u);
  EXPECT_EQ(first.scans.at(10), second.scans.at(10));  // the device's stream from its start
}

TEST_F(LabJackSourceTest, NoDeviceU3OnlyWrongSerialAndPermissions) {
  auto empty = std::make_shared<FakeUsbBus>();
  LabJackSource none(empty, {});
  Status s = none.open();
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message,
            "no LabJack U6 found (USB 0cd5:0006): is it plugged in and the udev rule installed?");
  empty->u3_count = 1;
  s = none.open();
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("LabJack U3"), std::string::npos);
  EXPECT_NE(s.error().message.find("use a LabJack U6"), std::string::npos);

  FakeU6Options other;
  other.identity.serial_number = 360099999;
  bus_->u6.push_back(std::make_shared<FakeU6>(other));
  auto second = openSource("360099999");
  EXPECT_EQ(second->identity()->serial_number, 360099999u);
  LabJackSourceOptions wrong;
  wrong.serial = "123";
  LabJackSource missing(bus_, wrong);
  s = missing.open();
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("found: 360012345, 360099999"), std::string::npos)
      << s.error().message;

  bus_->deny_access = true;
  LabJackSource denied(bus_, {});
  s = denied.open();
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("90-labjack.rules"), std::string::npos);
  EXPECT_FALSE(labjackOptionsFor("36x", {}));
  EXPECT_FALSE(labjackOptionsFor("", {{"speed", "2"}}));
}

TEST_F(LabJackSourceTest, ListsTheDevices) {
  auto devices = LabJackSource::listDevices(*bus_);
  ASSERT_TRUE(devices);
  ASSERT_EQ(devices->size(), 1u);
  EXPECT_EQ((*devices)[0].id, "360012345");
  EXPECT_EQ((*devices)[0].physical_channels.size(), 14u);
}

TEST_F(LabJackSourceTest, ThroughTheAcquisitionThreadPacedUntilUnplugged) {
  FakeU6Options o;
  o.paced = true;
  fake_ = std::make_shared<FakeU6>(o);
  fake_->faults.unplug_at_packet = 200;  // 7 channels at 2 kHz: 14 000 samples/s, 0.36 s
  bus_->u6 = {fake_};
  auto a = Acquisition::open(std::make_unique<LabJackSource>(bus_, LabJackSourceOptions{}),
                             AcquisitionConfig::medallion(2000.0));
  ASSERT_TRUE(a) << a.error().message;
  Consumer& c = (*a)->addConsumer("test");
  ASSERT_TRUE((*a)->start());
  std::uint64_t scans = 0;
  std::optional<Event> final;
  while (!final) {
    c.waitPopWith(
        [&](const Packet& p) {
          if (p.kind == PacketKind::kBlock) {
            scans += p.block.scans;
            EXPECT_GE(p.block.device_buffer_fill, 0.0f);
          } else if (isFinal(p.event.kind)) {
            final = p.event;
          }
        },
        std::chrono::milliseconds(50));
    if (c.drained() && !final) final = (*a)->finalEvent();
  }
  (*a)->join();
  EXPECT_EQ(final->kind, EventKind::kDeviceLost);
  EXPECT_EQ(scans, 200u * 25u / 7u);
  EXPECT_EQ((*a)->stats().device_gaps, 0u);
}

}  // namespace
}  // namespace geste::acq
