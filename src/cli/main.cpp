// geste — the command-line door onto the core: the same pipeline as the workbench, for
// scripts and batch runs. Contract: docs/cli.md.

#include <exception>
#include <iostream>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/common/version.h"

namespace geste::cli {
// One line per subcommand, in the order `geste --help` lists them.
const RegisterCommand kCommands[] = {
    registerInfoCommand,
    registerSiteCommand,
    registerFilterCommand,
    registerSimulateCommand,
    registerAnalyzeCommand,
    registerCalibrateCommand,
    registerAttitudeCommand,
    registerDynamicCommand,
    registerOrientationCommand,
    registerEvaluateCommand,
    registerRecordCommand,
    registerProtocolCommand,
    registerReportCommand,
    registerFeedbackCommand,
    nullptr,
};
}  // namespace geste::cli

int main(int argc, char** argv) {
  using namespace geste::cli;
  CLI::App app{"geste — motion analysis for wearable attitude sensors (accelerometer + "
               "magnetometer)"};
  app.set_version_flag("--version", std::string("geste ") + geste::kVersion);
  app.require_subcommand(1);
  int exit_status = kExitOk;
  for (RegisterCommand add : kCommands) {
    if (add != nullptr) add(app, exit_status);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help / version / the usage error
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const std::exception& e) {
    // A command must return errors as values; reaching here is a bug, still not a crash.
    std::cerr << "geste: internal error: " << e.what() << '\n';
    return kExitFailed;
  }
  return exit_status;
}
