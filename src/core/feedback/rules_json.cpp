#include "core/feedback/rules_json.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/io/atomic_file.h"

namespace geste::feedback {

using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kFormat = "geste-feedback-rules";
constexpr int kVersion = 1;

// Parsing context: the source and the JSON path of what is being read.
struct Reader {
  std::string source;

  Error bad(const std::string& path, const std::string& expected, const Json& found) const {
    // The JSON text of what was found (strings keep their quotes), cut to a line.
    std::string text = found.is_null() ? std::string("nothing") : found.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return Error::input(source + ": " + path + ": expected " + expected + ", found " + text);
  }
  Status onlyKeys(const Json& j, const std::string& path,
                  std::initializer_list<const char*> keys) const {
    if (!j.is_object()) return bad(path, "an object", j);
    std::set<std::string> allowed(keys.begin(), keys.end());
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!allowed.count(it.key())) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        return Error::input(source + ": " + path + ": unknown key \"" + it.key() +
                            "\" (known: " + list + ")");
      }
    }
    return {};
  }
  Status number(const Json& j, const std::string& path, const char* key, double* out) const {
    if (!j.contains(key)) return {};
    const Json& v = j[key];
    if (!v.is_number()) return bad(path + "." + key, "a number", v);
    *out = v.get<double>();
    return {};
  }
  Status integer(const Json& j, const std::string& path, const char* key, int* out) const {
    if (!j.contains(key)) return {};
    const Json& v = j[key];
    if (!v.is_number_integer()) return bad(path + "." + key, "an integer", v);
    *out = v.get<int>();
    return {};
  }
  Status boolean(const Json& j, const std::string& path, const char* key, bool* out) const {
    if (!j.contains(key)) return {};
    const Json& v = j[key];
    if (!v.is_boolean()) return bad(path + "." + key, "true or false", v);
    *out = v.get<bool>();
    return {};
  }
  Status text(const Json& j, const std::string& path, const char* key, std::string* out) const {
    if (!j.contains(key)) return {};
    const Json& v = j[key];
    if (!v.is_string()) return bad(path + "." + key, "a string", v);
    *out = v.get<std::string>();
    return {};
  }
};

#define GESTE_TRY(expr)            \
  do {                             \
    if (Status s_ = (expr); !s_) { \
      return s_.error();           \
    }                              \
  } while (false)

std::string quantityList() {
  std::string list;
  for (std::string_view n : quantityNames()) list += std::string(n) + ", ";
  return list + "channel";
}

Status readQuantity(const Reader& rd, const Json& j, const std::string& path, QuantityId* id,
                    std::string* channel) {
  if (!j.contains("quantity")) return rd.bad(path, "a \"quantity\"", j);
  const Json& q = j["quantity"];
  if (!q.is_string()) return rd.bad(path + ".quantity", "a string", q);
  const auto parsed = quantityFromName(q.get<std::string>());
  if (!parsed) return rd.bad(path + ".quantity", "one of " + quantityList(), q);
  *id = *parsed;
  GESTE_TRY(rd.text(j, path, "channel", channel));
  if (*id == QuantityId::kChannel && channel->empty()) {
    return rd.bad(path, "a \"channel\" name with quantity \"channel\"", j);
  }
  return {};
}

// A band or threshold may be a phase name when the quantity is the phase.
Status readLevel(const Reader& rd, const Json& j, const std::string& path, const char* key,
                 QuantityId id, LiveProtocol protocol, double* out) {
  if (!j.contains(key)) return {};
  const Json& v = j[key];
  if (v.is_string() && id == QuantityId::kPhase) {
    const auto code = phaseCode(protocol, v.get<std::string>());
    if (!code) {
      return rd.bad(path + "." + key,
                    "a phase of the front end's protocol \"" +
                        std::string(liveProtocolName(protocol)) + "\"",
                    v);
    }
    *out = *code;
    return {};
  }
  return rd.number(j, path, key, out);
}

