#include "ui/export/export_curves.h"

#include <QCoreApplication>
#include <algorithm>
#include <map>

namespace geste::app {
namespace {

// Every group the result computed, so the dialog can offer it: the same exportTable call the
// CLI makes with --with-quaternion/--with-flags/--with-calibrated/--with-angle, in its order.
pipeline::ExportOptions everythingIn(const pipeline::ProcessingResult& r) {
  pipeline::ExportOptions o;
  o.quaternion = !r.q_w.empty();
  o.flags = r.mode == pipeline::Mode::kDynamic || !r.gravity_norm_error_mps2.empty();
  o.calibrated = !r.acc_x_mps2.empty();
  o.angle = r.mode == pipeline::Mode::kDynamic && !r.theta_deg.empty();
  o.reliability = r.mode == pipeline::Mode::kStatic;
  return o;
}

std::string rawColumn(const Channel& c) {
  return c.unit.empty() ? c.name : c.name + " (" + c.unit + ")";
}

}  // namespace

ExportCurves ExportCurves::build(std::shared_ptr<const Session> session,
                                 std::shared_ptr<const pipeline::ProcessingResult> result) {
  ExportCurves out;
  out.session_ = std::move(session);
  out.result_ = std::move(result);
  if (out.result_) {
    auto full = pipeline::exportTable(*out.result_, everythingIn(*out.result_));
    auto standard = pipeline::exportTable(*out.result_, {});
    if (full && standard) {
      const std::vector<std::string> standard_names = standard->names();
      out.table_ = std::make_shared<const pipeline::ExportTable>(std::move(*full));
      for (const io::CsvColumn& c : out.table_->columns()) {
        ExportCurve curve;
        curve.column = c.name;
        curve.unit = columnUnit(c.name);
        curve.source = ExportCurve::Source::kResult;
        curve.standard = std::find(standard_names.begin(), standard_names.end(), c.name) !=
                         standard_names.end();
        curve.values = c.values;
        out.curves_.push_back(std::move(curve));
      }
    }
  }
  if (out.session_) {
    const std::size_t rows = out.result_ ? out.result_->size() : out.session_->rows();
    for (const Channel& c : out.session_->channels) {
      if (c.values.size() != rows) continue;
      ExportCurve curve;
      curve.column = rawColumn(c);
      curve.unit = c.unit;
      curve.source = ExportCurve::Source::kRaw;
      // Without a result the raw channels are the export (what `geste` writes of a session).
      curve.standard = !out.result_;
      curve.values = c.values;
      out.curves_.push_back(std::move(curve));
    }
  }
  return out;
}

const ExportCurve* ExportCurves::find(const std::string& column) const {
  for (const ExportCurve& c : curves_) {
    if (c.column == column) return &c;
  }
  return nullptr;
}

const TimeBase& ExportCurves::time() const {
  static const TimeBase kNone;
  if (result_) return result_->time;
  if (session_) return session_->time;
  return kNone;
}

std::vector<std::string> ExportCurves::standardColumns() const {
  std::vector<std::string> out;
  for (const ExportCurve& c : curves_) {
    if (c.standard) out.push_back(c.column);
  }
  return out;
}

std::string columnUnit(const std::string& column) {
  static const std::map<std::string, std::string> kExact = {
      {"q_w", "1"},           {"q_x", "1"},         {"q_y", "1"},
      {"q_z", "1"},           {"moving", "1"},      {"disturbed", "1"},
      {"no_attitude", "1"},   {"unconstrained", "1"}, {"reliable", "1"},
      {"filtered", "1"},      {"field_x", "|Ht|"},
      {"field_y", "|Ht|"},    {"field_z", "|Ht|"},  {"field_norm", "|Ht|"},
      {"field_norm_error", "|Ht|"}, {"axial_field_deviation", "|Ht|"}};
  if (auto it = kExact.find(column); it != kExact.end()) return it->second;
  static const std::vector<std::pair<std::string, std::string>> kSuffixes = {
      {"_deg", "deg"}, {"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_m", "m"}, {"_N", "N"},
      {"_W", "W"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (column.size() > suffix.size() &&
        column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return unit;
    }
  }
  return "";
}

QString curveDescription(const ExportCurve& curve) {
  // Qt's tr() needs a QObject context; these are plain names, so QCoreApplication::translate
  // with one context keeps them in one block of the .ts files.
  const auto t = [](const char* text) {
    return QCoreApplication::translate("geste::app::ExportCurves", text);
  };
  static const std::map<std::string, const char*> kNames = {
      {"roll_deg", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Roll")},
      {"pitch_deg", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Pitch")},
      {"yaw_deg", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Yaw")},
      {"ax_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Earth-frame acceleration, north")},
      {"ay_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Earth-frame acceleration, west")},
      {"az_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Earth-frame acceleration, up")},
      {"vx_mps", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Velocity, north")},
      {"vy_mps", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Velocity, west")},
      {"vz_mps", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Velocity, up")},
      {"px_m", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Position, north")},
      {"py_m", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Position, west")},
      {"pz_m", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Position, up")},
      {"fx_N", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Force, north")},
      {"fy_N", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Force, west")},
      {"fz_N", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Force, up")},
      {"power_W", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Power")},
      {"axial_field_deviation",
       QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Field along the free axis, deviation")},
      {"theta_deg", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Angle about the free axis")},
      {"q_w", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Quaternion, w")},
      {"q_x", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Quaternion, x")},
      {"q_y", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Quaternion, y")},
      {"q_z", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Quaternion, z")},
      {"moving", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Moving (flag)")},
      {"disturbed", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Magnetic disturbance (flag)")},
      {"no_attitude", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "No attitude (flag)")},
      {"unconstrained", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Unconstrained (flag)")},
      {"reliable", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Reliable (flag)")},
      {"filtered", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Low-passed (flag)")},
      {"gravity_norm_error_mps2",
       QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Gravity norm error")},
      {"field_norm_error", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Field norm error")},
      {"dip_error_deg", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Dip angle error")},
      {"acc_x_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated acceleration, x")},
      {"acc_y_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated acceleration, y")},
      {"acc_z_mps2", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated acceleration, z")},
      {"acc_norm_mps2",
       QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated acceleration, norm")},
      {"field_x", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated field, x")},
      {"field_y", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated field, y")},
      {"field_z", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated field, z")},
      {"field_norm", QT_TRANSLATE_NOOP("geste::app::ExportCurves", "Calibrated field, norm")},
  };
  if (curve.source == ExportCurve::Source::kRaw) {
    return QCoreApplication::translate("geste::app::ExportCurves", "Raw channel %1")
        .arg(QString::fromStdString(curve.column));
  }
  if (auto it = kNames.find(curve.column); it != kNames.end()) return t(it->second);
  return QString::fromStdString(curve.column);
}

}  // namespace geste::app
