// geste attitude FILE --calibration CALIBRATION.json [--method triad|wahba]
//                [--inclination DEG | --site LAT,LON[,ALT_M[,YYYY-MM-DD]]] [--gravity MPS2]
//                [--lowpass HZ [--order N]] [--prefilter HZ] [--rate HZ] [--columns SPEC]
//                [--lowpass-across-unreliable] [--with-quaternion] [--with-flags]
//                [--with-calibrated] [--with-reliability] [--with-metadata] [--json] -o OUT.csv
// Static mode (the report's inclinometer): roll, pitch and yaw of every sample
// (docs/cli.md: time_s,roll_deg,pitch_deg,yaw_deg, then the optional columns). --lowpass
// filters each reliable stretch on its own (docs/pipeline.md).

#include <memory>

#include "cli/commands.h"
#include "cli/pipeline_cli.h"

namespace geste::cli {

void registerAttitudeCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<PipelineCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "attitude", "Static mode: roll, pitch and yaw of every sample (Z-Y-X, sensor to earth "
                  "NWU) from the calibrated accelerometer and magnetometer, as CSV");
  addPipelineOptions(command, *options);
  command->add_flag("--lowpass-across-unreliable", options->lowpass_across_unreliable,
                    "--lowpass in one pass over every sample, through the moving ones and "
                    "those without an attitude (default: each reliable stretch on its own, "
                    "the unreliable samples left unfiltered)");
  command->add_flag("--with-reliability", options->export_options.reliability,
                    "add reliable (0/1: neither moving nor without an attitude) and filtered "
                    "(0/1: the angles are the low-pass output), last");
  command->callback([options, &exit_status] {
    pipeline::ProcessingOptions processing;
    processing.mode = pipeline::Mode::kStatic;
    exit_status = runPipelineCommand("attitude", *options, std::move(processing));
  });
}

}  // namespace geste::cli
