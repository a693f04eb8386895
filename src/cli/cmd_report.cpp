// geste report FILE --protocol lifting|archery|holds|cyclic [--calibration CAL.json]
//              [--mass KG] [--athlete NAME] [--lang fr|en] -o REPORT.pdf|REPORT.html
// The coach's one-page report of a session (report/report.h): who, when, which sensor and
// calibration, the protocol's key figures, plots and table, the warnings; in French or
// English.

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/protocol_cli.h"
#ifdef GESTE_HAVE_REPORT
#include "report/report.h"
#endif

namespace geste::cli {
namespace {

struct Options {
  ProtocolCommandOptions common;
  std::string athlete;
  std::string lang = "en";
  std::string output;
};

int run(const Options& o) {
#ifdef GESTE_HAVE_REPORT
  auto language = report::parseLanguage(o.lang);
  if (!language) return reportError(language.error());
  const std::string lower = [&] {
    std::string s = o.output;
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }();
  auto endsWith = [&](const char* x) {
    const std::string e(x);
    return lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
  };
  if (!endsWith(".pdf") && !endsWith(".html") && !endsWith(".htm")) {
    return reportError(Error::usage("-o: the report's name must end in .pdf or .html, found " +
                                    o.output));
  }
  auto r = runProtocolCommand(o.common);
  if (!r) return reportError(r.error());
  report::ensureGuiApplication();
  report::ReportFacts facts = report::factsFrom(r->session, r->calibration, o.common.input.file,
                                                o.common.calibration, o.common.input.profile);
  facts.athlete = o.athlete;
  report::ReportOptions options;
  options.language = *language;
  if (Status s = report::writeReport(o.output, r->outcome, facts, options); !s) {
    return reportError(s.error());
  }
  for (const std::string& w : r->outcome.warnings) std::cerr << "geste: warning: " << w << '\n';
  return kExitOk;
#else
  (void)o;
  return reportError(Error::processing(
      "this geste was built without the report renderer (Qt 6 Gui was not found: install "
      "qt6-base-dev and rebuild)"));
#endif
}

}  // namespace

void registerReportCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "report", "The coach's one-page report of a session (PDF or HTML, French or English)");
  addProtocolOptions(command, options->common);
  command->add_option("--athlete", options->athlete, "the athlete's name, printed on the report");
  command->add_option("--lang", options->lang, "the report's language")
      ->check(CLI::IsMember({"en", "fr"}))
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "REPORT.pdf or REPORT.html")->required();
  command->callback([options, &exit_status] { exit_status = run(*options); });
}

}  // namespace geste::cli
