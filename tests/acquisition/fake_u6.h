#pragma once
// A LabJack U6 under the driver's lowest boundary (UsbTransport): a small device model that
// answers the documented commands in the documented packets (labjack_protocol.h builds them,
// and checks the driver's own packets the way the firmware does: a bad checksum gets 0xB8 0xB8),
// keeps its calibration constants in "flash" as 32.32 fixed-point, and streams the medallion
// simulator's voltages as counts through those constants at the configured scan clock.
//
// It can be told to fail the ways a real one does (a corrupt Checksum16, a packet the host never
// gets, a short read, auto-recovery with its 59/60 errorcodes and dummy scan, another errorcode,
// an unplug mid-stream), and records what it made, so a test can say exactly which scans the
// driver must deliver, with which volts, and which it must report lost.

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "acquisition/labjack_protocol.h"
#include "acquisition/usb_transport.h"
#include "core/sim/sample_stream.h"

namespace geste::acq::testing {

// The constants of a real U6 (nominal ones of the User's Guide, then offset the way a unit's
// calibration differs from nominal), so a driver that ignores the flash gets visibly wrong volts.
labjack::U6Calibration realisticU6Calibration();

struct FakeU6Faults {
  std::set<std::uint64_t> corrupt_packets;  // stream packets (0 = first) sent with a bad Checksum16
  std::set<std::uint64_t> dropped_packets;  // never sent: the counter skips them
  std::optional<std::uint64_t> short_read_at;  // this stream read is cut 30 bytes into a packet
  struct Recovery {
    std::uint64_t first_packet = 0;      // the first packet with errorcode 59
    std::uint32_t active_packets = 3;    // packets of buffered data sent with 59
    std::uint32_t discarded_scans = 40;  // the report's TimeStamp (the dummy scan included)
  };
  std::optional<Recovery> auto_recovery;
  std::map<std::uint64_t, std::uint8_t> errorcodes;  // packet -> errorcode (55, 63, ...)
  std::optional<std::uint64_t> unplug_at_packet;     // reads and writes fail from this packet
};

struct FakeU6Options {
  labjack::U6Identity identity = [] {
    labjack::U6Identity id;
    id.serial_number = 360012345;
    id.product_id = labjack::kU6ProductId;
    id.local_id = 1;
    id.firmware_major = 1;
    id.firmware_minor = 43;
    id.bootloader_major = 6;
    id.bootloader_minor = 15;
    id.hardware_major = 2;
    id.hardware_minor = 0;
    id.version_info = 4;
    return id;
  }();
  labjack::U6Calibration calibration = realisticU6Calibration();
  std::uint64_t seed = 7;  // the simulator's (the medallion, static scenario)
  // false: every stream read is answered at once with full packets (the host is never late,
  // the device never waits: a bench runs faster than real time); true: the scan clock runs in
  // real time and a read waits for its packets (up to its timeout).
  bool paced = false;
  bool record_truth = true;  // keep every scan made (tests; not for 10-minute benches)
};

// One scan the device made: its index in the device's scan sequence (the dummy scan of an
// auto-recovery has one too), the counts, and the packets its samples went out in.
inline constexpr std::uint64_t kNoPacket = UINT64_MAX;
struct FakeScan {
  std::uint64_t index = 0;
  std::vector<std::uint16_t> counts;
  std::uint64_t first_packet = kNoPacket, last_packet = kNoPacket;
  std::size_t samples_sent = 0;  // into packets (sent or lost); a scan at the stream's end may
                                 // still be partly in the device's buffer
  bool dummy = false;
};

class FakeU6 {
 public:
  explicit FakeU6(FakeU6Options options = {});

  FakeU6Faults faults;  // set before the stream starts

  UsbTransfer write(std::uint8_t endpoint, std::span<const std::uint8_t> data);
  UsbTransfer read(std::uint8_t endpoint, std::span<std::uint8_t> data,
                   std::chrono::milliseconds timeout);

  const FakeU6Options& options() const { return options_; }
  bool streaming() const { return streaming_; }
  bool unplugged() const { return unplugged_; }
  std::uint64_t packetsMade() const { return packets_made_; }
  std::uint64_t scansMade() const { return next_scan_; }
  // Packets the host cannot use (dropped, corrupted, cut by a short read).
  const std::set<std::uint64_t>& lostPackets() const { return lost_packets_; }
  const std::deque<FakeScan>& scans() const { return scans_; }  // when record_truth
  const std::optional<labjack::StreamSettings>& settings() const { return settings_; }
  std::uint64_t streamStarts() const { return stream_starts_; }
  // CPU time the model itself spent making stream packets (the simulator, the counts, the
  // packets), so a bench can tell the driver's share of its thread from the fake's [s].
  double modelCpuSeconds() const { return model_cpu_s_; }
  std::vector<std::vector<std::uint8_t>> commands;  // every command written, in order

 private:
  std::vector<std::uint8_t> respond(std::span<const std::uint8_t> command);
  void makePacket(std::vector<std::uint8_t>& out);
  void pushScan();
  std::size_t packetsDue() const;

  FakeU6Options options_;
  std::array<std::array<std::uint8_t, labjack::kCalBlockBytes>, 4> flash_{};
  std::vector<std::uint8_t> response_;  // to the last command
  std::optional<labjack::StreamSettings> settings_;
  std::optional<sim::SampleStream> signal_;
  bool streaming_ = false;
  bool unplugged_ = false;
  std::uint64_t stream_starts_ = 0;
  double model_cpu_s_ = 0.0;
  std::chrono::steady_clock::time_point started_{};
  std::uint64_t reads_ = 0;
  std::uint64_t packets_made_ = 0;
  std::uint8_t counter_ = 0;
  std::uint64_t next_scan_ = 0;
  std::deque<std::pair<std::uint16_t, std::uint64_t>> fifo_;  // (count, scan index)
  std::deque<FakeScan> scans_;
  std::set<std::uint64_t> lost_packets_;
  std::map<std::uint64_t, std::size_t> scan_slot_;  // scan index -> position in scans_
};

// A bus with fake devices: U6s (shared with the test, which inspects them), U3s (only listed),
// and an optional refusal of every open (permissions).
class FakeUsbBus final : public UsbBus {
 public:
  std::vector<std::shared_ptr<FakeU6>> u6;
  int u3_count = 0;
  bool deny_access = false;

  Result<std::vector<UsbDeviceRef>> devices(std::uint16_t vendor_id,
                                            std::uint16_t product_id) override;
  Result<std::unique_ptr<UsbTransport>> open(const UsbDeviceRef& device, int interface_number,
                                             std::string_view permission_hint) override;
};

}  // namespace geste::acq::testing
