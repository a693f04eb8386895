// geste simulate SCENARIO [--seed N] [--rate HZ] -o SESSION [--truth TRUTH] [options]
// The medallion simulator (docs/simulator.md): writes a session of voltages as NI text (or CSV
// when SESSION ends in .csv) and, on request, its ground truth.

#include <cctype>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/io/csv_writer.h"
#include "core/io/ni_text_writer.h"
#include "core/sim/simulator.h"
#include "core/sim/truth_io.h"

namespace geste::cli {
namespace {

struct SimulateCommandOptions {
  std::string scenario;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> device_seed;
  double rate_hz = 200.0;
  std::optional<double> duration_s;
  std::string output;
  std::string truth;            // .csv → per-sample CSV, else JSON
  std::string truth_csv;
  std::string truth_calibration;
  std::string variant = "en";
  std::string noise = "on";
  bool no_noise = false;
  bool no_bandwidth = false;
  bool no_quantize = false;
  bool full_model = false;
  double inclination_deg = kSeedInclination_deg;
  double gravity_mps2 = kSeedGravity_mps2;
  bool hemisphere = false;
  std::optional<double> mass_kg;
  std::optional<int> reps;
  std::optional<double> velocity_loss_pct;
  std::optional<double> pause_s;
  std::optional<int> draw_jerks;
  std::optional<double> clock_lead_s;
  std::optional<int> cycles;
  std::vector<std::string> disturb;  // "T0,T1,RATIO"
  std::string start;                 // YYYY-MM-DDTHH:MM:SS[.mmm]
  int decimals = 7;
  std::string shaker_axis = "z";
  double shaker_frequency_hz = 50.0;
  double shaker_amplitude_mps2 = 1.0;
};

bool endsWith(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  if (s.size() < x.size()) return false;
  std::string tail = s.substr(s.size() - x.size());
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == x;
}

Status parseStart(const std::string& text, io::NiTextWriteOptions& o) {
  int n = 0;
  int ms = 0;
  const int got = std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &o.year, &o.month, &o.day,
                              &o.hour, &o.minute, &o.second, &n);
  if (got != 6) return Error::usage("--start: expected YYYY-MM-DDTHH:MM:SS[.mmm], found " + quoteFound(text));
  const std::string rest = text.substr(static_cast<std::size_t>(n));
  if (!rest.empty()) {
    int m = 0;
    if (rest.size() != 4 || std::sscanf(rest.c_str(), ".%3d%n", &ms, &m) != 1 || m != 4) {
      return Error::usage("--start: expected .mmm after the seconds, found " + quoteFound(rest));
    }
  }
  o.millisecond = ms;
  std::string why;
  if (!o.isValid(&why)) return Error::usage("--start: " + why);
  return {};
}

Result<sim::ExtraDisturbance> parseDisturb(const std::string& text) {
  sim::ExtraDisturbance d;
  int n = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%n", &d.start_s, &d.end_s, &d.peak_ratio, &n) != 3 ||
      static_cast<std::size_t>(n) != text.size()) {
    return Error::usage("--disturb: expected START_S,END_S,RATIO, found " + quoteFound(text));
  }
  return d;
}

int runSimulate(const SimulateCommandOptions& c) {
  sim::ScenarioOptions o;
  const auto scenario = sim::scenarioFromName(c.scenario);
  if (!scenario) return reportError(Error::usage("unknown scenario " + quoteFound(c.scenario)));
  o.scenario = *scenario;
  o.seed = c.seed;
  o.device_seed = c.device_seed;
  o.rate_hz = c.rate_hz;
  o.duration_s = c.duration_s;
  o.gravity_mps2 = c.gravity_mps2;
  o.inclination_deg = c.inclination_deg;
  o.chain.noise = !(c.no_noise || c.noise == "off");
  o.chain.bandwidth = !c.no_bandwidth;
  o.chain.quantize = !c.no_quantize;
  o.device.full_model = c.full_model;
  o.calibration.hemisphere = c.hemisphere;
  if (c.mass_kg) o.lifting.mass_kg = *c.mass_kg;
  if (c.reps) o.lifting.reps = *c.reps;
  if (c.velocity_loss_pct) o.lifting.velocity_loss_pct = *c.velocity_loss_pct;
  if (c.pause_s) o.lifting.pause_s = *c.pause_s;
  if (c.draw_jerks) o.archery.draw_jerks = *c.draw_jerks;
  if (c.clock_lead_s) o.archery.bow_clock_lead_s = *c.clock_lead_s;
  if (c.cycles) o.cyclic.cycles = *c.cycles;
  o.shaker.axis = c.shaker_axis[0] - 'x';
  o.shaker.frequency_hz = c.shaker_frequency_hz;
  o.shaker.amplitude_mps2 = c.shaker_amplitude_mps2;
  for (const std::string& d : c.disturb) {
    auto window = parseDisturb(d);
    if (!window) return reportError(window.error());
    o.extra_disturbances.push_back(*window);
  }
  const bool truth_csv = !c.truth_csv.empty() || endsWith(c.truth, ".csv");
  o.record_truth_samples = truth_csv;

  io::NiTextWriteOptions w;
  w.variant = c.variant == "fr" ? io::NiTextVariant::kFrench : io::NiTextVariant::kEnglish;
  w.value_decimals = c.decimals;
  if (!c.start.empty()) {
    if (Status st = parseStart(c.start, w); !st) return reportError(st.error());
  }
  std::string why;
  if (!w.isValid(&why)) return reportError(Error::usage(why));

  auto simulated = sim::simulate(o);
  if (!simulated) return reportError(simulated.error());
  const Status written = endsWith(c.output, ".csv")
                             ? io::writeSessionCsv(c.output, simulated->session)
                             : io::writeNiText(simulated->session, c.output, w);
  if (!written) return reportError(written.error());
  if (!c.truth.empty()) {
    const Status st = endsWith(c.truth, ".csv") ? sim::writeTruthCsv(c.truth, *simulated)
                                                 : sim::writeTruthJson(c.truth, *simulated);
    if (!st) return reportError(st.error());
  }
  if (!c.truth_csv.empty()) {
    if (Status st = sim::writeTruthCsv(c.truth_csv, *simulated); !st) return reportError(st.error());
  }
  if (!c.truth_calibration.empty()) {
    if (Status st = sim::writeTrueCalibration(c.truth_calibration, simulated->truth); !st) {
      return reportError(st.error());
    }
  }
  return kExitOk;
}

}  // namespace

