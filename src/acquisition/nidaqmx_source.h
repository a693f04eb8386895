#pragma once
// An NI DAQ device (the report's USB-6259) through NI-DAQmx, loaded at run time from the system
// library directories (nidaqmx_api.h). One task: an AI voltage channel per scanned input
// (RSE/NRSE/differential, ±range), a continuous sample clock on the onboard timebase, reads of
// F64 volts grouped by scan (the Block layout, so a read lands in a Block without a copy).
//
//   open()      checks the device exists (DAQmxGetSysDevNames), reads its product type, serial
//               number and AI inputs
//   configure() DAQmxCreateTask, DAQmxCreateAIVoltageChan per channel, DAQmxCfgSampClkTiming
//               (continuous), DAQmxCfgInputBuffer (driver option buffer_s, 2 s by default), and
//               DAQmxGetSampClkRate for the rate the device really uses (its timebase divides)
//   start()     DAQmxStartTask; read() then DAQmxReadAnalogF64(block scans, the read timeout,
//               DAQmx_Val_GroupByScanNumber)
//   stop()      DAQmxStopTask; close() DAQmxClearTask
//
// Failures: -200279 (the buffer overflowed: the host did not read in time) is a kOverflow; the
// task is restarted, and the samples lost between are counted from the host clock (DAQmx does
// not count them; the event says so). -201003 / -200045 (the device went away) are kDeviceLost.
// Any other error is kError with NI's extended error text.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/nidaqmx_api.h"
#include "acquisition/source.h"

namespace geste::acq {

struct NiDaqmxSourceOptions {
  std::string device = "Dev1";  // the NI MAX name
  // Driver settings defaultConfig() carries (`--source-option`): buffer_s (the DAQmx input
  // buffer, in seconds of samples).
  std::vector<std::pair<std::string, std::string>> driver_options;
  bool isValid(std::string* why) const;
};

class NiDaqmxSource final : public Source {
 public:
  NiDaqmxSource(std::shared_ptr<const daqmx::NiDaqmxLibrary> library, NiDaqmxSourceOptions options);
  ~NiDaqmxSource() override;

  std::string kind() const override { return "nidaqmx"; }
  DeviceInfo device() const override;
  AcquisitionConfig defaultConfig() const override;
  Status open() override;
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override;
  Status start() override;
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) override;
  Status stop() override;
  void close() override;

  // The devices NI-DAQmx knows (DAQmxGetSysDevNames and their product types, serial numbers).
  static Result<std::vector<DeviceInfo>> listDevices(const daqmx::NiDaqmxLibrary& library);
  std::uint64_t restarts() const { return restarts_; }

 private:
  ReadStatus fail(EventKind kind, std::string message, Event& event, daqmx::int32 code);
  void clearTask();

  std::shared_ptr<const daqmx::NiDaqmxLibrary> lib_;
  NiDaqmxSourceOptions options_;
  std::optional<DeviceInfo> info_;
  daqmx::TaskHandle task_ = nullptr;
  double rate_hz_ = 0.0;
  std::size_t channels_ = 0;
  std::size_t block_scans_ = 1;
  double buffer_scans_ = 0.0;
  bool running_ = false;
  std::uint64_t next_index_ = 0;
  std::int64_t start_ns_ = 0;         // host time of the task's sample 0 (for the overflow count)
  std::uint64_t index_at_start_ = 0;  // the stream index of the task's sample 0
  std::uint64_t restarts_ = 0;
  std::optional<Event> final_;
};

// `--source nidaqmx:DEVICE` with its `--source-option` keys (buffer_s).
Result<NiDaqmxSourceOptions> nidaqmxOptionsFor(
    const std::string& device, const std::vector<std::pair<std::string, std::string>>& keys);

}  // namespace geste::acq
