// geste filter FILE (--lowpass HZ | --highpass HZ | --bandpass LO,HI | --bandstop LO,HI)
//              [--order N] [--causal] [--with-metadata] [--rate HZ] [--columns SPEC] -o OUT.csv
// Butterworth filtering of every channel of a session (docs/cli.md): zero-phase by default,
// as the report's figures; the output CSV has the input's columns, filtered, time untouched.

#include <charconv>
#include <cmath>
#include <memory>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/common/version.h"
#include "core/dsp/session_filter.h"
#include "core/io/csv_writer.h"

namespace geste::cli {
namespace {

struct FilterCommandOptions {
  SessionInput input;
  double lowpass_hz = 0.0;   // --lowpass [Hz]
  double highpass_hz = 0.0;  // --highpass [Hz]
  std::string bandpass;      // --bandpass LO,HI [Hz]
  std::string bandstop;      // --bandstop LO,HI [Hz]
  int order = 5;             // --order (docs/cli.md's default)
  bool causal = false;       // --causal
  bool with_metadata = false;
  std::string output;        // -o
};

// Exactly one of the four filter kinds, turned into the dsp options.
Result<dsp::SessionFilterOptions> filterOptions(const FilterCommandOptions& o,
                                                const CLI::App& command) {
  const bool low = command.count("--lowpass") > 0;
  const bool high = command.count("--highpass") > 0;
  const bool pass = command.count("--bandpass") > 0;
  const bool stop = command.count("--bandstop") > 0;
  if (int(low) + int(high) + int(pass) + int(stop) != 1) {
    return Error::usage("expected exactly one of --lowpass HZ, --highpass HZ, --bandpass LO,HI "
                        "or --bandstop LO,HI");
  }
  dsp::SessionFilterOptions options;
  options.order = o.order;
  options.zero_phase = !o.causal;
  if (low || high) {
    options.type = low ? dsp::FilterType::kLowPass : dsp::FilterType::kHighPass;
    options.cutoff_hz = low ? o.lowpass_hz : o.highpass_hz;
    return options;
  }
  options.type = pass ? dsp::FilterType::kBandPass : dsp::FilterType::kBandStop;
  auto band = dsp::parseBandHz(pass ? o.bandpass : o.bandstop);
  if (!band) {
    Error e = band.error();
    e.message = std::string(pass ? "--bandpass: " : "--bandstop: ") + e.message;
    return e;
  }
  options.low_hz = band->first;
  options.high_hz = band->second;
  return options;
}

// The input's own column headers where it had them, so a script finds its columns again.
std::vector<io::CsvColumn> outputColumns(const Session& session) {
  std::vector<io::CsvColumn> columns;
  for (const Channel& c : session.channels) {
    std::string name = !c.source_name.empty() ? c.source_name
                       : c.unit.empty()       ? c.name
                                              : c.name + " (" + c.unit + ")";
    columns.push_back({std::move(name), c.values});
  }
  return columns;
}

int runFilter(const FilterCommandOptions& o, const CLI::App& command) {
  auto options = filterOptions(o, command);
  if (!options) return reportError(options.error());
  auto session = loadSession(o.input);
  if (!session) return reportError(session.error());
  auto filtered = dsp::filterSession(*session, *options);
  if (!filtered) return reportError(filtered.error());
  io::CsvWriteOptions write;
  write.threads = o.input.threads;
  if (o.with_metadata) {
    write.metadata = {{"software", std::string("geste ") + kVersion},
                      {"source", session->source_path},
                      {"filter", dsp::describeFilter(*options)}};
  }
  if (Status s = io::writeCsv(o.output, filtered->time, outputColumns(*filtered), write); !s) {
    return reportError(s.error());
  }
  return kExitOk;
}

// CLI::PositiveNumber's message prints the largest double; this one says what is wrong.
CLI::Validator positiveHz() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ec == std::errc() && r.ptr == end && std::isfinite(v) && v > 0.0) return {};
        return "expected a frequency above 0 Hz, found " + text;
      },
      "HZ > 0");
}

}  // namespace

void registerFilterCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<FilterCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "filter", "Butterworth-filter every channel of a session (zero-phase unless --causal) and "
                "write it as CSV, time untouched");
  addSessionInputOptions(command, options->input);
  command->add_option("--lowpass", options->lowpass_hz, "low-pass cut-off (-3 dB) [Hz]")
      ->check(positiveHz());
  command->add_option("--highpass", options->highpass_hz, "high-pass cut-off (-3 dB) [Hz]")
      ->check(positiveHz());
  command->add_option("--bandpass", options->bandpass, "band-pass edges LO,HI [Hz]");
  command->add_option("--bandstop", options->bandstop, "band-stop edges LO,HI [Hz]");
  command->add_option("--order", options->order, "Butterworth order (band filters: per edge)")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  command->add_flag("--causal", options->causal,
                    "filter forwards only, as a live display would (phase delay), instead of "
                    "zero-phase forward-backward");
  command->add_flag("--with-metadata", options->with_metadata,
                    "write '# key: value' lines (software, source, filter) before the header");
  command->add_option("-o,--output", options->output, "output CSV file")->required();
  command->callback([options, command, &exit_status] {
    exit_status = runFilter(*options, *command);
  });
}

}  // namespace geste::cli
