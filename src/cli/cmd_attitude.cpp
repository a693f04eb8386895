// geste attitude FILE --calibration CALIBRATION.json [--method triad|wahba]
//                [--inclination DEG | --site LAT,LON[,ALT_M[,YYYY-MM-DD]]] [--gravity MPS2]
//                [--lowpass HZ [--order N]] [--prefilter HZ] [--rate HZ] [--columns SPEC]
//                [--with-quaternion] [--with-flags] [--with-calibrated] [--with-metadata]
//                [--json] -o OUT.csv
// Static mode (the report's inclinometer): roll, pitch and yaw of every sample
// (docs/cli.md: time_s,roll_deg,pitch_deg,yaw_deg, then the optional columns).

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
  command->callback([options, &exit_status] {
    pipeline::ProcessingOptions processing;
    processing.mode = pipeline::Mode::kStatic;
    exit_status = runPipelineCommand("attitude", *options, std::move(processing));
  });
}

}  // namespace geste::cli
