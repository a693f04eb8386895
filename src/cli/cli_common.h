#pragma once
// What every `geste` subcommand shares: the session-input options (FILE, --rate, --columns,
// --profile), error reporting with the exit status of docs/cli.md, JSON on stdout.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/option_flags.h"
#include "core/common/error.h"
#include "core/common/result.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::cli {

// Exit statuses (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;  // the input or the processing failed
inline constexpr int kExitUsage = 2;   // wrong usage

struct SessionInput {
  std::string file;
  std::optional<double> rate_hz;
  std::string columns;                 // --columns spec, "" = none
  std::string profile = "medallion";   // --profile medallion|generic
  int threads = 0;                     // --threads: 0 = one per core
  bool skip_bad_rows = false;          // --skip-bad-rows: leave damaged rows out, listed
};

// Adds FILE (positional, required), --rate, --columns, --profile, --threads and
// --skip-bad-rows to `command`.
void addSessionInputOptions(CLI::App* command, SessionInput& input);

// Reads the session the options name (through io::readSession). Rows left out by
// --skip-bad-rows are announced on stderr ("geste: warning: ...", one line each), whatever the
// command does with the session's other warnings: a command never drops data silently.
Result<Session> loadSession(const SessionInput& input);
Result<SensorProfile> loadProfile(const SessionInput& input);

// Prints the error on stderr (one line per problem) and returns its exit status.
int reportError(const Error& error);

// Prints one JSON object on stdout, nothing else (docs/cli.md: --json).
void printJson(const nlohmann::json& object);

}  // namespace geste::cli
