// geste feedback FILE (--rules RULES.json | --preset NAME) [--calibration CAL.json]
//               [--block N] [--json] [-o DECISIONS.csv]
// Runs feedback rules over a recorded session exactly as they would have run live (the
// same engine, the same decisions: docs/feedback.md), and lists what fired: the tones,
// sonifications, flashes and markers, with their sample and time.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/pipeline_cli.h"
#include "core/feedback/live_input.h"
#include "core/feedback/rules_json.h"
#include "core/io/atomic_file.h"
#include "core/io/shortest_double.h"
#include "core/model/calibration_json.h"

namespace geste::cli {
namespace {

struct Options {
  SessionInput input;
  std::string rules;
  std::string preset;
  std::string calibration;
  std::size_t block = 0;
  bool json = false;
  std::string output;
};

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  return std::string(buf, io::writeShortestDouble(buf, x + 0.0));
}

std::string label(const feedback::RuleSet& rs, const feedback::Decision& d) {
  const feedback::Rule& rule = rs.rules[d.rule];
  const feedback::Action& a = rule.actions[d.action];
  if (a.kind == feedback::ActionKind::kMarker && !a.marker.label.empty()) return a.marker.label;
  return rule.name;
}

int run(const Options& o) {
  if (o.rules.empty() == o.preset.empty()) {
    return reportError(Error::usage("give the rules: --rules RULES.json or --preset NAME"));
  }
  auto rules = o.rules.empty() ? feedback::builtinPreset(o.preset)
                               : feedback::readRuleSetFile(o.rules);
  if (!rules) return reportError(rules.error());
  auto profile = loadProfile(o.input);
  if (!profile) return reportError(profile.error());
  std::optional<Calibration> calibration;
  if (profile->ratiometric && o.calibration.empty()) {
    return reportError(Error::usage("--calibration CALIBRATION.json is required: the " +
                                    profile->name + " profile's channels are voltages"));
  }
  if (!o.calibration.empty()) {
    auto c = readCalibrationFile(o.calibration);
    if (!c) return reportError(c.error());
    calibration = std::move(*c);
  }
  auto session = loadSession(o.input);
  if (!session) return reportError(session.error());
  feedback::OfflineOptions options;
  options.block_samples = o.block;
  auto result = feedback::runOnSession(*session, calibration, *profile, *rules, options);
  if (!result) return reportError(result.error());
  for (const std::string& w : result->warnings) std::cerr << "geste: warning: " << w << '\n';

  const auto kind = [](const feedback::Decision& d) {
    std::string k(feedback::actionKindName(d.kind));
    return d.stop ? k + "-stop" : k;
  };
  if (!o.output.empty()) {
    std::string text = "sample,time_s,rule,action,value,pitch_hz,label\n";
    for (const feedback::Decision& d : result->decisions) {
      std::string l = label(*rules, d);
      if (l.find_first_of(",\"\n") != std::string::npos) {
        std::string q = "\"";
        for (char ch : l) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        l = q + "\"";
      }
      text += std::to_string(d.sample) + "," + number(d.time_s) + "," +
              std::to_string(d.rule) + "," + kind(d) + "," + number(d.value) + "," +
              (d.kind == feedback::ActionKind::kSonify ? number(d.pitch_hz) : std::string()) +
              "," + l + "\n";
    }
    auto file = io::AtomicFile::create(o.output);
    if (!file) return reportError(file.error());
    if (Status s = (*file)->write(text); !s) return reportError(s.error());
    if (Status s = (*file)->commit(); !s) return reportError(s.error());
  }
  if (o.json) {
    nlohmann::ordered_json j;
    j["file"] = o.input.file;
    j["rules"] = rules->name;
    j["samples"] = result->samples;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const feedback::Decision& d : result->decisions) {
      list.push_back({{"sample", d.sample}, {"time_s", d.time_s},
                      {"rule", rules->rules[d.rule].name}, {"action", kind(d)},
                      {"value", std::isfinite(d.value) ? nlohmann::ordered_json(d.value)
                                                       : nlohmann::ordered_json(nullptr)},
                      {"pitch_hz", d.kind == feedback::ActionKind::kSonify
                                       ? nlohmann::ordered_json(d.pitch_hz)
                                       : nlohmann::ordered_json(nullptr)},
                      {"label", label(*rules, d)}});
    }
    j["decisions"] = list;
    std::cout << j.dump(2) << '\n';
  } else if (o.output.empty()) {
    for (const feedback::Decision& d : result->decisions) {
      std::printf("%10.3f s  %-12s %s\n", d.time_s, kind(d).c_str(), label(*rules, d).c_str());
    }
    std::printf("%zu decisions over %zu samples\n", result->decisions.size(), result->samples);
  }
  return kExitOk;
}

}  // namespace

void registerFeedbackCommand(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<Options>();
  std::string presets;
  for (const std::string& n : feedback::builtinPresetNames()) {
    presets += (presets.empty() ? "" : ", ") + n;
  }
  CLI::App* c = app.add_subcommand(
      "feedback", "Run feedback rules over a recorded session as they would have run live, "
                  "and list the tones, flashes and markers they give");
  addSessionInputOptions(c, o->input);
  c->add_option("--rules", o->rules, "rule set file (geste-feedback-rules JSON)");
  c->add_option("--preset", o->preset, "a built-in rule set: " + presets);
  c->add_option("--calibration", o->calibration, "calibration file (geste calibrate)");
  c->add_option("--block", o->block,
                "samples per block fed to the engine (0 = the whole session; the decisions "
                "do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--json", o->json, "print the decisions as JSON");
  c->add_option("-o,--output", o->output, "write the decisions as CSV");
  c->callback([o, &exit_status] { exit_status = run(*o); });
}

}  // namespace geste::cli
