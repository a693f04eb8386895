#include "core/protocols/protocol_outcome.h"

#include <cmath>
#include <limits>

#include "core/attitude/static_attitude.h"
#include "core/io/atomic_file.h"
#include "core/io/shortest_double.h"

namespace geste::protocols {

using Json = nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// Builds the table and the JSON array of items together, so their keys cannot differ.
class TableBuilder {
 public:
  explicit TableBuilder(std::string item_key) { table_.item_key = std::move(item_key); }
  TableBuilder& column(std::string key, std::string unit, ColumnKind kind = ColumnKind::kNumber) {
    table_.columns.push_back({std::move(key), std::move(unit), kind});
    return *this;
  }
  void row(std::vector<double> values) { table_.rows.push_back(std::move(values)); }
  Json items() const {
    Json a = Json::array();
    for (const auto& r : table_.rows) {
      Json o = Json::object();
      for (std::size_t c = 0; c < table_.columns.size(); ++c) {
        const TableColumn& col = table_.columns[c];
        if (!std::isfinite(r[c])) {
          o[col.key] = nullptr;
        } else if (col.kind == ColumnKind::kBoolean) {
          o[col.key] = r[c] != 0.0;
        } else if (col.kind == ColumnKind::kInteger) {
          o[col.key] = static_cast<long long>(std::llround(r[c]));
        } else {
          o[col.key] = r[c];
        }
      }
      a.push_back(o);
    }
    return a;
  }
  ProtocolTable take() { return std::move(table_); }

