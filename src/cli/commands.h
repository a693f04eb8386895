#pragma once
// Each `geste` subcommand lives in its own cmd_<name>.cpp and registers itself here. A
// command's callback stores its exit status in `exit_status`.

#include <CLI/CLI.hpp>

namespace geste::cli {

using RegisterCommand = void (*)(CLI::App& app, int& exit_status);

void registerInfoCommand(CLI::App& app, int& exit_status);

void registerSiteCommand(CLI::App& app, int& exit_status);

void registerFilterCommand(CLI::App& app, int& exit_status);

void registerSimulateCommand(CLI::App& app, int& exit_status);

void registerAnalyzeCommand(CLI::App& app, int& exit_status);

void registerCalibrateCommand(CLI::App& app, int& exit_status);

void registerAttitudeCommand(CLI::App& app, int& exit_status);

void registerDynamicCommand(CLI::App& app, int& exit_status);

void registerOrientationCommand(CLI::App& app, int& exit_status);

void registerEvaluateCommand(CLI::App& app, int& exit_status);

void registerRecordCommand(CLI::App& app, int& exit_status);

void registerProtocolCommand(CLI::App& app, int& exit_status);

void registerReportCommand(CLI::App& app, int& exit_status);

void registerFeedbackCommand(CLI::App& app, int& exit_status);

}  // namespace geste::cli