void registerSimulateCommand(CLI::App& app, int& exit_status) {
  auto c = std::make_shared<SimulateCommandOptions>();
  std::string names;
  for (std::string_view n : sim::scenarioNames()) names += (names.empty() ? "" : "|") + std::string(n);
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate a medallion session with known ground truth (docs/simulator.md)");
  cmd->add_option("SCENARIO", c->scenario, names)
      ->required()
      ->check(CLI::IsMember(std::vector<std::string>(sim::scenarioNames().begin(),
                                                     sim::scenarioNames().end())));
  cmd->add_option("-o,--output", c->output,
                  "session file: NI text (any name), or CSV when it ends in .csv")
      ->required();
  cmd->add_option("--seed", c->seed, "seed of the trajectory layout and the noise")
      ->capture_default_str();
  cmd->add_option("--device-seed", c->device_seed,
                  "seed of the simulated device's calibration (default: --seed); one device "
                  "seed for several sessions gives them one true calibration");
  cmd->add_option("--rate", c->rate_hz, "output sample rate [Hz]")
      ->check(CLI::Range(1.0, 1e5))
      ->capture_default_str();
  cmd->add_option("--duration", c->duration_s,
                  "session length [s] (default: the scenario's own; calibration 75 s)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--truth", c->truth,
                  "ground truth: per-sample CSV if the name ends in .csv, else JSON");
  cmd->add_option("--truth-csv", c->truth_csv, "per-sample ground truth CSV (with --truth JSON)");
  cmd->add_option("--truth-calibration", c->truth_calibration,
                  "the device's true calibration as a geste-calibration JSON file");
  cmd->add_option("--variant", c->variant,
                  "NI text variant: en (UTF-8, '.', LF) or fr (Windows-1252, ',', CRLF)")
      ->check(CLI::IsMember({"en", "fr"}))
      ->capture_default_str();
  cmd->add_option("--noise", c->noise, "output noise (0.7 mV accel, 1 mV mag, 0.2 mV Vcc)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_flag("--no-noise", c->no_noise, "same as --noise off");
  cmd->add_flag("--no-bandwidth", c->no_bandwidth, "skip the 200 Hz analog low-pass");
  cmd->add_flag("--no-quantize", c->no_quantize, "skip the 16-bit ±10 V quantization");
  cmd->add_flag("--full-model", c->full_model,
                "3x3 K: axes misaligned up to 2°, 1 % cross-axis (default: Eq. 3, diagonal)");
  cmd->add_option("--inclination", c->inclination_deg, "magnetic inclination [deg]")
      ->check(CLI::Range(-90.0, 90.0))
      ->capture_default_str();
  cmd->add_option("--gravity", c->gravity_mps2, "gravity [m/s²]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--hemisphere", c->hemisphere,
                "calibration: tumble over half the sphere only (never upside down)");
  cmd->add_option("--mass", c->mass_kg, "lifting: bar mass [kg] (default 40)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--reps", c->reps, "lifting: reps in the set (default 5)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--velocity-loss", c->velocity_loss_pct,
                  "lifting: the last rep this much slower than the first [%] (default 0)")
      ->check(CLI::Range(0.0, 89.0));
  cmd->add_option("--pause", c->pause_s,
                  "lifting: still pause between reps [s] (default 2; 0 = touch and go)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--draw-jerks", c->draw_jerks,
                  "archery, archery-bow: stick-slip jerks in the end of the draw (default 0: "
                  "a smooth draw)")
      ->check(CLI::Range(0, 20));
  cmd->add_option("--clock-lead", c->clock_lead_s,
                  "archery-bow: the bow's recording started this long before the wrist's [s] "
                  "(default 0.37)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--cycles", c->cycles, "cyclic: strokes after the start signal (default 20)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--disturb", c->disturb,
                  "magnetic disturbance window START_S,END_S,RATIO (|H| up to RATIO x); "
                  "repeatable, any scenario");
  cmd->add_option("--start", c->start,
                  "date and start time written in the header, YYYY-MM-DDTHH:MM:SS[.mmm] "
                  "(default 2026-12-13T10:31:12.345)");
  cmd->add_option("--decimals", c->decimals,
                  "decimals of the voltages (7 carries a 16-bit code exactly; -1 = shortest "
                  "round trip)")
      ->check(CLI::Range(-1, 17))
      ->capture_default_str();
  cmd->add_option("--axis", c->shaker_axis, "shaker: sensor axis")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  cmd->add_option("--frequency", c->shaker_frequency_hz, "shaker: frequency [Hz]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--amplitude", c->shaker_amplitude_mps2, "shaker: acceleration amplitude [m/s²]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([c, &exit_status] { exit_status = runSimulate(*c); });
}

}  // namespace geste::cli