 private:
  ProtocolTable table_;
};

void addSummary(ProtocolOutcome& out, Json& j, const std::string& key, const std::string& unit,
                double value) {
  out.summary.push_back({key, unit, value});
  j[key] = number(value);
}

ProtocolOutcome lifting(const ProtocolSession& s, const LiftingResult& r) {
  ProtocolOutcome out;
  out.protocol = Protocol::kLifting;
  TableBuilder t("reps");
  t.column("rep", "", ColumnKind::kInteger)
      .column("start_s", "s").column("end_s", "s")
      .column("peak_velocity_mps", "m/s").column("mean_velocity_mps", "m/s")
      .column("range_m", "m").column("peak_power_w", "W").column("mean_power_w", "W")
      .column("peak_force_n", "N").column("concentric_s", "s")
      .column("eccentric_start_s", "s").column("eccentric_end_s", "s").column("eccentric_s", "s")
      .column("eccentric_peak_velocity_mps", "m/s").column("eccentric_mean_velocity_mps", "m/s")
      .column("eccentric_range_m", "m").column("time_under_tension_s", "s")
      .column("velocity_loss_pct", "%").column("residual_drift_mps2", "m/s²");
  double best = 0.0;
  for (const LiftingRep& rep : r.reps) {
    best = std::max(best, rep.mean_velocity_mps);
    t.row({static_cast<double>(rep.number), rep.start_s, rep.end_s, rep.peak_velocity_mps,
           rep.mean_velocity_mps, rep.range_m, rep.peak_power_W, rep.mean_power_W,
           rep.peak_force_N, rep.concentric_s, rep.eccentric_start_s, rep.eccentric_end_s,
           rep.eccentric_s, rep.eccentric_peak_velocity_mps, rep.eccentric_mean_velocity_mps,
           rep.eccentric_range_m, rep.time_under_tension_s,
           100.0 * (best - rep.mean_velocity_mps) / best, rep.residual_drift_mps2});
  }
  Json j;
  j["protocol"] = "lifting";
  j["mass_kg"] = r.mass_kg ? Json(*r.mass_kg) : Json(nullptr);
  j["reps"] = t.items();
  Json set;
  set["reps"] = r.set.reps;
  addSummary(out, set, "velocity_loss_pct", "%", r.set.velocity_loss_pct);
  addSummary(out, set, "peak_velocity_loss_pct", "%", r.set.peak_velocity_loss_pct);
  addSummary(out, set, "best_mean_velocity_mps", "m/s", r.set.best_mean_velocity_mps);
  addSummary(out, set, "last_mean_velocity_mps", "m/s", r.set.last_mean_velocity_mps);
  addSummary(out, set, "mean_velocity_mps", "m/s", r.set.mean_velocity_mps);
  addSummary(out, set, "mean_power_w", "W", r.set.mean_power_W);
  addSummary(out, set, "time_under_tension_s", "s", r.set.time_under_tension_s);
  out.summary.insert(out.summary.begin(), {"reps", "", static_cast<double>(r.set.reps)});
  j["set"] = set;
  j["guide_earth"] = Json::array({r.guide_earth.x(), r.guide_earth.y(), r.guide_earth.z()});
  j["reference_still"] = {{"start_s", r.reference_start_s}, {"end_s", r.reference_end_s},
                          {"gravity_mps2", r.reference_gravity_mps2}};
  out.json = j;
  out.table = t.take();

  const std::vector<double> time = s.time.materialize();
  Plot v{"velocity", "m/s", time, {{"velocity", r.velocity_mps}}, {}, {}};
  for (const LiftingRep& rep : r.reps) {
    v.spans.push_back({rep.start_s, rep.end_s, "concentric"});
    if (std::isfinite(rep.eccentric_start_s)) {
      v.spans.push_back({rep.eccentric_start_s, rep.eccentric_end_s, "eccentric"});
    }
  }
  out.plots.push_back(v);
  Plot p{"position", "m", time, {{"position", r.position_m}}, v.spans, {}};
  out.plots.push_back(p);
  if (!r.power_W.empty()) out.plots.push_back({"power", "W", time, {{"power", r.power_W}}, v.spans, {}});
  out.warnings = r.warnings;
  return out;
}

ProtocolOutcome archery(const ProtocolSession& s, const ArcheryResult& r,
                        const ArcheryPairResult* pair, const ProtocolRunOptions& o) {
  ProtocolOutcome out;
  out.protocol = Protocol::kArchery;
  TableBuilder t("shots");
  t.column("shot", "", ColumnKind::kInteger)
      .column("draw_start_s", "s").column("anchor_s", "s").column("release_s", "s")
      .column("holding_s", "s").column("smoothness", "m/s³")
      .column("raise_start_s", "s").column("draw_s", "s")
      .column("follow_through_end_s", "s").column("follow_through_s", "s")
      .column("jerk_rms_mps3", "m/s³").column("acc_rms_mps2", "m/s²")
      .column("smooth", "", ColumnKind::kBoolean).column("release_peak_mps2", "m/s²");
  if (pair) {
    t.column("differential_draw_rms_mps2", "m/s²").column("differential_holding_rms_mps2", "m/s²");
  }
  int smooth = 0;
  for (const ArcheryShot& shot : r.shots) {
    std::vector<double> row = {static_cast<double>(shot.number), shot.draw_start_s, shot.anchor_s,
                               shot.release_s, shot.holding_s, shot.smoothness,
                               shot.raise_start_s, shot.draw_s, shot.follow_through_end_s,
                               shot.follow_through_s, shot.jerk_rms_mps3, shot.acc_rms_mps2,
                               shot.smooth ? 1.0 : 0.0, shot.release_peak_mps2};
    if (pair) {
      row.push_back(shot.differential_draw_rms_mps2);
      row.push_back(shot.differential_holding_rms_mps2);
    }
    smooth += shot.smooth ? 1 : 0;
    t.row(row);
  }
  Json j;
  j["protocol"] = "archery";
  j["shots"] = t.items();
  j["smoothness"] = {{"definition", "jerk RMS over the last part of the draw, lower is smoother"},
                     {"unit", "m/s^3"},
                     {"window_s", o.archery.smoothness_window_s},
                     {"max_smooth_mps3", o.archery.max_smooth_jerk_rms_mps3}};
  out.summary.push_back({"shots", "", static_cast<double>(r.shots.size())});
  out.summary.push_back({"smooth_shots", "", static_cast<double>(smooth)});
  j["smooth_shots"] = smooth;
  double holding = 0.0;
  int counted = 0;
  for (const ArcheryShot& shot : r.shots) {
    if (std::isfinite(shot.holding_s)) {
      holding += shot.holding_s;
      ++counted;
    }
  }
  const double mean_holding = counted ? holding / counted : kNaN;
  addSummary(out, j, "mean_holding_s", "s", mean_holding);
  if (pair) {
    j["bow"] = {{"file", o.bow_file}, {"clock_offset_s", pair->clock_offset_s},
                {"offset_per_shot_s", pair->offset_per_shot_s}};
    out.summary.push_back({"clock_offset_s", "s", pair->clock_offset_s});
  } else {
    j["bow"] = nullptr;
  }
  out.json = j;
  out.table = t.take();

  const std::vector<double> time = s.time.materialize();
  Plot a{"acceleration_deviation", "m/s²", time, {{"|a| - g", r.acc_deviation_mps2}}, {}, {}};
  Plot jerk{"jerk", "m/s³", time, {{"jerk", r.jerk_mps3}}, {}, {}};
  for (const ArcheryShot& shot : r.shots) {
    if (std::isfinite(shot.draw_start_s) && std::isfinite(shot.anchor_s)) {
      a.spans.push_back({shot.draw_start_s, shot.anchor_s, "draw"});
    }
    if (std::isfinite(shot.anchor_s)) a.spans.push_back({shot.anchor_s, shot.release_s, "holding"});
    a.marks_s.push_back(shot.release_s);
  }
  jerk.spans = a.spans;
  jerk.marks_s = a.marks_s;
  out.plots.push_back(a);
  out.plots.push_back(jerk);
  if (pair) {
    PlotSeries dx{"x", {}}, dy{"y", {}}, dz{"z", {}};
    for (const Vec3& d : pair->differential_earth_mps2) {
      dx.values.push_back(d.x());
      dy.values.push_back(d.y());
      dz.values.push_back(d.z());
    }
    out.plots.push_back({"differential", "m/s²", time, {dx, dy, dz}, a.spans, a.marks_s});
  }
  out.warnings = r.warnings;
  if (pair) out.warnings.insert(out.warnings.end(), pair->warnings.begin(), pair->warnings.end());
  return out;
}

ProtocolOutcome holds(const ProtocolSession& s, const HoldsResult& r) {
  ProtocolOutcome out;
  out.protocol = Protocol::kHolds;
  TableBuilder t("holds");
  t.column("hold", "", ColumnKind::kInteger)
      .column("start_s", "s").column("end_s", "s").column("duration_s", "s")
      .column("roll_deg", "°").column("pitch_deg", "°").column("yaw_deg", "°")
      .column("meets_minimum", "", ColumnKind::kBoolean).column("steadiness_mps2", "m/s²");
  for (const Hold& h : r.holds) {
    t.row({static_cast<double>(h.number), h.start_s, h.end_s, h.duration_s, h.roll_deg,
           h.pitch_deg, h.yaw_deg, h.meets_minimum ? 1.0 : 0.0, h.steadiness_mps2});
  }
  Json j;
  j["protocol"] = "holds";
  j["holds"] = t.items();
  out.summary.push_back({"holds", "", static_cast<double>(r.holds.size())});
  addSummary(out, j, "min_hold_s", "s", r.min_hold_s);
  out.summary.push_back({"counted", "", static_cast<double>(r.counted)});
  j["counted"] = r.counted;
  addSummary(out, j, "total_hold_s", "s", r.total_hold_s);
  addSummary(out, j, "longest_hold_s", "s", r.longest_hold_s);
  out.json = j;
  out.table = t.take();
  // The attitude of every sample (TRIAD, as an inclinometer: right in the holds, only
  // indicative during the moves), so the coach sees which position each hold was.
  const std::vector<double> time = s.time.materialize();
  std::vector<double> roll(s.size(), kNaN), pitch(s.size(), kNaN), yaw(s.size(), kNaN);
  if (auto solver = attitude::StaticSolver::create(s.references, attitude::StaticMethod::kTriad)) {
    Mat3 c;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (solver->solve(s.acc_sensor_mps2[i], s.field_sensor_unit[i], &c) ==
          attitude::PairStatus::kOk) {
        const Vec3 e = eulerDeg(c);
        roll[i] = e.x();
        pitch[i] = e.y();
        yaw[i] = e.z();
      }
    }
  }
  // Roll and yaw unwrapped, so a hold at ±180° is one line rather than a band of jumps.
  for (std::vector<double>* angle : {&roll, &yaw}) {
    double offset = 0.0, previous = kNaN;
    for (double& a : *angle) {
      if (std::isnan(a)) continue;
      if (!std::isnan(previous)) {
        const double step = a + offset - previous;
        if (step > 180.0) offset -= 360.0;
        if (step < -180.0) offset += 360.0;
      }
      a += offset;
      previous = a;
    }
  }
  Plot p{"attitude", "°", time, {{"roll", roll}, {"pitch", pitch}, {"yaw", yaw}}, {}, {}};
  for (const Hold& h : r.holds) {
    p.spans.push_back({h.start_s, h.end_s, h.meets_minimum ? "counted" : "short"});
  }
  out.plots.push_back(p);
  out.warnings = r.warnings;
  return out;
}

