#pragma once
// What `geste attitude` and `geste dynamic` share: the options that become a
// pipeline::ProcessingOptions (calibration, method, Earth references, filters), the output
// flags, and the run itself — read, process, write the CSV atomically, warnings on stderr, an
// optional --json summary on stdout. The commands themselves only add their mode's options.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "cli/cli_common.h"
#include "core/pipeline/export.h"
#include "core/pipeline/processing_options.h"

namespace geste::cli {

struct PipelineCommandOptions {
  SessionInput input;
  std::string calibration;               // --calibration FILE ("" = none)
  std::string method = "triad";          // --method triad|wahba
  std::optional<double> inclination_deg;  // --inclination [deg]
  std::optional<double> gravity_mps2;    // --gravity [m/s²]
  std::string site;                      // --site LAT,LON[,ALT_M[,DATE]]
  bool true_north = false;               // --true-north (needs --site)
  double lowpass_hz = 0.0;               // --lowpass [Hz], 0 = off
  double prefilter_hz = 0.0;             // --prefilter [Hz], 0 = off
  int order = 5;                         // --order
  bool causal = false;                   // --causal
  bool lowpass_across_unreliable = false;  // --lowpass-across-unreliable (attitude)
  pipeline::ExportOptions export_options;  // --with-quaternion, --with-flags, ...
  bool with_metadata = false;            // --with-metadata
  bool json = false;                     // --json
  std::string output;                    // -o
};

// Adds FILE, --rate, --columns, --profile and every option above to `command`.
void addPipelineOptions(CLI::App* command, PipelineCommandOptions& options);

// Parses the options into `processing` (method, references, filters, profile); usage errors
// only (no file is read).
Status fillProcessingOptions(const PipelineCommandOptions& options,
                             pipeline::ProcessingOptions& processing);

// Reads the calibration and the session, runs the pipeline, writes the CSV; returns the exit
// status. `processing` has the mode's own options set already.
int runPipelineCommand(const char* command_name, const PipelineCommandOptions& options,
                       pipeline::ProcessingOptions processing);

// CLI11 validators with messages that say what is wrong.
CLI::Validator finiteNumber();
CLI::Validator positiveNumber(const char* unit);

}  // namespace geste::cli
