// geste record --source simulator[:SCENARIO]|replay:FILE|labjack[:SERIAL]|nidaqmx:DEVICE|
//              serial:PORT [--rate HZ] [--duration S] [--speed X] [--format ni-text|lvm]
//              -o SESSION
// Headless recording through the acquisition library (docs/acquisition.md): the source's
// thread feeds a ring that this thread drains into the crash-safe recorder. Progress on
// stderr; Ctrl+C (SIGINT) or SIGTERM ends the file cleanly (exit 0); a second Ctrl+C kills
// at once (the file is still whole up to its last flush). Exit 1 when the path exists, the
// source is not available or the device is lost; 2 for wrong usage.

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/acquisition.h"
#include "acquisition/recorder.h"
#include "acquisition/source_registry.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/model/calibration_json.h"

namespace geste::cli {
namespace {

struct RecordCommandOptions {
  std::string source = "simulator";
  std::optional<double> rate_hz;
  std::optional<double> duration_s;
  double speed = 1.0;
  std::string format;  // "" = from the name: .lvm is LabVIEW, anything else NI text
  std::string output;
  std::uint64_t seed = 1;
  std::vector<std::string> source_options;  // KEY=VALUE
  std::string calibration;
  int decimals = 7;
  bool decimals_given = false;
  std::string variant = "en";
  bool quiet = false;
  bool list = false;
};

std::atomic<int> g_signal{0};

extern "C" void onStopSignal(int signal) {
  g_signal.store(signal);
  // A second Ctrl+C is the default action (terminate): the file stays whole to its last flush.
  std::signal(signal, SIG_DFL);
}

std::string number(double v, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

bool hasLvmName(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  for (char& ch : tail) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return tail == ".lvm";
}

int listSources() {
  for (const acq::SourceFactory& f : acq::SourceRegistry::builtin().factories()) {
    std::cout << f.usage << "\n    " << f.description << '\n';
    if (f.available) {
      if (Status ok = f.available(); !ok) {
        std::cout << "    not available: " << ok.error().message << '\n';
        continue;
      }
    }
    if (f.kind == "simulator") continue;  // its "devices" are the scenarios, named above
    if (!f.list_devices) continue;
    auto devices = f.list_devices();
    if (!devices) {
      std::cout << "    cannot list the devices: " << devices.error().message << '\n';
      continue;
    }
    for (const acq::DeviceInfo& d : *devices) {
      std::cout << "    " << f.kind << ':' << d.id << "  " << d.model;
      if (!d.serial_number.empty()) std::cout << " #" << d.serial_number;
      if (!d.description.empty()) std::cout << "  (" << d.description << ')';
      std::cout << '\n';
    }
  }
  return kExitOk;
}

Result<acq::SourceRequest> makeRequest(const RecordCommandOptions& c) {
  auto request = acq::SourceRequest::parse(c.source);
  if (!request) return request.error();
  request->speed = c.speed;
  request->seed = c.seed;
  for (const std::string& kv : c.source_options) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      return Error::usage("--source-option: expected KEY=VALUE, found " + quoteFound(kv));
    }
    request->options.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  // Replay: a file without a time column takes its rate from --rate, as every reader does.
  if (request->kind == "replay" && c.rate_hz) {
    request->options.emplace_back("rate", number(*c.rate_hz, 17));
  }
  return request;
}

// One progress line: on a terminal rewritten in place, otherwise one line per report.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}
  void report(const acq::Recorder& recorder, double rate_hz, std::optional<double> duration_s,
              bool force = false) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double every_s = tty_ ? 0.25 : 1.0;
    if (!force && std::chrono::duration<double>(now - last_).count() < every_s) return;
    last_ = now;
    std::string line = "geste: recording " + number(static_cast<double>(recorder.samples()) / rate_hz, 4) +
                       " s";
    if (duration_s) line += " of " + number(*duration_s, 4) + " s";
    line += ", " + std::to_string(recorder.samples()) + " samples, " +
            std::to_string(recorder.droppedSamples()) + " dropped";
    if (tty_) {
      std::cerr << '\r' << line << "\x1b[K" << std::flush;
      dirty_ = true;
    } else {
      std::cerr << line << '\n';
    }
  }
  // Ends the rewritten line before anything else is printed.
  void breakLine() {
    if (dirty_) std::cerr << '\n';
    dirty_ = false;
  }

 private:
  bool quiet_;
  bool tty_;
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_{};
};

