#pragma once
// A microcontroller board on a serial port (USB-CDC or UART) sending Geste serial frames
// (serial_frame.h, docs/acquisition-protocols.md). The board is the clock and the ADC: it says
// in every frame its channels, bits, rate and reference voltage, so open() waits for the first
// good frame to learn them (a port that sends none within the timeout is refused with what to
// check), and configure() chooses among the board's channels and refuses another rate.
//
// The stream: bytes -> FrameDecoder (resynchronises on garbage and bad CRCs) -> FrameSequencer
// (gaps by the frames' scan counter, late frames dropped) -> Blocks. A hang-up of the port (the
// board unplugged) is kDeviceLost.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/serial_frame.h"
#include "acquisition/serial_port.h"
#include "acquisition/source.h"

namespace geste::acq {

struct SerialSourceOptions {
  std::string port;                    // "/dev/ttyACM0", a /dev/serial/by-id link
  int baud = 921600;                   // the UART's rate (USB-CDC ignores it) [baud]
  double first_frame_timeout_s = 2.0;  // how long open() waits for the board's first frame [s]
  bool isValid(std::string* why) const;
};

class SerialSource final : public Source {
 public:
  explicit SerialSource(SerialSourceOptions options);
  ~SerialSource() override;

  std::string kind() const override { return "serial"; }
  DeviceInfo device() const override;
  // The board's channels (named ax ay az hx hy hz vcc when it sends seven, ch0... otherwise)
  // at its own rate, ±Vref.
  AcquisitionConfig defaultConfig() const override;
  Status open() override;
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override;
  Status start() override;
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) override;
  Status stop() override;
  void close() override;

  // The board's format, known after open().
  const std::optional<serial::FrameHeader>& format() const { return format_; }
  const serial::FrameDecoderStats& decoderStats() const { return decoder_.stats(); }
  const serial::FrameSequencerStats& sequencerStats() const { return sequencer_.stats(); }

 private:
  class Sink;
  struct Item {
    bool is_event = false;
    Event event;
    Block block;
  };
  ReadStatus pop(Block& block, Event& event);
  ReadStatus fail(EventKind kind, std::string message, Event& event);
  void decode(std::int64_t now);

  SerialSourceOptions options_;
  SerialPort port_;
  std::optional<serial::FrameHeader> format_;
  serial::FrameDecoder decoder_;
  serial::FrameSequencer sequencer_;
  serial::Frame frame_;
  std::vector<int> channel_map_;
  std::size_t block_scans_ = 1;
  std::uint64_t reported_bad_crc_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::vector<Item> pending_;
  std::size_t pending_head_ = 0;
  bool configured_ = false;
  bool running_ = false;
  std::optional<Event> final_;
};

// `--source serial:PORT` with its `--source-option` keys (baud=N, first_frame_timeout=S).
Result<SerialSourceOptions> serialOptionsFor(
    const std::string& port, const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace geste::acq
