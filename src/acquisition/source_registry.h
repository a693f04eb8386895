#pragma once
// The --source words and the factories behind them. `geste record --source KIND[:ARGUMENT]`,
// the workbench's live panel and the tests all create sources through one registry, so a
// driver added here is available everywhere at once (docs/acquisition.md, "Adding a source").
//
// An explicit registry filled by registerBuiltinSources() was preferred to self-registering
// static objects: the linker drops unreferenced objects from static libraries, so a factory
// in its own .cpp could silently vanish from the build.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acquisition/source.h"
#include "core/common/result.h"

namespace geste::acq {

// A parsed --source plus the options every source may use.
struct SourceRequest {
  std::string kind;      // "simulator", "replay", ...
  std::string argument;  // what followed the first ':' (scenario, file, serial, device, port)
  double speed = 1.0;    // paced sources: times real time; 0 = as fast as possible [-]
  std::uint64_t seed = 1;  // simulator: trajectory layout and noise
  // Any further setting a source understands as key/value text (replay: "columns", "rate").
  std::vector<std::pair<std::string, std::string>> options;

  // "simulator", "simulator:archery", "replay:/data/s.txt", "nidaqmx:Dev1". Splits at the
  // first ':' (a Windows path after "replay:" keeps its own ':').
  static Result<SourceRequest> parse(std::string_view text);
  std::string text() const;  // kind[:argument], as parsed
};

struct SourceFactory {
  std::string kind;         // the --source word
  std::string usage;        // "simulator[:SCENARIO]", "replay:FILE"
  std::string description;  // one line for `geste record --help` and the device list
  bool needs_argument = false;
  // Ok when this build and machine can make the source; otherwise an Error whose one-line
  // message says what is missing and how to get it ("libusb-1.0 not found: apt-get install
  // libusb-1.0-0 ...", "this source is not available in this build").
  std::function<Status()> available;
  // The devices present now (empty list = none found). Not called when available() fails.
  std::function<Result<std::vector<DeviceInfo>>()> list_devices;
  // A new, not yet opened source for the request.
  std::function<Result<std::unique_ptr<Source>>(const SourceRequest&)> create;
};

class SourceRegistry {
 public:
  // Adds or replaces the factory of `factory.kind`.
  void add(SourceFactory factory);
  const SourceFactory* find(std::string_view kind) const;
  const std::vector<SourceFactory>& factories() const { return factories_; }

  // Finds the factory, checks its availability and the argument, and creates the source.
  // Errors: kUsage for an unknown kind or a missing argument (naming the known kinds),
  // the factory's own Error when the source is not available or cannot be made.
  Result<std::unique_ptr<Source>> create(const SourceRequest& request) const;

  // The registry with every source this build knows (simulator, replay, and the device
  // drivers, available or not).
  static const SourceRegistry& builtin();

 private:
  std::vector<SourceFactory> factories_;
};

// Fills `registry` with the sources of this build; device drivers add their factories here.
void registerBuiltinSources(SourceRegistry& registry);

}  // namespace geste::acq