int runRecord(const RecordCommandOptions& c) {
  if (c.list) return listSources();
  if (c.output.empty()) return reportError(Error::usage("-o SESSION is required"));
  if (c.duration_s && !(*c.duration_s > 0.0 && std::isfinite(*c.duration_s))) {
    return reportError(Error::usage("--duration: expected a positive number of seconds"));
  }
  if (!(c.speed >= 0.0) || !std::isfinite(c.speed)) {
    return reportError(Error::usage("--speed: expected a number >= 0 (0 = as fast as possible)"));
  }
  // The readers pick the LVM reader for a .lvm name, so the name decides when --format is not
  // given, and the two must agree when it is.
  const bool lvm_name = hasLvmName(c.output);
  auto format = acq::parseSessionFormat(c.format.empty() ? (lvm_name ? "lvm" : "ni-text") : c.format);
  if (!format) return reportError(format.error());
  if (lvm_name && *format != acq::SessionFormat::kLvm) {
    return reportError(Error::usage("--format ni-text with a .lvm name: the readers would read it "
                                    "as LabVIEW Measurement (use --format lvm or another name)"));
  }

  // Refused before any device is touched (the recorder's O_EXCL guards the race after).
  const std::string sidecar = acq::sidecarPathFor(c.output);
  std::error_code ec;
  for (const std::string& p : {c.output, sidecar}) {
    if (std::filesystem::exists(p, ec)) {
      return reportError(Error::io(p, "the file exists: a recording never overwrites a file "
                                      "(choose another name or move it away)"));
    }
  }

  std::optional<nlohmann::ordered_json> calibration_json;
  if (!c.calibration.empty()) {
    auto calibration = readCalibrationFile(c.calibration);
    if (!calibration) return reportError(calibration.error());
    calibration_json = nlohmann::ordered_json::parse(calibrationToJson(*calibration));
  }

  auto request = makeRequest(c);
  if (!request) return reportError(request.error());
  auto source = acq::SourceRegistry::builtin().create(*request);
  if (!source) return reportError(source.error());

  const std::optional<double> rate = c.rate_hz;
  auto acquisition = acq::Acquisition::open(
      std::move(*source), [&](const acq::Source& s) -> Result<acq::AcquisitionConfig> {
        acq::AcquisitionConfig config = s.defaultConfig();
        if (rate) config.rate_hz = *rate;
        return config;
      });
  if (!acquisition) return reportError(acquisition.error());
  acq::Acquisition& a = **acquisition;
  acq::Consumer& consumer = a.addConsumer("recorder");
  const double rate_hz = a.applied().rate_hz;

  acq::RecorderOptions ro;
  ro.format = *format;
  ro.variant = c.variant == "fr" ? io::NiTextVariant::kFrench : io::NiTextVariant::kEnglish;
  // A replay keeps the file's own digits unless told otherwise (shortest round trip gives
  // back exactly what the reader parsed).
  ro.value_decimals = c.decimals_given || request->kind != "replay" ? c.decimals : -1;
  if (c.duration_s) {
    ro.end_sample_index = static_cast<std::uint64_t>(std::llround(*c.duration_s * rate_hz));
    if (*ro.end_sample_index == 0) ro.end_sample_index = 1;
  }

  g_signal.store(0);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  if (Status s = a.start(); !s) return reportError(s.error());

  acq::RecordingInfo info;
  info.source = request->text();
  info.device = a.device();
  info.channels = a.applied().requested.channelNames();
  const std::vector<acq::ChannelConfig>& scan = a.applied().requested.channels;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    // An empty physical name is the device's i-th input: say which.
    const std::vector<std::string>& inputs = info.device.physical_channels;
    info.physical.push_back(!scan[i].physical.empty() || i >= inputs.size() ? scan[i].physical
                                                                            : inputs[i]);
    info.units.push_back("V");
  }
  info.ranges_V = a.applied().ranges_V;
  info.rate_hz = rate_hz;
  info.start_utc = a.startUtc();
  info.calibration = calibration_json;
  info.calibration_file = c.calibration;
  info.warnings = a.applied().warnings;
  auto created = acq::Recorder::create(c.output, info, ro);
  if (!created) {
    a.requestStop();
    a.join();
    return reportError(created.error());
  }
  acq::Recorder& recorder = **created;
  for (const std::string& w : info.warnings) std::cerr << "geste: warning: " << w << '\n';

  Progress progress(c.quiet);
  std::optional<acq::Event> final;
  Status written;  // the recorder's first failure (the disk); ok while all is well
  bool stop_sent = false;
  while (!final) {
    if (g_signal.load() != 0 && !stop_sent) {
      a.requestStop();
      stop_sent = true;
    }
    const bool got = consumer.waitPopWith(
        [&](const acq::Packet& p) {
          if (p.kind == acq::PacketKind::kBlock) {
            if (written) written = recorder.append(p.block);
            return;
          }
          if (acq::isFinal(p.event.kind)) {
            final = p.event;
            return;
          }
          recorder.note(p.event);
          progress.breakLine();
          std::cerr << "geste: warning: t = "
                    << number(static_cast<double>(p.event.sample_index) / rate_hz) << " s: "
                    << acq::eventKindName(p.event.kind) << ": " << p.event.textView();
          if (p.event.samples != 0) std::cerr << " (" << p.event.samples << " samples)";
          std::cerr << '\n';
        },
        std::chrono::milliseconds(20));
    if (!got && consumer.drained() && !final) final = a.finalEvent();
    if (written) written = recorder.tick();
    if (!written && !stop_sent) {
      a.requestStop();  // the disk failed: stop, and end the file with the reason
      stop_sent = true;
    }
    if (recorder.complete() && !stop_sent) {
      a.requestStop();
      stop_sent = true;
    }
    progress.report(recorder, rate_hz, c.duration_s);
  }
  a.join();

  acq::EndReason reason = acq::EndReason::kStopped;
  std::string message;
  int status = kExitOk;
  if (!written) {
    reason = acq::EndReason::kError;
    message = written.error().toString();
    status = kExitFailed;
  } else if (recorder.complete()) {
    reason = acq::EndReason::kDuration;
  } else {
    switch (final->kind) {
      case acq::EventKind::kStopped: reason = acq::EndReason::kStopped; break;
      case acq::EventKind::kEnd: reason = acq::EndReason::kSourceEnd; break;
      case acq::EventKind::kDeviceLost:
        reason = acq::EndReason::kDeviceLost;
        message = std::string(final->textView());
        status = kExitFailed;
        break;
      default:
        reason = acq::EndReason::kError;
        message = std::string(final->textView());
        status = kExitFailed;
        break;
    }
  }
  const Status finished = recorder.finish(reason, message);
  progress.report(recorder, rate_hz, c.duration_s, true);
  progress.breakLine();
  if (!finished) return reportError(finished.error());
  if (!c.quiet) {
    std::cerr << "geste: recorded " << c.output << ": " << recorder.samples() << " samples ("
              << number(static_cast<double>(recorder.samples()) / rate_hz, 6) << " s at "
              << number(rate_hz) << " Hz), " << recorder.droppedSamples() << " dropped in "
              << recorder.gaps().size() << " gap(s), end: " << acq::endReasonName(reason)
              << '\n';
  }
  if (status != kExitOk) {
    std::cerr << "geste: " << c.output << ": the recording ended early ("
              << acq::endReasonName(reason) << "): " << message << '\n';
  }
  return status;
}

}  // namespace