Status readClause(const Reader& rd, const Json& j, const std::string& path,
                  LiveProtocol protocol, Clause* c) {
  GESTE_TRY(rd.onlyKeys(j, path, {"quantity", "channel", "test", "threshold", "low", "high",
                                  "equals", "hysteresis"}));
  GESTE_TRY(readQuantity(rd, j, path, &c->quantity, &c->channel));
  if (j.contains("equals")) {
    // Shorthand for inside [x, x], the usual test of a phase.
    double x = 0.0;
    GESTE_TRY(readLevel(rd, j, path, "equals", c->quantity, protocol, &x));
    c->test = ClauseTest::kInside;
    c->low = c->high = x;
    if (j.contains("test") || j.contains("low") || j.contains("high")) {
      return rd.bad(path, "\"equals\" alone, without \"test\", \"low\" or \"high\"", j);
    }
  } else {
    if (!j.contains("test") || !j["test"].is_string()) {
      return rd.bad(path + ".test", "a string", j.contains("test") ? j["test"] : Json());
    }
    const auto t = testFromName(j["test"].get<std::string>());
    if (!t) {
      return rd.bad(path + ".test",
                    "one of above, below, inside, outside, rising, falling, increases",
                    j["test"]);
    }
    c->test = *t;
    const bool band = c->test == ClauseTest::kInside || c->test == ClauseTest::kOutside;
    if (band && (!j.contains("low") || !j.contains("high"))) {
      return rd.bad(path, "\"low\" and \"high\" for test \"" + std::string(testName(c->test)) +
                              "\"", j);
    }
    if (!band && c->test != ClauseTest::kIncreases && !j.contains("threshold")) {
      return rd.bad(path, "a \"threshold\" for test \"" + std::string(testName(c->test)) + "\"",
                    j);
    }
    GESTE_TRY(readLevel(rd, j, path, "threshold", c->quantity, protocol, &c->threshold));
    GESTE_TRY(readLevel(rd, j, path, "low", c->quantity, protocol, &c->low));
    GESTE_TRY(readLevel(rd, j, path, "high", c->quantity, protocol, &c->high));
  }
  GESTE_TRY(rd.number(j, path, "hysteresis", &c->hysteresis));
  std::string why;
  if (!c->isValid(&why)) return Error::input(rd.source + ": " + path + ": " + why);
  return {};
}

Status readAction(const Reader& rd, const Json& j, const std::string& path, Action* a) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    return rd.bad(path + ".type", "one of tone, sonify, flash, marker",
                  j.is_object() && j.contains("type") ? j["type"] : Json());
  }
  const std::string type = j["type"].get<std::string>();
  if (type == "tone") {
    a->kind = ActionKind::kTone;
    GESTE_TRY(rd.onlyKeys(j, path, {"type", "frequency_hz", "duration_s", "volume"}));
    GESTE_TRY(rd.number(j, path, "frequency_hz", &a->tone.frequency_hz));
    GESTE_TRY(rd.number(j, path, "duration_s", &a->tone.duration_s));
    GESTE_TRY(rd.number(j, path, "volume", &a->tone.volume));
  } else if (type == "sonify") {
    a->kind = ActionKind::kSonify;
    GESTE_TRY(rd.onlyKeys(j, path, {"type", "quantity", "channel", "min_value", "max_value",
                                    "min_hz", "max_hz", "volume", "update_interval_s"}));
    GESTE_TRY(readQuantity(rd, j, path, &a->sonify.quantity, &a->sonify.channel));
    GESTE_TRY(rd.number(j, path, "min_value", &a->sonify.min_value));
    GESTE_TRY(rd.number(j, path, "max_value", &a->sonify.max_value));
    GESTE_TRY(rd.number(j, path, "min_hz", &a->sonify.min_hz));
    GESTE_TRY(rd.number(j, path, "max_hz", &a->sonify.max_hz));
    GESTE_TRY(rd.number(j, path, "volume", &a->sonify.volume));
    GESTE_TRY(rd.number(j, path, "update_interval_s", &a->sonify.update_interval_s));
  } else if (type == "flash") {
    a->kind = ActionKind::kFlash;
    GESTE_TRY(rd.onlyKeys(j, path, {"type", "color", "duration_s"}));
    GESTE_TRY(rd.text(j, path, "color", &a->flash.color));
    GESTE_TRY(rd.number(j, path, "duration_s", &a->flash.duration_s));
  } else if (type == "marker") {
    a->kind = ActionKind::kMarker;
    GESTE_TRY(rd.onlyKeys(j, path, {"type", "label"}));
    GESTE_TRY(rd.text(j, path, "label", &a->marker.label));
  } else {
    return rd.bad(path + ".type", "one of tone, sonify, flash, marker", j["type"]);
  }
  return {};
}

