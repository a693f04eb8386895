#include "ui/plot/result_groups.h"

#include <QCoreApplication>
#include <QLocale>

namespace geste::app {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ResultGroups", text); }

const QColor kAxisColours[3] = {kAxisXColour, kAxisYColour, kAxisZColour};

}  // namespace

QString plotGroupName(PlotGroup group) {
  switch (group) {
    case PlotGroup::kRawVoltages:
      return tr("Raw voltages");
    case PlotGroup::kAngles:
      return tr("Attitude angles");
    case PlotGroup::kAcceleration:
      return tr("Calibrated acceleration");
    case PlotGroup::kField:
      return tr("Calibrated magnetic field");
    case PlotGroup::kEarthAcceleration:
      return tr("Earth-frame acceleration");
    case PlotGroup::kKinematics:
      return tr("Velocity and position");
    case PlotGroup::kForcePower:
      return tr("Force and power");
    case PlotGroup::kAngularRate:
      return tr("Angular rate and gyro bias");
  }
  return QString();
}

QString plotGroupSettingsKey(PlotGroup group) {
  switch (group) {
    case PlotGroup::kRawVoltages:
      return QStringLiteral("raw");
    case PlotGroup::kAngles:
      return QStringLiteral("angles");
    case PlotGroup::kAcceleration:
      return QStringLiteral("acceleration");
    case PlotGroup::kField:
      return QStringLiteral("field");
    case PlotGroup::kEarthAcceleration:
      return QStringLiteral("earth_acceleration");
    case PlotGroup::kKinematics:
      return QStringLiteral("kinematics");
    case PlotGroup::kForcePower:
      return QStringLiteral("force_power");
    case PlotGroup::kAngularRate:
      return QStringLiteral("angular_rate");
  }
  return QString();
}

// A coach opening a session wants the answer, not the sensor's voltages; the raw charts come
// back with one click (and show by themselves while there is no result).
bool plotGroupShownByDefault(PlotGroup group) { return group != PlotGroup::kRawVoltages; }

UncertaintyBounds uncertaintyBounds(const pipeline::ProcessingResult& r,
                                    const analysis::UncertaintySeries& u) {
  UncertaintyBounds b;
  const std::size_t n = r.size();
  if (r.acc_x_mps2.size() != n || r.field_x.size() != n || u.acc_mps2.size() != n ||
      u.field_unit.size() != n) {
    return b;
  }
  const std::vector<double>* acc[3] = {&r.acc_x_mps2, &r.acc_y_mps2, &r.acc_z_mps2};
  const std::vector<double>* field[3] = {&r.field_x, &r.field_y, &r.field_z};
  for (int k = 0; k < 3; ++k) {
    b.acc_lower[k].resize(n);
    b.acc_upper[k].resize(n);
    b.field_lower[k].resize(n);
    b.field_upper[k].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      b.acc_lower[k][i] = (*acc[k])[i] - u.acc_mps2[i][k];
      b.acc_upper[k][i] = (*acc[k])[i] + u.acc_mps2[i][k];
      b.field_lower[k][i] = (*field[k])[i] - u.field_unit[i][k];
      b.field_upper[k][i] = (*field[k])[i] + u.field_unit[i][k];
    }
  }
  return b;
}

struct ResultPlotData::Store {
  std::shared_ptr<const pipeline::ProcessingResult> result;
  UncertaintyBounds bounds;
  TimeBase time;                                // the result's
  std::vector<std::span<const double>> curves;  // the curves and bounds the charts draw
};

namespace {

// Adds curves to a store and charts to a list, skipping what the result did not compute.
// Relabelling (`relabel`): the curves are already in the store; only the charts are described
// again, in the language now installed, with the same curve indices (same order, same rule).
class ChartBuilder {
 public:
  // `store` null: relabelling (the curves are already there, their indices are counted).
  ChartBuilder(const TimeBase& time, ResultPlotData::Store* store, std::vector<ResultChart>& charts)
      : time_(time), store_(store), charts_(charts) {}

  // Starts a chart; finish() keeps it when it got at least one curve.
  void begin(PlotGroup group, const char* id, const QString& title, const QString& axis,
             unsigned shading) {
    chart_ = ResultChart{};
    chart_.group = group;
    chart_.id = QString::fromLatin1(id);
    chart_.channels.title = title;
    chart_.channels.value_axis_title = axis;
    chart_.shading = shading;
  }
  // Adds `values` as a curve; returns its channel index, or nullopt when it is empty.
  std::optional<std::size_t> curve(const QString& label, const QColor& colour,
                                   const std::vector<double>& values, bool wrapped_deg = false) {
    if (values.empty() || values.size() != time_.size()) return std::nullopt;
    const std::size_t index = addChannel(values);
    chart_.channels.channels.push_back(PlotChannel{index, label, colour, wrapped_deg});
    return index;
  }
  void band(std::optional<std::size_t> of, const std::vector<double>& lower,
            const std::vector<double>& upper, const QColor& colour) {
    if (!of || lower.size() != time_.size() ||
        upper.size() != time_.size()) {
      return;
    }
    const std::size_t lo = addChannel(lower);
    const std::size_t hi = addChannel(upper);
    chart_.bands.push_back({lo, hi, colour});
  }
  void reference(double value, const QString& label) {
    chart_.reference = value;
    chart_.reference_label = label;
  }
  void finish() {
    if (!chart_.channels.channels.empty()) charts_.push_back(std::move(chart_));
  }

