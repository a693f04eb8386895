// geste evaluate TRIAL.hdf5 --filter vqf|vqf-offline|madgwick|mahony [--6d] [--json]
// Scores an orientation filter against a BROAD trial's optical truth the way the benchmark
// does (docs/fusion.md, "Evaluation"): the estimate in NWU turned into the benchmark's ENU
// (Rz(+90°), nothing fitted), the error quaternion in the earth frame, total / heading /
// inclination RMSE over the `movement` samples that have an optical orientation. A 6D estimate
// has an arbitrary heading: it is judged on inclination (total and heading are null).
// The estimate is the pipeline's fusion mode with the options `geste orientation` takes (the
// same defaults), so the file `geste orientation TRIAL.hdf5` writes is the one scored here.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/fusion_cli.h"
#include "core/fusion/evaluation.h"
#include "core/fusion/orientation_filter.h"
#include "core/io/hdf5/broad_reader.h"
#include "core/pipeline/fusion_evaluation.h"
#include "core/pipeline/process.h"

namespace geste::cli {
namespace {

struct EvaluateCommandOptions {
  std::string file;
  FusionCliOptions fusion;
  std::string gyro_calibration = "none";  // --gyro-calibration none|bias|full
  bool json = false;
};

std::string trialName(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  if (const auto dot = name.rfind('.'); dot != std::string::npos) name.resize(dot);
  return name;
}

int runEvaluate(const EvaluateCommandOptions& o) {
  auto options = toFusionOptions(o.fusion);
  if (!options) return reportError(options.error());
  auto trial = io::readBroadTrial(o.file);
  if (!trial) return reportError(trial.error());
  pipeline::ProcessingOptions processing;
  processing.profile = SensorProfile::generic();
  processing.mode = pipeline::Mode::kFusion;
  processing.fusion.filter = *options;
  processing.fusion.gyro_calibration =
      o.gyro_calibration == "none"   ? pipeline::GyroCalibrationMode::kNone
      : o.gyro_calibration == "full" ? pipeline::GyroCalibrationMode::kFull
                                     : pipeline::GyroCalibrationMode::kBias;
  processing.contents.calibrated = false;
  auto result = pipeline::process(io::sessionFromBroadTrial(*trial), processing);
  if (!result) return reportError(result.error());
  auto errors =
      pipeline::scoreAgainstReference(*result, trial->opt_quat_enu, trial->movement);
  if (!errors) {
    Error e = errors.error();
    e.file = o.file;
    return reportError(e);
  }
  const bool six_d = !options->use_magnetometer;
  if (o.json) {
    nlohmann::ordered_json out;
    out["trial"] = trialName(o.file);
    out["filter"] = std::string(fusion::filterName(options->filter)) + (six_d ? "-6d" : "");
    if (six_d) {
      out["total_rmse_deg"] = nullptr;
      out["heading_rmse_deg"] = nullptr;
    } else {
      out["total_rmse_deg"] = errors->total_rmse_deg;
      out["heading_rmse_deg"] = errors->heading_rmse_deg;
    }
    out["inclination_rmse_deg"] = errors->inclination_rmse_deg;
    out["samples"] = errors->samples;
    printJson(out);
    return kExitOk;
  }
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "Trial        " << trialName(o.file) << '\n'
            << "Filter       " << fusion::filterName(options->filter) << (six_d ? " (6D)" : " (9D)")
            << '\n'
            << "Samples      " << errors->samples << " scored (movement, optical data)\n";
  if (six_d) {
    std::cout << "Total        n/a (6D: heading arbitrary)\n"
              << "Heading      n/a\n";
  } else {
    std::cout << "Total        " << errors->total_rmse_deg << " deg RMSE\n"
              << "Heading      " << errors->heading_rmse_deg << " deg RMSE\n";
  }
  std::cout << "Inclination  " << errors->inclination_rmse_deg << " deg RMSE\n";
  return kExitOk;
}

}  // namespace

void registerEvaluateCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<EvaluateCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Score an orientation filter on a BROAD trial (HDF5) against its optical truth");
  cmd->add_option("TRIAL", options->file, "BROAD trial (HDF5: imu_acc, imu_gyr, imu_mag, "
                                          "opt_quat, movement, sampling_rate)")
      ->required();
  addFusionOptions(cmd, options->fusion);
  cmd->add_option("--gyro-calibration", options->gyro_calibration,
                  "gyro calibration from the recording: none (the rates as read), bias, full")
      ->check(CLI::IsMember({"none", "bias", "full"}))
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "One JSON object on stdout");
  cmd->callback([options, &exit_status] { exit_status = runEvaluate(*options); });
}

}  // namespace geste::cli
