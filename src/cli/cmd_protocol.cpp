// geste protocol FILE --protocol lifting|archery|holds|cyclic [--calibration CAL.json]
//                [--axis x|y|z] [--mass KG] [--bow FILE] [--start-marker S] [--min-hold S]
//                [--json] [-o TABLE.csv]
// The coach's table of a session: reps, shots, holds or cycles (docs/protocols.md says what
// every column means). --json prints the object of docs/cli.md; -o writes the table as CSV;
// without either, the table is printed for a person.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/protocol_cli.h"

namespace geste::cli {
namespace {

struct Options {
  ProtocolCommandOptions common;
  bool json = false;
  std::string output;
};

void printTable(const protocols::ProtocolOutcome& o) {
  const protocols::ProtocolTable& t = o.table;
  for (const auto& c : t.columns) std::printf("%s\t", c.key.c_str());
  std::printf("\n");
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!std::isfinite(row[c])) {
        std::printf("-\t");
      } else if (t.columns[c].kind != protocols::ColumnKind::kNumber) {
        std::printf("%lld\t", std::llround(row[c]));
      } else {
        std::printf("%.4g\t", row[c]);
      }
    }
    std::printf("\n");
  }
  for (const auto& s : o.summary) {
    std::printf("%s: %.4g%s%s\n", s.key.c_str(), s.value, s.unit.empty() ? "" : " ",
                s.unit.c_str());
  }
}

int run(const Options& o) {
  auto r = runProtocolCommand(o.common);
  if (!r) return reportError(r.error());
  const protocols::ProtocolOutcome& outcome = r->outcome;
  if (!o.output.empty()) {
    if (Status s = protocols::writeTableCsv(o.output, outcome.table); !s) {
      return reportError(s.error());
    }
  }
  for (const std::string& w : outcome.warnings) std::cerr << "geste: warning: " << cliText(w) << '\n';
  if (o.json) {
    nlohmann::ordered_json j;
    j["protocol"] = outcome.json["protocol"];
    j["file"] = o.common.input.file;
    for (auto it = outcome.json.begin(); it != outcome.json.end(); ++it) {
      if (it.key() != "protocol") j[it.key()] = it.value();
    }
    if (j.contains("warnings")) j["warnings"] = cliTexts(outcome.warnings);
    std::cout << j.dump(2) << '\n';
  } else if (o.output.empty()) {
    printTable(outcome);
  }
  return kExitOk;
}

}  // namespace

void registerProtocolCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "protocol", "The coach's table of a session: reps (lifting), shots (archery), holds, "
                  "cycles (cyclic sports)");
  addProtocolOptions(command, options->common);
  command->add_flag("--json", options->json, "print the table and the summary as JSON");
  command->add_option("-o,--output", options->output, "write the table as CSV");
  command->callback([options, &exit_status] { exit_status = run(*options); });
}

}  // namespace geste::cli
