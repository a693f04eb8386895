// geste orientation FILE --filter vqf|vqf-offline|madgwick|mahony [--6d] [--calibration CAL.json]
//                   [--gyro-calibration none|bias|full] [--with-acceleration [--kinematics]]
//                   [--with-bias] [--with-flags] [--with-calibrated] [--with-metadata] [--json]
//                   -o OUT.csv
// Free 3-D orientation of a 9-axis (or, --6d, 6-axis) recording through the pipeline's fusion
// mode (the workbench runs the same code with the same options): a session with gx gy gz
// channels (CSV/TSV, NI text, LVM; units from the headers or --acc-unit/--gyr-unit/--mag-unit)
// or an HDF5 file in the BROAD layout. Writes time_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg: the
// quaternion maps sensor → earth (NWU, magnetic north; with --6d the heading is the gyroscope's
// own), the angles are Z-Y-X of the same rotation (docs/fusion.md).

#include <memory>

#include "cli/commands.h"
#include "cli/fusion_cli.h"
#include "cli/pipeline_cli.h"

namespace geste::cli {
namespace {

struct OrientationCommandOptions {
  PipelineCommandOptions common;
  FusionCliOptions fusion;
  fusion::ImuUnitOptions units;
  std::string gyro_calibration = "none";  // --gyro-calibration none|bias|full
  bool kinematics = false;                // --kinematics
  bool no_zupt = false;                   // --no-zupt
};

int runOrientation(const OrientationCommandOptions& o) {
  if (o.common.lowpass_hz > 0.0) {
    return reportError(Error::usage("--lowpass filters the static and dynamic modes' outputs; "
                                    "the fusion filters are tuned by --tau-acc / --tau-mag "
                                    "(use --prefilter to low-pass the input channels)"));
  }
  if (o.kinematics && !o.common.export_options.acceleration) {
    return reportError(Error::usage("--kinematics adds velocity and position to the "
                                    "acceleration columns: add --with-acceleration"));
  }
  pipeline::ProcessingOptions processing;
  processing.mode = pipeline::Mode::kFusion;
  auto filter = toFusionOptions(o.fusion);
  if (!filter) return reportError(filter.error());
  processing.fusion.filter = *filter;
  processing.fusion.units = o.units;
  processing.fusion.gyro_calibration =
      o.gyro_calibration == "none"   ? pipeline::GyroCalibrationMode::kNone
      : o.gyro_calibration == "full" ? pipeline::GyroCalibrationMode::kFull
                                     : pipeline::GyroCalibrationMode::kBias;
  processing.fusion.kinematics = o.kinematics;
  processing.fusion.zero_velocity_updates = !o.no_zupt;
  processing.contents.quaternions = true;
  return runPipelineCommand("orientation", o.common, std::move(processing));
}

}  // namespace

void registerOrientationCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<OrientationCommandOptions>();
  options->common.input.profile = "generic";  // a digital IMU's readings are physical already
  CLI::App* cmd = app.add_subcommand(
      "orientation", "Free 3-D orientation from gyroscope + accelerometer (+ magnetometer): "
                     "VQF, Madgwick or Mahony, 9D or 6D");
  addPipelineOptions(cmd, options->common);
  addFusionOptions(cmd, options->fusion);
  cmd->add_option("--acc-unit", options->units.acc_unit,
                  "accelerometer unit when the file does not say (or to override): m/s^2, g");
  cmd->add_option("--gyr-unit", options->units.gyr_unit,
                  "gyroscope unit when the file does not say (or to override): rad/s, deg/s");
  cmd->add_option("--mag-unit", options->units.mag_unit,
                  "magnetometer unit: uT, nT, gauss, mG, counts (only the field's direction and "
                  "relative norm matter)");
  cmd->add_option("--max-jitter", options->units.max_jitter,
                  "sample-time jitter tolerated before resampling, fraction of the step")
      ->capture_default_str();
  cmd->add_option("--gyro-calibration", options->gyro_calibration,
                  "gyro calibration from the recording: none (the rates as read), bias (mean rate "
                  "at rest), full (bias + scale and misalignment from >= 6 still poses)")
      ->check(CLI::IsMember({"none", "bias", "full"}))
      ->capture_default_str();
  cmd->add_flag("--with-acceleration", options->common.export_options.acceleration,
                "add the earth-frame acceleration, gravity removed (ax_mps2, ay_mps2, az_mps2)");
  cmd->add_flag("--kinematics", options->kinematics,
                "with --with-acceleration: velocity and position (ZUPT at the still periods)");
  cmd->add_flag("--no-zupt", options->no_zupt, "no zero-velocity updates (plain integration)");
  cmd->add_flag("--with-bias", options->common.export_options.gyro_bias,
                "add the filter's gyro bias estimate (rad/s)");
  cmd->callback([options, &exit_status] { exit_status = runOrientation(*options); });
}

}  // namespace geste::cli
