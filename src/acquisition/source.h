#pragma once
// The one interface every live source implements: the simulator, the replay of a recorded
// session, and the device drivers (LabJack U6 over libusb, NI-DAQmx, serial boards).
// docs/acquisition.md describes the life cycle, the threading rules and how to add a source.
//
// Life cycle (each step only from the one before; stop() returns to Configured):
//   created --open()--> open --configure()--> configured --start()--> running
//   running --read()...--> (blocks, events, timeouts) --stop()--> configured --close()--> closed
//
// Threading: a Source is used by one thread at a time and need not be thread-safe. The
// control thread opens, configures and starts it; from start() until the acquisition thread
// returns, only that thread calls read() and then stop(); close() comes after. read() returns
// at the latest after its timeout, which is how the acquisition thread notices a stop request
// (no call ever blocks forever, no other thread interrupts a read).
//
// Failures are values: every call returns a Status / Result or a ReadStatus, never throws
// (the acquisition thread catches anything a driver library throws and turns it into an
// kError event). During a run, losses and the device's disappearance are Events delivered in
// order with the blocks.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "acquisition/block.h"
#include "core/common/result.h"

namespace geste::acq {

// How an analog input is wired to the ADC (NI: RSE, NRSE, differential; LabJack: single-ended
// or differential). The report's recordings are RSE.
enum class TerminalConfig : std::uint8_t { kDefault, kRse, kNrse, kDifferential };

// What a device is, as listed before opening it and as described once open.
struct DeviceInfo {
  std::string id;             // what follows the kind in --source (serial number, "Dev1",
                              // "/dev/ttyUSB0", a scenario, a file path); unique per kind
  std::string model;          // "LabJack U6", "NI USB-6259", "medallion simulator"
  std::string serial_number;  // empty when the device has none
  std::string description;    // one line for a device list (firmware, USB path, ...)
  std::vector<std::string> physical_channels;  // "AIN0"..., "Dev1/ai0"...; in scan order
  std::vector<double> ranges_V;  // input ranges ± [V] the device offers (largest first)
  double max_aggregate_rate_hz = 0.0;  // samples per second over all channels, 0 = not known
  std::uint32_t max_channels = 0;      // channels one scan may hold (<= kMaxChannels)
};

// One channel of the scan list.
struct ChannelConfig {
  std::string name;      // canonical medallion name ("ax" ... "vcc") or the user's own
  std::string physical;  // the device's input ("AIN3", "Dev1/ai3"); empty = the i-th input
  double range_V = 10.0;  // input range ± [V]: the device's smallest range that holds it
  TerminalConfig terminal = TerminalConfig::kDefault;
};

// What to acquire. The medallion default is the report's: 7 channels ax ay az hx hy hz vcc
// on the first seven inputs, ±10 V, RSE.
struct AcquisitionConfig {
  std::vector<ChannelConfig> channels;
  double rate_hz = 200.0;  // scans per second [Hz]; 0 = the source's own (replay: the file's)
  // Latency vs overhead: the source aims at blocks of about this length (the device's packet
  // or read size may round it; Block::maxScans caps it) [s]. A sample waits up to a block
  // period before it reaches the host: 2 ms keeps "sample to attitude" under 5 ms.
  double block_period_s = 0.002;
  // Driver-specific settings as key/value text (LabJack "resolution_index", "settling_us";
  // DAQmx "buffer_s"); a source refuses a key it does not know, naming it.
  std::vector<std::pair<std::string, std::string>> driver_options;

  static AcquisitionConfig medallion(double rate_hz = 200.0);
  std::vector<std::string> channelNames() const;
  bool isValid(std::string* why) const;
};

// What the device actually does after configure() (rates and ranges are coerced to what the
// hardware can: DAQmx rounds to its timebase, the LabJack to its clock divisors).
struct AppliedConfig {
  AcquisitionConfig requested;
  double rate_hz = 0.0;          // the actual scan rate [Hz]
  std::vector<double> ranges_V;  // the actual range per channel ± [V]
  std::size_t block_scans = 0;   // scans per Block the source will emit (at most)
  std::vector<std::string> warnings;  // coercions a user should know about
};

// What read() delivered.
enum class ReadStatus : std::uint8_t {
  kBlock,    // `block` holds 1 .. Block::maxScans(channels) scans
  kEvent,    // `event` holds an event; after a final one (isFinal) read() returns it again
  kTimeout,  // nothing within the timeout; call again (or stop)
};

class Source {
 public:
  virtual ~Source() = default;
  Source() = default;
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  // The --source word: "simulator", "replay", "labjack", "nidaqmx", "serial".
  virtual std::string kind() const = 0;
  // The device this source is, or will be once opened (model, serial number, channels).
  virtual DeviceInfo device() const = 0;

  // What to acquire when the user does not say: the medallion's 7 channels on the first
  // inputs at 200 Hz, ±10 V RSE (the report's setup); replay: the file's channels and rate.
  virtual AcquisitionConfig defaultConfig() const { return AcquisitionConfig::medallion(); }

  // True when the source loses nothing by being read late: a file, or the simulator running
  // as fast as possible. The acquisition thread then waits for room in a full ring instead
  // of dropping the block (a device cannot wait: its buffer overflows). Default false.
  virtual bool losesNothingWhenLate() const { return false; }

  // Connects to the device (claims the USB interface, opens the port, loads the file).
  virtual Status open() = 0;
  // Sets up the scan list, rate and ranges. Refuses (kInput) what the device cannot do, with a
  // message naming the channel or value.
  virtual Result<AppliedConfig> configure(const AcquisitionConfig& config) = 0;
  // Starts the stream. Sample index 0 is the first scan after start().
  virtual Status start() = 0;
  // Waits at most `timeout` for the next block or event and fills one of the two. Sources
  // that pace themselves (simulator, replay) wait here until their samples are due. The
  // source fills every Block field except `sequence`, which the acquisition thread numbers.
  virtual ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) = 0;
  // Stops the stream (the device stops sampling). Also valid after a final event.
  virtual Status stop() = 0;
  // Releases the device; valid in any state, and called by the destructor of a well-behaved
  // implementation.
  virtual void close() = 0;
};

}  // namespace geste::acq