ProtocolOutcome cyclic(const ProtocolSession& s, const CyclicResult& r) {
  ProtocolOutcome out;
  out.protocol = Protocol::kCyclic;
  TableBuilder t("cycles");
  t.column("cycle", "", ColumnKind::kInteger)
      .column("start_s", "s").column("duration_s", "s").column("cadence_hz", "Hz")
      .column("cadence_per_min", "1/min");
  for (const Cycle& c : r.cycles) {
    t.row({static_cast<double>(c.number), c.start_s, c.duration_s, c.cadence_hz,
           60.0 * c.cadence_hz});
  }
  Json j;
  j["protocol"] = "cyclic";
  j["cycles"] = t.items();
  addSummary(out, j, "cadence_hz", "Hz", r.cadence_hz);
  addSummary(out, j, "cadence_per_min", "1/min", 60.0 * r.cadence_hz);
  addSummary(out, j, "dominant_frequency_hz", "Hz", r.dominant_frequency_hz);
  addSummary(out, j, "mean_cycle_s", "s", r.mean_cycle_s);
  addSummary(out, j, "std_cycle_s", "s", r.std_cycle_s);
  j["rejected_cycles"] = r.rejected_cycles;
  j["motion"] = {{"start_s", r.motion_start_s}, {"end_s", r.motion_end_s}};
  if (r.reaction) {
    j["reaction"] = {{"marker_s", r.reaction->marker_s},
                     {"onset_s", r.reaction->onset_s ? Json(*r.reaction->onset_s) : Json(nullptr)},
                     {"reaction_time_s", r.reaction->reaction_time_s
                                             ? Json(*r.reaction->reaction_time_s)
                                             : Json(nullptr)}};
    out.summary.push_back({"reaction_time_s", "s", r.reaction->reaction_time_s.value_or(kNaN)});
  } else {
    j["reaction"] = nullptr;
  }
  out.json = j;
  out.table = t.take();
  // Cadence over time: each cycle's cadence at its start, per minute.
  Plot c{"cadence", "1/min", {}, {{"cadence", {}}}, {}, {}};
  for (const Cycle& cy : r.cycles) {
    c.time_s.push_back(cy.start_s);
    c.series[0].values.push_back(60.0 * cy.cadence_hz);
  }
  if (r.reaction) {
    c.marks_s.push_back(r.reaction->marker_s);
    if (r.reaction->onset_s) c.marks_s.push_back(*r.reaction->onset_s);
  }
  const std::vector<double> time = s.time.materialize();
  std::vector<double> norm(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) norm[i] = s.acc_sensor_mps2[i].norm();
  out.plots.push_back({"acceleration_norm", "m/s²", time, {{"|a|", norm}}, {}, c.marks_s});
  out.plots.push_back(c);
  out.warnings = r.warnings;
  return out;
}