 private:
  std::size_t addChannel(const std::vector<double>& values) {
    if (store_ != nullptr) store_->curves.emplace_back(values);
    return next_++;
  }

  const TimeBase& time_;
  ResultPlotData::Store* store_;
  std::vector<ResultChart>& charts_;
  std::size_t next_ = 0;  // the index of the next curve in the store
  ResultChart chart_;
};

QString number(double value, int decimals) { return QLocale().toString(value, 'f', decimals); }

void addCharts(ChartBuilder& b, const pipeline::ProcessingResult& r, const UncertaintyBounds& u) {
  const bool is_static = r.mode == pipeline::Mode::kStatic;
  const bool is_fusion = r.mode == pipeline::Mode::kFusion;
  const unsigned still = spanBit(SpanKind::kStill);
  const QString deg = tr("Angle (deg)");
  const QString mps2 = tr("Acceleration (m/s²)");

  if (is_static) {
    b.begin(PlotGroup::kAngles, "angles", tr("Attitude"), deg,
            still | spanBit(SpanKind::kMoving) | spanBit(SpanKind::kDisturbed) |
                spanBit(SpanKind::kNoAttitude));
    b.curve(tr("roll"), kAxisXColour, r.roll_deg, /*wrapped_deg=*/true);
    b.curve(tr("pitch"), kAxisYColour, r.pitch_deg);
    b.curve(tr("yaw"), kAxisZColour, r.yaw_deg, /*wrapped_deg=*/true);
  } else if (is_fusion) {
    // Z-Y-X angles of the fused quaternion; yaw from magnetic north (9D) or the start (6D).
    b.begin(PlotGroup::kAngles, "angles", tr("Orientation (fused)"), deg,
            still | spanBit(SpanKind::kDisturbed));
    b.curve(tr("roll"), kAxisXColour, r.roll_deg, /*wrapped_deg=*/true);
    b.curve(tr("pitch"), kAxisYColour, r.pitch_deg);
    b.curve(tr("yaw"), kAxisZColour, r.yaw_deg, /*wrapped_deg=*/true);
  } else {
    b.begin(PlotGroup::kAngles, "angles", tr("Angle about the free axis"), deg,
            still | spanBit(SpanKind::kUnconstrained) | spanBit(SpanKind::kNoAttitude));
    b.curve(tr("θ"), kScalarColour, r.theta_deg);
  }
  b.finish();

  b.begin(PlotGroup::kEarthAcceleration, "earth_acceleration",
          tr("Earth-frame acceleration (gravity removed)"), mps2,
          still | spanBit(SpanKind::kUnconstrained));
  b.curve(tr("north (x)"), kAxisXColour, r.acc_earth_x_mps2);
  b.curve(tr("west (y)"), kAxisYColour, r.acc_earth_y_mps2);
  b.curve(tr("up (z)"), kAxisZColour, r.acc_earth_z_mps2);
  b.finish();

  b.begin(PlotGroup::kKinematics, "velocity", tr("Velocity"), tr("Velocity (m/s)"), still);
  b.curve(tr("north (x)"), kAxisXColour, r.vel_x_mps);
  b.curve(tr("west (y)"), kAxisYColour, r.vel_y_mps);
  b.curve(tr("up (z)"), kAxisZColour, r.vel_z_mps);
  b.finish();
  b.begin(PlotGroup::kKinematics, "position", tr("Position"), tr("Position (m)"), still);
  b.curve(tr("north (x)"), kAxisXColour, r.pos_x_m);
  b.curve(tr("west (y)"), kAxisYColour, r.pos_y_m);
  b.curve(tr("up (z)"), kAxisZColour, r.pos_z_m);
  b.finish();

  b.begin(PlotGroup::kForcePower, "force", tr("Force"), tr("Force (N)"), still);
  b.curve(tr("north (x)"), kAxisXColour, r.force_x_N);
  b.curve(tr("west (y)"), kAxisYColour, r.force_y_N);
  b.curve(tr("up (z)"), kAxisZColour, r.force_z_N);
  b.finish();
  b.begin(PlotGroup::kForcePower, "power", tr("Power"), tr("Power (W)"), still);
  b.curve(tr("power"), kScalarColour, r.power_W);
  b.finish();

  const std::vector<double>* acc[3] = {&r.acc_x_mps2, &r.acc_y_mps2, &r.acc_z_mps2};
  const QString axis_labels[3] = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  b.begin(PlotGroup::kAcceleration, "acceleration", tr("Calibrated acceleration (sensor frame)"),
          mps2, still | (is_static ? spanBit(SpanKind::kMoving) : 0u));
  for (int k = 0; k < 3; ++k) {
    const auto index = b.curve(axis_labels[k], kAxisColours[k], *acc[k]);
    b.band(index, u.acc_lower[k], u.acc_upper[k], kAxisColours[k]);
  }
  if (b.curve(tr("|G|"), kScalarColour, r.acc_norm_mps2)) {
    b.reference(r.references.gravity_mps2,
                tr("g = %1 m/s²").arg(number(r.references.gravity_mps2, 3)));
  }
  b.finish();

  const std::vector<double>* field[3] = {&r.field_x, &r.field_y, &r.field_z};
  b.begin(PlotGroup::kField, "field", tr("Calibrated magnetic field (sensor frame)"),
          tr("Field (normalised)"), still | spanBit(SpanKind::kDisturbed));
  for (int k = 0; k < 3; ++k) {
    const auto index = b.curve(axis_labels[k], kAxisColours[k], *field[k]);
    b.band(index, u.field_lower[k], u.field_upper[k], kAxisColours[k]);
  }
  if (b.curve(tr("|H|"), kScalarColour, r.field_norm)) {
    const double reference = r.attitude_references.field_earth_unit.norm();
    b.reference(reference, tr("reference |H| = %1").arg(number(reference, 2)));
  }
  b.finish();

  // Fusion: the calibrated rate the filter integrated and the filter's running bias estimate.
  const std::vector<double>* rate[3] = {&r.gyr_x_rps, &r.gyr_y_rps, &r.gyr_z_rps};
  b.begin(PlotGroup::kAngularRate, "angular_rate", tr("Angular rate (sensor frame)"),
          tr("Angular rate (rad/s)"), still);
  for (int k = 0; k < 3; ++k) b.curve(axis_labels[k], kAxisColours[k], *rate[k]);
  b.finish();
  const std::vector<double>* bias[3] = {&r.gyro_bias_x_rps, &r.gyro_bias_y_rps,
                                        &r.gyro_bias_z_rps};
  b.begin(PlotGroup::kAngularRate, "gyro_bias", tr("Gyroscope bias estimate"),
          tr("Angular rate (rad/s)"), still);
  for (int k = 0; k < 3; ++k) b.curve(axis_labels[k], kAxisColours[k], *bias[k]);
  b.finish();
}

}  // namespace

