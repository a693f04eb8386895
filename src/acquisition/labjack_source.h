#pragma once
// The LabJack U6 in stream mode over USB, spoken to directly in its low-level protocol
// (labjack_protocol.h) through a UsbTransport: libusb's for a real device, a fake device model
// in the tests. docs/acquisition.md ("LabJack U6") and docs/acquisition-protocols.md describe it.
//
//   open()      finds the U6 (by serial number, or the first), identifies it (ConfigU6), reads
//               its calibration constants from flash (ReadCal blocks 0-3), stops a stream left
//               running by another program and empties the stream endpoint
//   configure() StreamConfig: the scan list (AIN0..AIN13, single-ended or differential, a gain
//               per channel), the resolution index, the settling time, the scan clock nearest
//               the rate (4 or 48 MHz, /256, a 16-bit interval)
//   start()     StreamStart; read() then reads the stream endpoint, several 64-byte packets a
//               read, and decodes them (labjack::StreamDecoder): counts -> volts with the
//               device's own constants, gaps, auto-recovery, the backlog
//   stop()      StreamStop, and the endpoint emptied again
//
// An unplug (LIBUSB_ERROR_NO_DEVICE, or libusb's hot-plug notice) ends the stream with
// kDeviceLost. A U3 (0cd5:0003) is recognised and refused with the reason: its inputs are
// 0-2.44 V (±10 V on four inputs of a U3-HV only), not the medallion's seven ±10 V channels.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/labjack_protocol.h"
#include "acquisition/source.h"
#include "acquisition/usb_transport.h"

namespace geste::acq {

// The sentence every "cannot open" message of the U6 ends with when permissions are the cause.
inline constexpr std::string_view kLabJackUdevHint =
    "install the udev rule (sudo cp resources/udev/90-labjack.rules /etc/udev/rules.d/ && sudo "
    "udevadm control --reload-rules && sudo udevadm trigger), then unplug and replug the U6";

struct LabJackSourceOptions {
  std::string serial;  // the U6's serial number (decimal); empty = the first U6 found
  std::chrono::milliseconds command_timeout{500};  // a command's write and response [ms]
  // Driver settings defaultConfig() carries (`--source-option`): resolution_index (0-8),
  // settling_us (0 = automatic), samples_per_packet (1-25).
  std::vector<std::pair<std::string, std::string>> driver_options;
  bool isValid(std::string* why) const;
};

class LabJackSource final : public Source {
 public:
  LabJackSource(std::shared_ptr<UsbBus> bus, LabJackSourceOptions options);
  ~LabJackSource() override;

  std::string kind() const override { return "labjack"; }
  DeviceInfo device() const override;
  // The medallion's 7 channels on AIN0-AIN6, ±10 V single-ended, 200 Hz, with the options'
  // driver settings.
  AcquisitionConfig defaultConfig() const override;
  Status open() override;
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override;
  Status start() override;
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) override;
  Status stop() override;
  void close() override;

  // The U6s on the bus (each opened briefly for its ConfigU6), for --list-sources.
  static Result<std::vector<DeviceInfo>> listDevices(UsbBus& bus);

  // What open() read from the device (for tests and the sidecar's description).
  const std::optional<labjack::U6Identity>& identity() const { return identity_; }
  const labjack::U6Calibration& calibration() const { return calibration_; }
  // The decoder's counters of the running (or last) stream; nullptr before start().
  const labjack::StreamDecoderStats* decoderStats() const {
    return decoder_ ? &decoder_->stats() : nullptr;
  }

 private:
  class Sink;
  struct Item {
    bool is_event = false;
    Event event;
    Block block;
  };
  Result<std::vector<std::uint8_t>> command(std::span<const std::uint8_t> bytes,
                                            std::size_t response_bytes, std::string_view what);
  void drainStream();
  ReadStatus pop(Block& block, Event& event);
  ReadStatus fail(EventKind kind, std::string message, Event& event, std::int32_t code = 0);

  std::shared_ptr<UsbBus> bus_;
  LabJackSourceOptions options_;
  std::unique_ptr<UsbTransport> transport_;
  std::optional<labjack::U6Identity> identity_;
  std::string location_;
  labjack::U6Calibration calibration_ = labjack::U6Calibration::nominal();
  std::optional<labjack::StreamSettings> settings_;
  std::vector<int> gains_;
  std::size_t block_scans_ = 1;
  std::size_t packets_per_read_ = 1;
  std::optional<labjack::StreamDecoder> decoder_;
  std::vector<std::uint8_t> buffer_;
  std::vector<Item> pending_;
  std::size_t pending_head_ = 0;
  bool running_ = false;
  std::optional<Event> final_;
};

// The options of `--source labjack[:SERIAL]` with its `--source-option` keys (checked here, so
// a wrong key is refused before the device is touched).
Result<LabJackSourceOptions> labjackOptionsFor(
    const std::string& argument, const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace geste::acq
