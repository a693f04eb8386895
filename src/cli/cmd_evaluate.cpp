// geste evaluate TRIAL.hdf5 --filter vqf|vqf-offline|madgwick|mahony [--6d] [--json]
// Scores an orientation filter against a BROAD trial's optical truth the way the benchmark
// does (docs/fusion.md, "Evaluation"): the estimate in NWU turned into the benchmark's ENU
// (Rz(+90°), nothing fitted), the error quaternion in the earth frame, total / heading /
// inclination RMSE over the `movement` samples that have an optical orientation. A 6D estimate
// has an arbitrary heading: it is judged on inclination (total and heading are null).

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

namespace geste::cli {
namespace {

struct EvaluateCommandOptions {
  std::string file;
  FusionCliOptions fusion;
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
  auto series = fusion::estimateOrientation(trial->imu, *options);
  if (!series) return reportError(series.error());
  std::vector<fusion::Quaternion> enu(series->quaternion.size());
  for (std::size_t i = 0; i < enu.size(); ++i) enu[i] = fusion::nwuToEnu(series->quaternion[i]);
  auto errors = fusion::scoreOrientation(enu, trial->opt_quat_enu, trial->movement);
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
  cmd->add_flag("--json", options->json, "One JSON object on stdout");
  cmd->callback([options, &exit_status] { exit_status = runEvaluate(*options); });
}

}  // namespace geste::cli