Result<std::shared_ptr<const ResultPlotData>> ResultPlotData::build(
    std::shared_ptr<const pipeline::ProcessingResult> result,
    std::optional<UncertaintyBounds> bounds, const ProgressCallback& progress) {
  auto store = std::make_shared<Store>();
  store->result = result;
  if (bounds) store->bounds = std::move(*bounds);
  store->time = result->time;

  std::shared_ptr<ResultPlotData> data(new ResultPlotData);
  data->result_ = result;
  ChartBuilder builder(store->time, store.get(), data->charts_);
  addCharts(builder, *result, store->bounds);
  for (const ResultChart& chart : data->charts_) {
    if (!chart.bands.empty()) data->has_bands_ = true;
  }

  const std::size_t count = store->curves.size();
  data->pyramids_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double from = static_cast<double>(i) / static_cast<double>(count);
    const double to = static_cast<double>(i + 1) / static_cast<double>(count);
    MinMaxPyramid pyramid = MinMaxPyramid::build(store->curves[i], subProgress(progress, from, to));
    if (pyramid.isCancelled()) return Error::cancelled();
    data->pyramids_.push_back(std::move(pyramid));
  }
  data->spans_ = resultSpans(*result);
  data->store_ = store;
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return std::shared_ptr<const ResultPlotData>(std::move(data));
}

const TimeBase& ResultPlotData::time() const { return store_->time; }

std::vector<ResultChart> ResultPlotData::chartsInCurrentLanguage() const {
  std::vector<ResultChart> charts;
  ChartBuilder builder(store_->time, nullptr, charts);
  addCharts(builder, *store_->result, store_->bounds);
  return charts;
}

const ResultChart* ResultPlotData::chart(const QString& id) const {
  for (const ResultChart& c : charts_) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

std::span<const double> ResultPlotData::values(std::size_t index) const {
  return index < store_->curves.size() ? store_->curves[index] : std::span<const double>();
}

}  // namespace geste::app