void commonKeys(const ProtocolSession& s, ProtocolOutcome& out) {
  Json j;
  j["protocol"] = out.json["protocol"];
  j["samples"] = s.size();
  j["sample_rate_hz"] = s.sample_rate_hz;
  j["duration_s"] = s.time.durationS();
  for (auto it = out.json.begin(); it != out.json.end(); ++it) {
    if (it.key() != "protocol") j[it.key()] = it.value();
  }
  std::vector<std::string> warnings = s.warnings;
  warnings.insert(warnings.end(), out.warnings.begin(), out.warnings.end());
  out.warnings = warnings;
  j["warnings"] = warnings;
  out.json = j;
}

}  // namespace

std::string_view protocolName(Protocol p) {
  switch (p) {
    case Protocol::kLifting: return "lifting";
    case Protocol::kArchery: return "archery";
    case Protocol::kHolds: return "holds";
    case Protocol::kCyclic: return "cyclic";
  }
  return "lifting";
}

Result<Protocol> parseProtocol(std::string_view name) {
  for (Protocol p : {Protocol::kLifting, Protocol::kArchery, Protocol::kHolds, Protocol::kCyclic}) {
    if (protocolName(p) == name) return p;
  }
  return Error::usage("unknown protocol \"" + std::string(name) +
                      "\" (expected lifting, archery, holds or cyclic)");
}