Status readFrontEnd(const Reader& rd, const Json& j, FrontEndOptions* f) {
  const std::string path = "front_end";
  GESTE_TRY(rd.onlyKeys(j, path, {"protocol", "still_window_s", "still_acc_threshold_mps2",
                                  "still_field_threshold", "still_uses_field",
                                  "still_dip_tolerance_deg", "still_gravity_tolerance_mps2",
                                  "jerk_lowpass_hz",
                                  "lowpass_order", "angle_lowpass_hz", "release_threshold_mps2",
                                  "still_confirm_s", "smoothness_window_s", "release_phase_s",
                                  "phase_speed_mps", "rep_min_peak_mps"}));
  if (j.contains("protocol")) {
    const Json& p = j["protocol"];
    const auto parsed = p.is_string() ? liveProtocolFromName(p.get<std::string>()) : std::nullopt;
    if (!parsed) return rd.bad(path + ".protocol", "one of none, archery, lifting", p);
    f->protocol = *parsed;
  }
  GESTE_TRY(rd.number(j, path, "still_window_s", &f->still_window_s));
  GESTE_TRY(rd.number(j, path, "still_acc_threshold_mps2", &f->still_acc_threshold_mps2));
  GESTE_TRY(rd.number(j, path, "still_field_threshold", &f->still_field_threshold));
  GESTE_TRY(rd.boolean(j, path, "still_uses_field", &f->still_uses_field));
  GESTE_TRY(rd.number(j, path, "still_dip_tolerance_deg", &f->still_dip_tolerance_deg));
  GESTE_TRY(rd.number(j, path, "still_gravity_tolerance_mps2",
                      &f->still_gravity_tolerance_mps2));
  GESTE_TRY(rd.number(j, path, "jerk_lowpass_hz", &f->jerk_lowpass_hz));
  GESTE_TRY(rd.integer(j, path, "lowpass_order", &f->lowpass_order));
  GESTE_TRY(rd.number(j, path, "angle_lowpass_hz", &f->angle_lowpass_hz));
  GESTE_TRY(rd.number(j, path, "release_threshold_mps2", &f->release_threshold_mps2));
  GESTE_TRY(rd.number(j, path, "still_confirm_s", &f->still_confirm_s));
  GESTE_TRY(rd.number(j, path, "smoothness_window_s", &f->smoothness_window_s));
  GESTE_TRY(rd.number(j, path, "release_phase_s", &f->release_phase_s));
  GESTE_TRY(rd.number(j, path, "phase_speed_mps", &f->phase_speed_mps));
  GESTE_TRY(rd.number(j, path, "rep_min_peak_mps", &f->rep_min_peak_mps));
  std::string why;
  if (!f->isValid(&why)) return Error::input(rd.source + ": " + why);
  return {};
}

Json levelJson(QuantityId id, LiveProtocol protocol, double x) {
  if (id == QuantityId::kPhase && x == std::floor(x)) {
    const std::string_view name = phaseName(protocol, static_cast<int>(x));
    if (!name.empty()) return std::string(name);
  }
  return x;
}

