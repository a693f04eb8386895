// A fake NI-DAQmx: a shared library named libnidaqmx.so exporting the DAQmx functions Geste
// calls, with their documented prototypes, argument checks and real error codes, serving the
// medallion simulator's voltages (quantized at 16 bits of the chosen range, like an M Series)
// on a coerced sample clock (20 MHz timebase / an integer divisor, like the USB-6259).
//
// The tests load it by absolute path and hand it to NiDaqmxLibrary::adopt(); the production
// loader never finds it (it is in no system directory). Scripted through
// GesteFakeDaqmx_Set(key, value): devices (0, 1 or 2), reserved (StartTask fails -50103),
// overflow_at (the read that would pass this scan fails -200279 until the task restarts),
// lost_at (from this scan on, -201003), paced (1: samples arrive in real time).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/sim/sample_stream.h"

namespace {

using int32 = std::int32_t;
using uInt32 = std::uint32_t;
using uInt64 = std::uint64_t;
using float64 = double;
using bool32 = std::uint32_t;
using TaskHandle = void*;

constexpr int32 kRse = 10083, kNrse = 10078, kDiff = 10106, kDefault = -1, kVolts = 10348;
constexpr int32 kRising = 10280, kContSamps = 10123;

struct Script {
  int devices = 1;
  bool reserved = false;
  double overflow_at = -1.0;
  double lost_at = -1.0;
  bool paced = false;
};

struct Channel {
  int input = 0;
  double range = 10.0;
  int32 terminal = kRse;
};

struct Task {
  std::vector<Channel> channels;
  double rate = 0.0;
  uInt64 buffer = 0;
  bool running = false;
  bool overflowed = false;
  std::optional<geste::sim::SampleStream> signal;
  std::uint64_t delivered = 0;  // scans read since start
  std::uint64_t made = 0;       // scans the stream has made (all tasks' starts)
  std::chrono::steady_clock::time_point started{};
};

std::mutex g_mutex;
Script g_script;
std::map<TaskHandle, std::unique_ptr<Task>> g_tasks;
std::map<std::string, double> g_counters;
thread_local std::string t_last_error;

int32 failWith(int32 code, std::string text) {
  t_last_error = text + "\nStatus Code: " + std::to_string(code);
  return code;
}

std::vector<std::string> deviceNames() {
  std::vector<std::string> names;
  for (int i = 1; i <= g_script.devices; ++i) names.push_back("Dev" + std::to_string(i));
  return names;
}

bool hasDevice(const std::string& name) {
  const auto names = deviceNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

int32 putString(const std::string& s, char* data, uInt32 size) {
  if (data == nullptr || size == 0) return static_cast<int32>(s.size() + 1);
  if (size < s.size() + 1) {
    return failWith(-200228, "Buffer is too small to fit the string.");
  }
  std::memcpy(data, s.c_str(), s.size() + 1);
  return 0;
}

Task* find(TaskHandle h) {
  auto it = g_tasks.find(h);
  return it == g_tasks.end() ? nullptr : it->second.get();
}

}  // namespace

#define FAKE_EXPORT extern "C" __attribute__((visibility("default")))

FAKE_EXPORT void GesteFakeDaqmx_Reset() {
  std::lock_guard lock(g_mutex);
  g_script = Script{};
  g_tasks.clear();
  g_counters.clear();
}

FAKE_EXPORT void GesteFakeDaqmx_Set(const char* key, double value) {
  std::lock_guard lock(g_mutex);
  const std::string k = key;
  if (k == "devices") g_script.devices = static_cast<int>(value);
  if (k == "reserved") g_script.reserved = value != 0.0;
  if (k == "overflow_at") g_script.overflow_at = value;
  if (k == "lost_at") g_script.lost_at = value;
  if (k == "paced") g_script.paced = value != 0.0;
}

// "tasks" (alive), "starts", "stops", "fill_mode" (of the last read).
FAKE_EXPORT double GesteFakeDaqmx_Get(const char* key) {
  std::lock_guard lock(g_mutex);
  if (std::string(key) == "tasks") return static_cast<double>(g_tasks.size());
  return g_counters[key];
}

FAKE_EXPORT int32 DAQmxGetExtendedErrorInfo(char* errorString, uInt32 bufferSize) {
  return putString(t_last_error, errorString, bufferSize);
}

FAKE_EXPORT int32 DAQmxGetSysDevNames(char* data, uInt32 bufferSize) {
  std::lock_guard lock(g_mutex);
  std::string list;
  for (const std::string& n : deviceNames()) list += (list.empty() ? "" : ", ") + n;
  return putString(list, data, bufferSize);
}

FAKE_EXPORT int32 DAQmxGetDevProductType(const char* device, char* data, uInt32 bufferSize) {
  std::lock_guard lock(g_mutex);
  if (!hasDevice(device)) return failWith(-200220, "Device identifier is invalid.");
  return putString(std::string(device) == "Dev1" ? "USB-6259 (BNC)" : "USB-6009", data, bufferSize);
}

FAKE_EXPORT int32 DAQmxGetDevSerialNum(const char* device, uInt32* data) {
  std::lock_guard lock(g_mutex);
  if (!hasDevice(device)) return failWith(-200220, "Device identifier is invalid.");
  *data = std::string(device) == "Dev1" ? 0x1A2B3C4Du : 0x00C0FFEEu;
  return 0;
}

FAKE_EXPORT int32 DAQmxGetDevAIPhysicalChans(const char* device, char* data, uInt32 bufferSize) {
  std::lock_guard lock(g_mutex);
  if (!hasDevice(device)) return failWith(-200220, "Device identifier is invalid.");
  const int n = std::string(device) == "Dev1" ? 32 : 8;
  std::string list;
  for (int i = 0; i < n; ++i)
    list += (i ? ", " : "") + std::string(device) + "/ai" + std::to_string(i);
  return putString(list, data, bufferSize);
}

FAKE_EXPORT int32 DAQmxCreateTask(const char*, TaskHandle* taskHandle) {
  std::lock_guard lock(g_mutex);
  auto task = std::make_unique<Task>();
  *taskHandle = task.get();
  g_tasks[task.get()] = std::move(task);
  return 0;
}

FAKE_EXPORT int32 DAQmxCreateAIVoltageChan(TaskHandle taskHandle, const char* physicalChannel,
                                           const char*, int32 terminalConfig, float64 minVal,
                                           float64 maxVal, int32 units, const char*) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  const std::string name = physicalChannel ? physicalChannel : "";
  const auto slash = name.find('/');
  if (slash == std::string::npos || !hasDevice(name.substr(0, slash))) {
    return failWith(-200220,
                    "Device identifier is invalid.\nDevice Specified: " + name.substr(0, slash));
  }
  const std::string rest = name.substr(slash + 1);
  int input = -1;
  if (rest.rfind("ai", 0) == 0) input = std::atoi(rest.c_str() + 2);
  if (input < 0 || input > 31 || rest.size() < 3) {
    return failWith(-200170,
                    "Physical channel specified does not exist on this device.\n"
                    "Physical Channel Name: " +
                        rest);
  }
  if (terminalConfig != kRse && terminalConfig != kNrse && terminalConfig != kDiff &&
      terminalConfig != kDefault) {
    return failWith(-200077,
                    "Requested value is not a supported value for this property.\n"
                    "Property: DAQmx_AI_TermCfg");
  }
  if (units != kVolts || !(maxVal > minVal)) {
    return failWith(-200077, "Requested value is not a supported value for this property.");
  }
  const double need = std::max(std::fabs(minVal), std::fabs(maxVal));
  if (need > 10.0 + 1e-9) {
    return failWith(-200077,
                    "Requested value is not a supported value for this property.\n"
                    "Property: DAQmx_AI_Max");
  }
  double range = 10.0;
  for (double r : {10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1}) {
    if (r >= need * (1.0 - 1e-12)) range = r;
  }
  t->channels.push_back({input, range, terminalConfig});
  return 0;
}

