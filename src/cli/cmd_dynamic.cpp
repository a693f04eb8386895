// geste dynamic FILE --calibration CALIBRATION.json --axis x|y|z [--static-until SECONDS]
//               [--inclination DEG | --site ...] [--gravity MPS2] [--lowpass HZ [--order N]]
//               [--mass KG] [--no-zupt] [--with-angle] [--with-flags] [--with-metadata]
//               [--json] [--rate HZ] [--columns SPEC] -o OUT.csv
// Dynamic mode (one free rotation axis, docs/method.md §6): the earth-frame acceleration of the
// motion, velocity and position (zero-velocity updates at the still periods), force and power
// with a mass, and the constraint check (docs/cli.md: time_s,ax_mps2,ay_mps2,az_mps2,...).

#include <memory>

#include "cli/commands.h"
#include "cli/pipeline_cli.h"

namespace geste::cli {
namespace {

struct DynamicCommandOptions {
  PipelineCommandOptions common;
  std::string axis;                     // --axis x|y|z
  std::optional<double> static_until_s;  // --static-until [s]
  std::optional<double> mass_kg;        // --mass [kg]
  bool no_zupt = false;                 // --no-zupt
  bool no_kinematics = false;           // --no-kinematics
};

int runDynamic(const DynamicCommandOptions& o) {
  pipeline::ProcessingOptions processing;
  processing.mode = pipeline::Mode::kDynamic;
  auto axis = attitude::parseFreeAxis(o.axis);
  if (!axis) return reportError(axis.error());
  processing.dynamic.axis = *axis;
  processing.dynamic.static_until_s = o.static_until_s;
  processing.dynamic.zero_velocity_updates = !o.no_zupt;
  processing.dynamic.kinematics = !o.no_kinematics;
  if (o.no_kinematics && o.mass_kg) {
    return reportError(Error::usage("--mass needs the kinematics (force and power use the "
                                    "velocity): drop --no-kinematics"));
  }
  processing.mass_kg = o.mass_kg;
  return runPipelineCommand("dynamic", o.common, std::move(processing));
}

}  // namespace

void registerDynamicCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<DynamicCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "dynamic", "Dynamic mode, one free rotation axis: earth-frame acceleration (gravity "
                 "removed), velocity, position, force and power, with the constraint check");
  addPipelineOptions(command, options->common);
  command->add_option("--axis", options->axis, "the free sensor axis the motion turns about")
      ->required()
      ->check(CLI::IsMember({"x", "y", "z"}));
  command->add_option("--static-until", options->static_until_s,
                      "end of the still interval at the start [s] (default: the first still "
                      "period of at least 0.5 s)")
      ->check(finiteNumber());
  command->add_option("--mass", options->mass_kg, "mass moved [kg]: adds force and power")
      ->check(positiveNumber("kg"));
  command->add_flag("--no-zupt", options->no_zupt,
                    "no zero-velocity updates at the still periods (plain integration)");
  command->add_flag("--no-kinematics", options->no_kinematics,
                    "the acceleration only: no velocity, position, force or power");
  command->add_flag("--with-angle", options->common.export_options.angle,
                    "add theta_deg, the angle about the free axis");
  command->callback([options, &exit_status] { exit_status = runDynamic(*options); });
}

}  // namespace geste::cli