Result<ProtocolOutcome> runProtocol(const ProtocolSession& s, const ProtocolRunOptions& o) {
  ProtocolOutcome out;
  switch (o.protocol) {
    case Protocol::kLifting: {
      auto r = analyzeLifting(s, o.lifting);
      if (!r) return r.error();
      out = lifting(s, *r);
      break;
    }
    case Protocol::kArchery: {
      if (o.bow != nullptr) {
        auto r = analyzeArcheryPair(s, *o.bow, o.archery);
        if (!r) return r.error();
        out = archery(s, r->wrist, &*r, o);
      } else {
        auto r = analyzeArchery(s, o.archery);
        if (!r) return r.error();
        out = archery(s, *r, nullptr, o);
      }
      break;
    }
    case Protocol::kHolds: {
      auto r = analyzeHolds(s, o.holds);
      if (!r) return r.error();
      out = holds(s, *r);
      break;
    }
    case Protocol::kCyclic: {
      auto r = analyzeCyclic(s, o.cyclic);
      if (!r) return r.error();
      out = cyclic(s, *r);
      break;
    }
  }
  commonKeys(s, out);
  return out;
}

std::string tableCsvText(const ProtocolTable& table) {
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c) text += ',';
    text += table.columns[c].key;
  }
  text += '\n';
  char buf[64];
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) text += ',';
      if (!std::isfinite(row[c])) continue;
      if (table.columns[c].kind != ColumnKind::kNumber) {
        text += std::to_string(std::llround(row[c]));
      } else {
        text.append(buf, io::writeShortestDouble(buf, row[c] + 0.0));
      }
    }
    text += '\n';
  }
  return text;
}

Status writeTableCsv(const std::string& path, const ProtocolTable& table) {
  auto file = io::AtomicFile::create(path);
  if (!file) return file.error();
  if (Status s = (*file)->write(tableCsvText(table)); !s) return s;
  return (*file)->commit();
}

}  // namespace geste::protocols
