#include "acquisition/source_registry.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "acquisition/labjack_source.h"
#include "acquisition/nidaqmx_source.h"
#include "acquisition/replay_source.h"
#include "acquisition/serial_source.h"
#include "acquisition/simulator_source.h"
#include "core/model/channel_names.h"
#include "core/sim/scenario_options.h"

namespace geste::acq {

Result<SourceRequest> SourceRequest::parse(std::string_view text) {
  SourceRequest request;
  const std::size_t colon = text.find(':');
  request.kind = std::string(text.substr(0, colon));
  if (colon != std::string_view::npos) request.argument = std::string(text.substr(colon + 1));
  if (request.kind.empty()) {
    return Error::usage("--source: expected KIND[:ARGUMENT] (e.g. simulator, replay:FILE), found '" +
                        std::string(text) + "'");
  }
  return request;
}

std::string SourceRequest::text() const {
  return argument.empty() ? kind : kind + ":" + argument;
}

void SourceRegistry::add(SourceFactory factory) {
  auto it = std::find_if(factories_.begin(), factories_.end(),
                         [&](const SourceFactory& f) { return f.kind == factory.kind; });
  if (it != factories_.end()) {
    *it = std::move(factory);
  } else {
    factories_.push_back(std::move(factory));
  }
}

const SourceFactory* SourceRegistry::find(std::string_view kind) const {
  for (const SourceFactory& f : factories_) {
    if (f.kind == kind) return &f;
  }
  return nullptr;
}

Result<std::unique_ptr<Source>> SourceRegistry::create(const SourceRequest& request) const {
  const SourceFactory* factory = find(request.kind);
  if (!factory) {
    std::string known;
    for (const SourceFactory& f : factories_) known += (known.empty() ? "" : ", ") + f.usage;
    return Error::usage("--source: unknown source '" + request.kind + "'; known: " + known);
  }
  if (factory->needs_argument && request.argument.empty()) {
    return Error::usage("--source: expected " + factory->usage + ", found '" + request.kind + "'");
  }
  if (factory->available) {
    if (Status ok = factory->available(); !ok) return ok.error();
  }
  return factory->create(request);
}

const SourceRegistry& SourceRegistry::builtin() {
  static const SourceRegistry registry = [] {
    SourceRegistry r;
    registerBuiltinSources(r);
    return r;
  }();
  return registry;
}

namespace {

// "calibration, static, ..." (appended piece by piece: GCC 12 warns falsely about
// `"" + std::string` in a loop).
std::string scenarioList(std::string_view separator) {
  std::string names;
  for (std::string_view n : sim::scenarioNames()) {
    if (!names.empty()) names.append(separator);
    names.append(n);
  }
  return names;
}

SourceFactory simulatorFactory() {
  SourceFactory f;
  f.kind = "simulator";
  f.usage = "simulator[:SCENARIO]";
  f.description =
      "the medallion simulator in real time (no hardware; scenarios: " + scenarioList(", ") + ")";
  f.available = [] { return Status{}; };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> {
    std::vector<DeviceInfo> devices;
    for (std::string_view name : sim::scenarioNames()) {
      SimulatorSourceOptions o;
      o.scenario.scenario = *sim::scenarioFromName(name);
      devices.push_back(SimulatorSource(o).device());
    }
    return devices;
  };
  f.create = [](const SourceRequest& request) -> Result<std::unique_ptr<Source>> {
    SimulatorSourceOptions o;
    const std::string name = request.argument.empty() ? "static" : request.argument;
    const auto scenario = sim::scenarioFromName(name);
    if (!scenario) {
      return Error::usage("--source simulator:SCENARIO: unknown scenario " + quoteFound(name) +
                          " (known: " + scenarioList(" ") + ")");
    }
    o.scenario.scenario = *scenario;
    o.scenario.seed = request.seed;
    o.speed = request.speed;
    if (Status s = applySimulatorOptions(request.options, o); !s) return s.error();
    return std::unique_ptr<Source>(std::make_unique<SimulatorSource>(std::move(o)));
  };
  return f;
}

SourceFactory replayFactory() {
  SourceFactory f;
  f.kind = "replay";
  f.usage = "replay:FILE";
  f.description = "a recorded session streamed again (NI text, LabVIEW .lvm, CSV)";
  f.needs_argument = true;
  f.available = [] { return Status{}; };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> { return std::vector<DeviceInfo>{}; };
  f.create = [](const SourceRequest& request) -> Result<std::unique_ptr<Source>> {
    ReplaySourceOptions o;
    o.path = request.argument;
    o.speed = request.speed;
    for (const auto& [key, value] : request.options) {
      if (key == "rate") {
        double rate = 0.0;
        const auto r = std::from_chars(value.data(), value.data() + value.size(), rate);
        if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !(rate > 0.0) ||
            !std::isfinite(rate)) {
          return Error::usage("--source-option rate: expected a rate in Hz, found " +
                              quoteFound(value));
        }
        o.read.rate_hz = rate;
      } else if (key == "columns") {
        auto spec = parseColumnSpec(value);
        if (!spec) return spec.error();
        o.read.columns = std::move(*spec);
      } else {
        return Error::usage("--source-option: replay knows rate and columns, not " +
                            quoteFound(key));
      }
    }
    std::string why;
    if (!o.isValid(&why)) return Error::usage("replay: " + why);
    return std::unique_ptr<Source>(std::make_unique<ReplaySource>(std::move(o)));
  };
  return f;
}

// The LabJack U6 over libusb: available when this build has libusb and it starts; a missing
// device, or one the user may not open, is open()'s message (it names the udev rule).
SourceFactory labjackFactory() {
  SourceFactory f;
  f.kind = "labjack";
  f.usage = "labjack[:SERIAL]";
  f.description = "LabJack U6 over USB (libusb); SERIAL picks one of several";
  f.available = []() -> Status {
    auto bus = makeLibusbBus();
    if (!bus) return bus.error();
    return {};
  };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> {
    auto bus = makeLibusbBus();
    if (!bus) return bus.error();
    return LabJackSource::listDevices(**bus);
  };
  f.create = [](const SourceRequest& request) -> Result<std::unique_ptr<Source>> {
    auto options = labjackOptionsFor(request.argument, request.options);
    if (!options) return options.error();
    auto bus = makeLibusbBus();
    if (!bus) return bus.error();
    return std::unique_ptr<Source>(std::make_unique<LabJackSource>(*bus, std::move(*options)));
  };
  return f;
}

// NI-DAQmx, loaded once from the system's library directories (nidaqmx_api.h).
const Result<std::shared_ptr<const daqmx::NiDaqmxLibrary>>& systemNiDaqmx() {
  static const Result<std::shared_ptr<const daqmx::NiDaqmxLibrary>> library =
      daqmx::NiDaqmxLibrary::loadFromSystem();
  return library;
}

SourceFactory nidaqmxFactory() {
  SourceFactory f;
  f.kind = "nidaqmx";
  f.usage = "nidaqmx:DEVICE";
  f.description = "National Instruments DAQ through NI-DAQmx (DEVICE as in NI MAX: Dev1)";
  f.needs_argument = true;
  f.available = []() -> Status {
    if (!systemNiDaqmx()) return systemNiDaqmx().error();
    return {};
  };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> {
    if (!systemNiDaqmx()) return systemNiDaqmx().error();
    return NiDaqmxSource::listDevices(**systemNiDaqmx());
  };
  f.create = [](const SourceRequest& request) -> Result<std::unique_ptr<Source>> {
    auto options = nidaqmxOptionsFor(request.argument, request.options);
    if (!options) return options.error();
    if (!systemNiDaqmx()) return systemNiDaqmx().error();
    return std::unique_ptr<Source>(
        std::make_unique<NiDaqmxSource>(*systemNiDaqmx(), std::move(*options)));
  };
  return f;
}

// A board sending Geste serial frames; the ports are listed, the user names one.
SourceFactory serialFactory() {
  SourceFactory f;
  f.kind = "serial";
  f.usage = "serial:PORT";
  f.description = "a microcontroller ADC board sending Geste serial frames (USB-CDC or UART)";
  f.needs_argument = true;
  f.available = [] { return Status{}; };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> {
    std::vector<DeviceInfo> devices;
    for (const SerialPortInfo& p : listSerialPorts()) {
      DeviceInfo d;
      d.id = p.stable_path.empty() ? p.path : p.stable_path;
      d.model = "serial port";
      d.description = p.stable_path.empty() ? p.path : p.path + ", stable name";
      devices.push_back(d);
    }
    return devices;
  };
  f.create = [](const SourceRequest& request) -> Result<std::unique_ptr<Source>> {
    auto options = serialOptionsFor(request.argument, request.options);
    if (!options) return options.error();
    return std::unique_ptr<Source>(std::make_unique<SerialSource>(std::move(*options)));
  };
  return f;
}

}  // namespace

void registerBuiltinSources(SourceRegistry& registry) {
  registry.add(simulatorFactory());
  registry.add(replayFactory());
  registry.add(labjackFactory());
  registry.add(nidaqmxFactory());
  registry.add(serialFactory());
}

}  // namespace geste::acq