Json clauseJson(const Clause& c, LiveProtocol protocol) {
  Json j;
  j["quantity"] = std::string(quantityName(c.quantity));
  if (c.quantity == QuantityId::kChannel) j["channel"] = c.channel;
  if (c.test == ClauseTest::kInside && c.low == c.high) {
    j["equals"] = levelJson(c.quantity, protocol, c.low);
  } else {
    j["test"] = std::string(testName(c.test));
    if (c.test == ClauseTest::kInside || c.test == ClauseTest::kOutside) {
      j["low"] = levelJson(c.quantity, protocol, c.low);
      j["high"] = levelJson(c.quantity, protocol, c.high);
    } else {
      j["threshold"] = levelJson(c.quantity, protocol, c.threshold);
    }
  }
  if (c.hysteresis != 0.0) j["hysteresis"] = c.hysteresis;
  return j;
}

Json actionJson(const Action& a) {
  Json j;
  j["type"] = std::string(actionKindName(a.kind));
  switch (a.kind) {
    case ActionKind::kTone:
      j["frequency_hz"] = a.tone.frequency_hz;
      j["duration_s"] = a.tone.duration_s;
      j["volume"] = a.tone.volume;
      break;
    case ActionKind::kSonify:
      j["quantity"] = std::string(quantityName(a.sonify.quantity));
      if (a.sonify.quantity == QuantityId::kChannel) j["channel"] = a.sonify.channel;
      j["min_value"] = a.sonify.min_value;
      j["max_value"] = a.sonify.max_value;
      j["min_hz"] = a.sonify.min_hz;
      j["max_hz"] = a.sonify.max_hz;
      j["volume"] = a.sonify.volume;
      j["update_interval_s"] = a.sonify.update_interval_s;
      break;
    case ActionKind::kFlash:
      j["color"] = a.flash.color;
      j["duration_s"] = a.flash.duration_s;
      break;
    case ActionKind::kMarker: j["label"] = a.marker.label; break;
  }
  return j;
}

}  // namespace

std::string ruleSetToJson(const RuleSet& rs) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = rs.name;
  j["description"] = rs.description;
  const FrontEndOptions& f = rs.front_end;
  j["front_end"] = {{"protocol", std::string(liveProtocolName(f.protocol))},
                    {"still_window_s", f.still_window_s},
                    {"still_acc_threshold_mps2", f.still_acc_threshold_mps2},
                    {"still_field_threshold", f.still_field_threshold},
                    {"still_uses_field", f.still_uses_field},
                    {"still_dip_tolerance_deg", f.still_dip_tolerance_deg},
                    {"still_gravity_tolerance_mps2", f.still_gravity_tolerance_mps2},
                    {"jerk_lowpass_hz", f.jerk_lowpass_hz},
                    {"lowpass_order", f.lowpass_order},
                    {"angle_lowpass_hz", f.angle_lowpass_hz},
                    {"release_threshold_mps2", f.release_threshold_mps2},
                    {"still_confirm_s", f.still_confirm_s},
                    {"smoothness_window_s", f.smoothness_window_s},
                    {"release_phase_s", f.release_phase_s},
                    {"phase_speed_mps", f.phase_speed_mps},
                    {"rep_min_peak_mps", f.rep_min_peak_mps}};
  Json rules = Json::array();
  for (const Rule& r : rs.rules) {
    Json rj;
    rj["name"] = r.name;
    rj["enabled"] = r.enabled;
    Json when = Json::array();
    for (const Clause& c : r.when) when.push_back(clauseJson(c, f.protocol));
    rj["when"] = when;
    rj["hold_s"] = r.hold_s;
    rj["cooldown_s"] = r.cooldown_s;
    Json actions = Json::array();
    for (const Action& a : r.actions) actions.push_back(actionJson(a));
    rj["actions"] = actions;
    rules.push_back(rj);
  }
  j["rules"] = rules;
  return j.dump(2) + "\n";
}