void registerRecordCommand(CLI::App& app, int& exit_status) {
  auto c = std::make_shared<RecordCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "record", "record a live source to a session file and its JSON sidecar (crash-safe)");
  cmd->add_option("--source", c->source,
                  "simulator[:SCENARIO] | replay:FILE | labjack[:SERIAL] | nidaqmx:DEVICE | "
                  "serial:PORT (--list-sources shows what this build has)")
      ->capture_default_str();
  cmd->add_option("--rate", c->rate_hz, "scan rate [Hz] (default: the source's own; 200 Hz)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", c->duration_s, "seconds to record (default: until Ctrl+C)");
  cmd->add_option("--speed", c->speed,
                  "simulator and replay: times real time, 0 = as fast as possible")
      ->capture_default_str();
  cmd->add_option("--format", c->format,
                  "session format: ni-text or lvm (default: lvm for a .lvm name, else ni-text)")
      ->check(CLI::IsMember({"ni-text", "lvm"}));
  cmd->add_option("-o,--output", c->output, "the session file to create (never overwritten)");
  cmd->add_option("--seed", c->seed, "simulator: seed of the trajectory and the noise")
      ->capture_default_str();
  cmd->add_option("--source-option", c->source_options,
                  "KEY=VALUE for the source (simulator: seed, device_seed, duration, unplug=S, "
                  "gap=T:N, no_noise=1; replay: columns=SPEC; devices: their driver settings)");
  cmd->add_option("--calibration", c->calibration,
                  "the calibration in use, stored in the sidecar");
  cmd->add_option("--decimals", c->decimals,
                  "digits of the volts (7 carries a 16-bit code; -1 = shortest round trip; "
                  "replay's default)")
      ->check(CLI::Range(-1, 17))
      ->each([c](const std::string&) { c->decimals_given = true; });
  cmd->add_option("--variant", c->variant, "NI text: en (UTF-8, '.') or fr (Windows-1252, ',')")
      ->check(CLI::IsMember({"en", "fr"}))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", c->quiet, "no progress on stderr");
  cmd->add_flag("--list-sources", c->list, "list the sources and devices, then exit");
  cmd->callback([c, &exit_status] { exit_status = runRecord(*c); });
}

}  // namespace geste::cli
