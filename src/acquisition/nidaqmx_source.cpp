#include "acquisition/nidaqmx_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "acquisition/acquisition.h"

namespace geste::acq {
namespace {

using namespace daqmx;

// The USB-6259's (M Series) input ranges; another device coerces to its own and says so
// through DAQmx, which Geste passes on.
constexpr std::array<double, 7> kMSeriesRangesV = {10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1};

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto a = item.find_first_not_of(' ');
    if (a == std::string::npos) continue;
    out.push_back(item.substr(a, item.find_last_not_of(' ') - a + 1));
  }
  return out;
}

Result<double> parseBufferSeconds(const std::vector<std::pair<std::string, std::string>>& keys) {
  double buffer_s = 2.0;
  for (const auto& [key, value] : keys) {
    if (key != "buffer_s") {
      return Error::usage("--source-option: NI-DAQmx knows buffer_s, not '" + key + "'");
    }
    double v = 0.0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
    if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !(v >= 0.1 && v <= 600.0)) {
      return Error::usage("--source-option buffer_s: expected 0.1 to 600 seconds, found '" + value +
                          "'");
    }
    buffer_s = v;
  }
  return buffer_s;
}

bool isDeviceLost(int32 code) {
  return code == kErrorDevCannotBeAccessed || code == kErrorDeviceRemoved;
}

}  // namespace

bool NiDaqmxSourceOptions::isValid(std::string* why) const {
  if (device.empty() || device.find_first_of("/, ") != std::string::npos) {
    if (why) *why = "an NI device is named as in NI MAX, e.g. Dev1 (found '" + device + "')";
    return false;
  }
  return true;
}

Result<NiDaqmxSourceOptions> nidaqmxOptionsFor(
    const std::string& device, const std::vector<std::pair<std::string, std::string>>& keys) {
  NiDaqmxSourceOptions o;
  o.device = device;
  o.driver_options = keys;
  if (auto b = parseBufferSeconds(keys); !b) return b.error();
  std::string why;
  if (!o.isValid(&why)) return Error::usage("--source nidaqmx:DEVICE: " + why);
  return o;
}

NiDaqmxSource::NiDaqmxSource(std::shared_ptr<const NiDaqmxLibrary> library,
                             NiDaqmxSourceOptions options)
    : lib_(std::move(library)), options_(std::move(options)) {}

NiDaqmxSource::~NiDaqmxSource() { close(); }

Result<std::vector<DeviceInfo>> NiDaqmxSource::listDevices(const NiDaqmxLibrary& lib) {
  auto names = lib.getString(lib.api().GetSysDevNames);
  if (!names) return names.error();
  std::vector<DeviceInfo> devices;
  for (const std::string& name : splitList(*names)) {
    DeviceInfo d;
    d.id = name;
    auto product = lib.getDeviceString(lib.api().GetDevProductType, name);
    d.model = product ? "NI " + *product : "NI device";
    uInt32 serial = 0;
    if (lib.api().GetDevSerialNum(name.c_str(), &serial) == 0 && serial != 0) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%X", serial);
      d.serial_number = buf;
    }
    auto chans = lib.getDeviceString(lib.api().GetDevAIPhysicalChans, name);
    if (chans) d.physical_channels = splitList(*chans);
    d.ranges_V.assign(kMSeriesRangesV.begin(), kMSeriesRangesV.end());
    d.max_channels =
        static_cast<std::uint32_t>(std::min<std::size_t>(d.physical_channels.size(), kMaxChannels));
    d.description =
        std::to_string(d.physical_channels.size()) + " analog inputs, NI-DAQmx " + lib.path();
    devices.push_back(d);
  }
  return devices;
}

DeviceInfo NiDaqmxSource::device() const {
  if (info_) return *info_;
  DeviceInfo d;
  d.id = options_.device;
  d.model = "NI device";
  d.description = "not opened";
  return d;
}

AcquisitionConfig NiDaqmxSource::defaultConfig() const {
  AcquisitionConfig c = AcquisitionConfig::medallion();
  c.driver_options = options_.driver_options;
  return c;
}

