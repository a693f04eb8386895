#include "acquisition/source_registry.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "acquisition/replay_source.h"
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

// A device kind whose driver this build does not contain: listed, so the word is known and
// the message says what is missing, but never created.
SourceFactory missingDriver(std::string kind, std::string usage, std::string description,
                            std::string what_is_missing) {
  SourceFactory f;
  f.kind = kind;
  f.usage = std::move(usage);
  f.description = std::move(description);
  f.needs_argument = false;
  f.available = [kind, what_is_missing]() -> Status {
    return Error::input("the " + kind + " source is not available in this build: " +
                        what_is_missing);
  };
  f.list_devices = []() -> Result<std::vector<DeviceInfo>> { return std::vector<DeviceInfo>{}; };
  f.create = [kind](const SourceRequest&) -> Result<std::unique_ptr<Source>> {
    return Error::input("the " + kind + " source is not available in this build");
  };
  return f;
}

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

}  // namespace

void registerBuiltinSources(SourceRegistry& registry) {
  registry.add(simulatorFactory());
  registry.add(replayFactory());
  registry.add(missingDriver("labjack", "labjack[:SERIAL]", "LabJack U6 over USB (libusb)",
                             "Geste was built without the LabJack U6 driver (it needs "
                             "libusb-1.0: apt-get install libusb-1.0-0-dev, then rebuild)"));
  registry.add(missingDriver("nidaqmx", "nidaqmx:DEVICE", "National Instruments DAQ (NI-DAQmx)",
                             "Geste was built without NI-DAQmx (install NI-DAQmx from ni.com, "
                             "then rebuild)"));
  registry.add(missingDriver("serial", "serial:PORT", "a serial ADC board (Geste frame protocol)",
                             "Geste was built without the serial-board driver"));
}

}  // namespace geste::acq
