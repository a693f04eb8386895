// geste info FILE [--rate HZ] [--columns SPEC] [--json]
// What the readers make of a session file (docs/cli.md, "geste info --json"): its format,
// rows, sample rate, duration, channels and the warnings a user should see before trusting it.

#include <charconv>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "core/common/number_text.h"

namespace geste::cli {
namespace {

struct InfoCommandOptions {
  SessionInput input;
  bool json = false;  // --json
};

std::string number(double v) { return formatShortest(v); }

std::string rateLine(const Session& session, const InfoCommandOptions& options) {
  if (const auto rate = session.time.rateHz()) {
    const char* source = session.time_column     ? "from the time column"
                         : options.input.rate_hz ? "from --rate"
                                                 : "from the header";
    return number(*rate) + " Hz (" + source + ")";
  }
  const double step = session.time.meanStepS();
  if (step > 0.0) return "irregular (mean " + number(1.0 / step) + " Hz)";
  return "unknown (a single row)";
}

void printSummary(const Session& session, const InfoCommandOptions& options) {
  std::cout << "File         " << session.source_path << '\n'
            << "Format       " << session.format << '\n'
            << "Rows         " << session.rows() << '\n'
            << "Rate         " << rateLine(session, options) << '\n'
            << "Duration     " << number(session.time.durationS()) << " s\n"
            << "Time column  " << (session.time_column ? "yes" : "no") << '\n'
            << "Skipped rows " << session.skipped_rows << '\n'
            << "Channels     " << session.channels.size() << '\n';
  for (const Channel& c : session.channels) {
    std::cout << "  " << c.name;
    if (!c.unit.empty()) std::cout << " [" << c.unit << ']';
    if (!c.source_name.empty() && c.source_name != c.name) {
      std::cout << "  (column \"" << c.source_name << "\")";
    }
    std::cout << '\n';
  }
  if (!session.metadata.empty()) {
    std::cout << "Header\n";
    for (const auto& [key, value] : session.metadata) {
      std::cout << "  " << key << (value.empty() ? "" : ": " + value) << '\n';
    }
  }
  std::cout << "Warnings     "
            << (session.warnings.empty() ? std::string("none")
                                         : std::to_string(session.warnings.size()))
            << '\n';
  for (const std::string& w : session.warnings) std::cout << "  - " << cliText(w) << '\n';
}

nlohmann::ordered_json infoJson(const Session& session) {
  // ordered_json: docs/cli.md's keys in its order, then the additions.
  nlohmann::ordered_json out;
  out["format"] = session.format;
  out["rows"] = session.rows();
  if (const auto rate = session.time.rateHz()) {
    out["sample_rate_hz"] = *rate;
  } else {
    out["sample_rate_hz"] = nullptr;
  }
  out["duration_s"] = session.time.durationS();
  out["channels"] = session.channelNames();
  out["time_column"] = session.time_column;
  out["warnings"] = cliTexts(session.warnings);
  nlohmann::ordered_json units = nlohmann::ordered_json::array();
  nlohmann::ordered_json columns = nlohmann::ordered_json::array();
  for (const Channel& c : session.channels) {
    units.push_back(c.unit);
    columns.push_back(c.source_name);
  }
  out["units"] = units;
  out["source_names"] = columns;
  out["start_s"] = session.rows() > 0 ? session.time.startS() : 0.0;
  nlohmann::ordered_json metadata = nlohmann::ordered_json::array();
  for (const auto& [key, value] : session.metadata) metadata.push_back({key, value});
  out["metadata"] = metadata;
  out["file"] = session.source_path;
  out["skipped_rows"] = session.skipped_rows;
  return out;
}

int runInfo(const InfoCommandOptions& options) {
  auto session = loadSession(options.input);
  if (!session) return reportError(session.error());
  if (options.json) {
    // Headers come from files: invalid UTF-8 is replaced rather than thrown about.
    std::cout << infoJson(*session).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              << '\n';
  } else {
    printSummary(*session, options);
  }
  return kExitOk;
}

}  // namespace

void registerInfoCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<InfoCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "info",
      "What a session file holds: format, rows, sample rate, duration, channels with "
      "their units, and warnings");
  addSessionInputOptions(command, options->input);
  command->add_flag("--json", options->json, "print one JSON object (docs/cli.md)");
  command->callback([options, &exit_status] { exit_status = runInfo(*options); });
}

}  // namespace geste::cli