Status NiDaqmxSource::open() {
  std::string why;
  if (!options_.isValid(&why)) return Error::usage("nidaqmx: " + why);
  close();
  auto devices = listDevices(*lib_);
  if (!devices) return devices.error();
  std::string names;
  for (const DeviceInfo& d : *devices) {
    if (d.id == options_.device) {
      info_ = d;
      return {};
    }
    names += (names.empty() ? "" : ", ") + d.id;
  }
  return Error::input(
      "no NI device named '" + options_.device + "' (NI-DAQmx knows: " +
      (names.empty() ? std::string("none; is it plugged in and seen by NI MAX?") : names) + ")");
}

void NiDaqmxSource::clearTask() {
  if (task_) {
    lib_->api().StopTask(task_);
    lib_->api().ClearTask(task_);
  }
  task_ = nullptr;
}

Result<AppliedConfig> NiDaqmxSource::configure(const AcquisitionConfig& config) {
  if (!info_) return Error::usage("the NI-DAQmx source must be opened before configure()");
  std::string why;
  if (!config.isValid(&why)) return Error::usage(why);
  auto buffer_s = parseBufferSeconds(config.driver_options);
  if (!buffer_s) return buffer_s.error();
  clearTask();
  const Api& a = lib_->api();
  auto check = [&](int32 code, const std::string& what) -> Status {
    if (code >= 0) return {};
    return Error::io("", options_.device + ": " + what + ": " + lib_->errorText(code));
  };
  if (Status s = check(a.CreateTask("geste", &task_), "cannot create the task"); !s) {
    task_ = nullptr;
    return s.error();
  }
  AppliedConfig applied;
  applied.requested = config;
  for (std::size_t i = 0; i < config.channels.size(); ++i) {
    const ChannelConfig& c = config.channels[i];
    std::string physical = c.physical.empty() ? "ai" + std::to_string(i) : c.physical;
    if (physical.find('/') == std::string::npos) physical = options_.device + "/" + physical;
    int32 terminal = kValCfgDefault;
    switch (c.terminal) {
      case TerminalConfig::kDefault:
        terminal = kValRse;
        break;
      case TerminalConfig::kRse:
        terminal = kValRse;
        break;
      case TerminalConfig::kNrse:
        terminal = kValNrse;
        break;
      case TerminalConfig::kDifferential:
        terminal = kValDiff;
        break;
    }
    if (Status s = check(a.CreateAIVoltageChan(task_, physical.c_str(), c.name.c_str(), terminal,
                                               -c.range_V, c.range_V, kValVolts, nullptr),
                         "channel '" + c.name + "' (" + physical + ")");
        !s) {
      clearTask();
      return s.error();
    }
    // DAQmx picks the smallest range holding [-range, +range]; the M Series' ranges:
    double chosen = kMSeriesRangesV.front();
    for (double r : kMSeriesRangesV) {
      if (r >= c.range_V * (1.0 - 1e-12)) chosen = r;
    }
    applied.ranges_V.push_back(chosen);
  }
  const double rate = config.rate_hz > 0.0 ? config.rate_hz : 200.0;
  buffer_scans_ = std::max(1000.0, std::ceil(*buffer_s * rate));
  if (Status s = check(a.CfgSampClkTiming(task_, "", rate, kValRising, kValContSamps,
                                          static_cast<uInt64>(buffer_scans_)),
                       "the sample clock at " + std::to_string(rate) + " Hz");
      !s) {
    clearTask();
    return s.error();
  }
  if (Status s =
          check(a.CfgInputBuffer(task_, static_cast<uInt32>(buffer_scans_)), "the input buffer");
      !s) {
    clearTask();
    return s.error();
  }
  float64 actual = 0.0;
  if (Status s = check(a.GetSampClkRate(task_, &actual), "the sample clock rate"); !s) {
    clearTask();
    return s.error();
  }
  rate_hz_ = actual;
  applied.rate_hz = actual;
  if (std::fabs(actual - rate) > 1e-9 * rate) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "rate %.6g Hz set to %.9g Hz (the device's timebase)", rate,
                  actual);
    applied.warnings.emplace_back(buf);
  }
  channels_ = config.channels.size();
  block_scans_ =
      static_cast<std::size_t>(std::clamp<double>(std::round(actual * config.block_period_s), 1.0,
                                                  static_cast<double>(Block::maxScans(channels_))));
  applied.block_scans = block_scans_;
  return applied;
}