Result<RuleSet> ruleSetFromJson(std::string_view text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    return Error::input(source + ": not JSON: " + e.what());
  }
  const Reader rd{source};
  GESTE_TRY(rd.onlyKeys(j, "the rule set",
                        {"format", "version", "name", "description", "front_end", "rules"}));
  if (!j.contains("format") || j["format"] != kFormat) {
    return rd.bad("format", std::string("\"") + kFormat + "\"",
                  j.contains("format") ? j["format"] : Json());
  }
  if (!j.contains("version") || j["version"] != kVersion) {
    return rd.bad("version", "1", j.contains("version") ? j["version"] : Json());
  }
  RuleSet rs;
  GESTE_TRY(rd.text(j, "the rule set", "name", &rs.name));
  GESTE_TRY(rd.text(j, "the rule set", "description", &rs.description));
  if (j.contains("front_end")) GESTE_TRY(readFrontEnd(rd, j["front_end"], &rs.front_end));
  if (!j.contains("rules") || !j["rules"].is_array()) {
    return rd.bad("rules", "an array of rules", j.contains("rules") ? j["rules"] : Json());
  }
  for (std::size_t r = 0; r < j["rules"].size(); ++r) {
    const Json& rj = j["rules"][r];
    const std::string path = "rules[" + std::to_string(r) + "]";
    GESTE_TRY(rd.onlyKeys(rj, path, {"name", "enabled", "when", "hold_s", "cooldown_s",
                                     "actions"}));
    Rule rule;
    GESTE_TRY(rd.text(rj, path, "name", &rule.name));
    GESTE_TRY(rd.boolean(rj, path, "enabled", &rule.enabled));
    GESTE_TRY(rd.number(rj, path, "hold_s", &rule.hold_s));
    GESTE_TRY(rd.number(rj, path, "cooldown_s", &rule.cooldown_s));
    if (!rj.contains("when") || !rj["when"].is_array() || rj["when"].empty()) {
      return rd.bad(path + ".when", "a non-empty array of clauses",
                    rj.contains("when") ? rj["when"] : Json());
    }
    for (std::size_t c = 0; c < rj["when"].size(); ++c) {
      Clause clause;
      GESTE_TRY(readClause(rd, rj["when"][c], path + ".when[" + std::to_string(c) + "]",
                           rs.front_end.protocol, &clause));
      rule.when.push_back(clause);
    }
    if (!rj.contains("actions") || !rj["actions"].is_array() || rj["actions"].empty()) {
      return rd.bad(path + ".actions", "a non-empty array of actions",
                    rj.contains("actions") ? rj["actions"] : Json());
    }
    for (std::size_t a = 0; a < rj["actions"].size(); ++a) {
      Action action;
      GESTE_TRY(readAction(rd, rj["actions"][a], path + ".actions[" + std::to_string(a) + "]",
                           &action));
      rule.actions.push_back(action);
    }
    std::string why;
    if (!rule.isValid(&why)) return Error::input(source + ": " + path + ": " + why);
    rs.rules.push_back(std::move(rule));
  }
  return rs;
}

Result<RuleSet> readRuleSetFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::io(path, "cannot open the rule set");
  std::stringstream text;
  text << in.rdbuf();
  return ruleSetFromJson(text.str(), path);
}

Status writeRuleSetFile(const std::string& path, const RuleSet& rules) {
  std::string why;
  if (!rules.isValid(&why)) return Error::usage("feedback rules: " + why);
  auto file = io::AtomicFile::create(path);
  if (!file) return file.error();
  if (Status s = (*file)->write(ruleSetToJson(rules)); !s) return s;
  return (*file)->commit();
}

namespace {

bool plainName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  });
}

}  // namespace

Status savePreset(const std::string& directory, const RuleSet& rules) {
  if (!plainName(rules.name)) {
    return Error::usage("a preset's name is a plain file name (letters, digits, . _ -), found " +
                        quoteFound(rules.name));
  }
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return Error::io(directory, "cannot create the presets folder: " + ec.message());
  return writeRuleSetFile((std::filesystem::path(directory) / (rules.name + ".json")).string(),
                          rules);
}

Result<RuleSet> loadPreset(const std::string& directory, const std::string& name) {
  if (!plainName(name)) return Error::usage("no preset named " + quoteFound(name));
  return readRuleSetFile((std::filesystem::path(directory) / (name + ".json")).string());
}

std::vector<std::string> listPresets(const std::string& directory) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace geste::feedback