FAKE_EXPORT int32 DAQmxCfgSampClkTiming(TaskHandle taskHandle, const char*, float64 rate,
                                        int32 activeEdge, int32 sampleMode, uInt64 samps) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  if (activeEdge != kRising || sampleMode != kContSamps || !(rate > 0.0)) {
    return failWith(-200077, "Requested value is not a supported value for this property.");
  }
  if (rate * static_cast<double>(std::max<std::size_t>(1, t->channels.size())) > 1.25e6) {
    return failWith(-200081, "Sample Clock rate exceeds the maximum for the device.");
  }
  const double divisor = std::max(1.0, std::round(20e6 / rate));
  t->rate = 20e6 / divisor;
  t->buffer = samps;
  return 0;
}

FAKE_EXPORT int32 DAQmxCfgInputBuffer(TaskHandle taskHandle, uInt32 numSampsPerChan) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  t->buffer = numSampsPerChan;
  return 0;
}

FAKE_EXPORT int32 DAQmxGetSampClkRate(TaskHandle taskHandle, float64* data) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  *data = t->rate;
  return 0;
}

FAKE_EXPORT int32 DAQmxStartTask(TaskHandle taskHandle) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  if (g_script.reserved) {
    return failWith(-50103,
                    "The specified resource is reserved. The operation could not be "
                    "completed as specified.");
  }
  if (g_script.lost_at >= 0.0 && static_cast<double>(t->made) >= g_script.lost_at) {
    return failWith(-201003, "Device cannot be accessed.");
  }
  if (t->rate <= 0.0 || t->channels.empty()) {
    return failWith(-200478,
                    "Specified operation cannot be performed when there are no channels "
                    "in the task.");
  }
  if (!t->signal) {
    geste::sim::ScenarioOptions o;
    o.seed = 11;
    o.rate_hz = t->rate;
    o.record_truth_samples = false;
    t->signal.emplace(*geste::sim::SampleStream::create(o));
  }
  t->running = true;
  t->overflowed = false;
  t->delivered = 0;
  t->started = std::chrono::steady_clock::now();
  g_counters["starts"] += 1;
  return 0;
}