Status NiDaqmxSource::start() {
  if (!task_) return Error::usage("the NI-DAQmx source must be configured before it starts");
  const int32 e = lib_->api().StartTask(task_);
  if (e < 0) {
    std::string hint;
    if (e == kErrorPalResourceReserved) {
      hint = " (another task or program, e.g. an NI MAX test panel, uses the device: close it)";
    }
    return Error::io("", options_.device + ": cannot start: " + lib_->errorText(e) + hint);
  }
  running_ = true;
  next_index_ = 0;
  index_at_start_ = 0;
  start_ns_ = steadyNowNs();
  final_.reset();
  return {};
}

ReadStatus NiDaqmxSource::fail(EventKind kind, std::string message, Event& event, int32 code) {
  final_ = Event::make(kind, next_index_, message, 0, code);
  final_->host_time_ns = steadyNowNs();
  running_ = false;
  event = *final_;
  return ReadStatus::kEvent;
}

ReadStatus NiDaqmxSource::read(Block& block, Event& event, std::chrono::milliseconds timeout) {
  if (final_) {
    event = *final_;
    return ReadStatus::kEvent;
  }
  if (!running_ || !task_)
    return fail(EventKind::kError, "the NI-DAQmx source is not running", event, 0);
  const Api& a = lib_->api();
  int32 got = 0;
  const int32 e = a.ReadAnalogF64(task_, static_cast<int32>(block_scans_),
                                  static_cast<double>(timeout.count()) * 1e-3,
                                  kValGroupByScanNumber, block.volts.data(),
                                  static_cast<uInt32>(block_scans_ * channels_), &got, nullptr);
  const std::int64_t now = steadyNowNs();
  if (e == kErrorSamplesNoLongerAvailable) {
    // The buffer overflowed. The task is restarted; its new sample 0 is now, so the samples
    // between the last one read and it are counted from the host clock.
    a.StopTask(task_);
    const int32 restart = a.StartTask(task_);
    if (restart < 0) {
      return fail(isDeviceLost(restart) ? EventKind::kDeviceLost : EventKind::kError,
                  options_.device + ": the task could not be restarted after an overflow: " +
                      lib_->errorText(restart),
                  event, restart);
    }
    ++restarts_;
    const std::int64_t restarted = steadyNowNs();
    const double elapsed_s = static_cast<double>(restarted - start_ns_) * 1e-9;
    const auto resume =
        index_at_start_ + static_cast<std::uint64_t>(std::llround(elapsed_s * rate_hz_));
    const std::uint64_t lost = resume > next_index_ ? resume - next_index_ : 1;
    event = Event::make(EventKind::kOverflow, next_index_,
                        options_.device +
                            ": the DAQmx buffer overflowed (the host did not read "
                            "in time); about " +
                            std::to_string(lost) +
                            " samples lost (counted from the host clock: DAQmx does not count "
                            "them), the task restarted",
                        lost, e);
    event.host_time_ns = now;
    next_index_ += lost;
    index_at_start_ = next_index_;
    start_ns_ = restarted;
    return ReadStatus::kEvent;
  }
  if (e < 0 && e != kErrorSamplesNotYetAvailable) {
    return fail(isDeviceLost(e) ? EventKind::kDeviceLost : EventKind::kError,
                options_.device + ": " + lib_->errorText(e), event, e);
  }
  if (got <= 0) return ReadStatus::kTimeout;  // -200284 with nothing yet
  block.channels = static_cast<std::uint32_t>(channels_);
  block.scans = static_cast<std::uint32_t>(got);
  block.first_sample_index = next_index_;
  block.host_receive_ns = now;
  uInt32 available = 0;
  block.device_buffer_fill =
      a.GetReadAvailSampPerChan(task_, &available) == 0
          ? static_cast<float>(std::min(1.0, static_cast<double>(available) / buffer_scans_))
          : -1.0f;
  next_index_ += static_cast<std::uint64_t>(got);
  return ReadStatus::kBlock;
}

Status NiDaqmxSource::stop() {
  running_ = false;
  if (task_) {
    const int32 e = lib_->api().StopTask(task_);
    if (e < 0 && !isDeviceLost(e)) {
      return Error::io("", options_.device + ": cannot stop: " + lib_->errorText(e));
    }
  }
  return {};
}

void NiDaqmxSource::close() {
  running_ = false;
  clearTask();
}

}  // namespace geste::acq