FAKE_EXPORT int32 DAQmxStopTask(TaskHandle taskHandle) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  t->running = false;
  g_counters["stops"] += 1;
  return 0;
}

FAKE_EXPORT int32 DAQmxClearTask(TaskHandle taskHandle) {
  std::lock_guard lock(g_mutex);
  if (!g_tasks.erase(taskHandle))
    return failWith(-200088, "Task specified is invalid or does not exist.");
  return 0;
}

FAKE_EXPORT int32 DAQmxGetReadAvailSampPerChan(TaskHandle taskHandle, uInt32* data) {
  std::lock_guard lock(g_mutex);
  Task* t = find(taskHandle);
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  *data = 0;
  if (g_script.paced && t->running) {
    const double due =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t->started).count() *
        t->rate;
    *data = static_cast<uInt32>(std::max(0.0, due - static_cast<double>(t->delivered)));
  }
  return 0;
}

FAKE_EXPORT int32 DAQmxReadAnalogF64(TaskHandle taskHandle, int32 numSampsPerChan, float64 timeout,
                                     bool32 fillMode, float64* readArray, uInt32 arraySizeInSamps,
                                     int32* sampsPerChanRead, bool32*) {
  std::unique_lock lock(g_mutex);
  Task* t = find(taskHandle);
  *sampsPerChanRead = 0;
  if (!t) return failWith(-200088, "Task specified is invalid or does not exist.");
  if (!t->running) return failWith(-200983, "The task is not running.");
  const std::size_t n = t->channels.size();
  if (numSampsPerChan <= 0 || static_cast<std::size_t>(numSampsPerChan) * n > arraySizeInSamps) {
    return failWith(-200229, "Buffer is too small to fit read data.");
  }
  g_counters["fill_mode"] = fillMode;
  if (t->overflowed) {
    return failWith(-200279,
                    "Attempted to read samples that are no longer available. The "
                    "requested sample was previously available, but has since been "
                    "overwritten.");
  }
  std::size_t want = static_cast<std::size_t>(numSampsPerChan);
  bool timed_out = false;
  if (g_script.paced) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    for (;;) {
      const double due =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t->started).count() *
          t->rate;
      const double available = due - static_cast<double>(t->delivered);
      if (available >= static_cast<double>(want)) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        want = static_cast<std::size_t>(std::max(0.0, available));
        timed_out = true;
        break;
      }
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::microseconds(300));
      lock.lock();
      t = find(taskHandle);
      if (!t || !t->running) return failWith(-200983, "The task is not running.");
    }
  }
  // The read that would deliver scan overflow_at finds the buffer overflowed (once).
  if (g_script.overflow_at >= 0.0 && static_cast<double>(t->made) <= g_script.overflow_at &&
      static_cast<double>(t->made + want) > g_script.overflow_at) {
    g_script.overflow_at = -1.0;
    t->overflowed = true;
    // The scans the hardware made while the host was late are gone.
    std::array<double, 7> skip{};
    for (int i = 0; i < 500; ++i) t->signal->next(skip);
    t->made += 500;
    return failWith(-200279, "Attempted to read samples that are no longer available.");
  }
  if (g_script.lost_at >= 0.0 && static_cast<double>(t->made + want) > g_script.lost_at) {
    const auto part =
        static_cast<std::size_t>(std::max(0.0, g_script.lost_at - static_cast<double>(t->made)));
    want = part;
    if (want == 0) return failWith(-201003, "Device cannot be accessed.\nDevice: Dev1");
  }
  std::array<double, 7> v{};
  for (std::size_t s = 0; s < want; ++s) {
    t->signal->next(v);
    for (std::size_t c = 0; c < n; ++c) {
      const Channel& ch = t->channels[c];
      const double x = ch.input < 7 ? v[static_cast<std::size_t>(ch.input)] : 0.0;
      const double lsb = 2.0 * ch.range / 65536.0;
      const double code = std::clamp(std::round(x / lsb), -32768.0, 32767.0);
      const std::size_t at = fillMode == 1 ? s * n + c : c * want + s;
      readArray[at] = code * lsb;
    }
  }
  t->delivered += want;
  t->made += want;
  *sampsPerChanRead = static_cast<int32>(want);
  if (timed_out) {
    return failWith(-200284, "Some or all of the samples requested have not yet been acquired.");
  }
  return 0;
}
