#pragma once
// Which charts show a processing result and how they look (docs/workbench.md): attitude (roll, pitch, yaw
// — static or fused —, or θ about the free axis), the calibrated acceleration with |G| against g and the field with
// |H| against its reference (references dashed), the earth-frame acceleration, velocity and
// position, force and power, the fusion's angular rate and gyro bias. x red, y green, z blue; norms dark grey.
//
// ResultPlotData is everything the charts of one result need, built once on the worker thread:
// a min/max pyramid per curve (as the channel charts have), the shaded spans, and the Eq. 9
// bounds when asked for. The curves are not copied: the pyramids index the result's own
// vectors, which the data keeps alive (a 1-hour 1 kHz result has 20-odd curves of 29 MB
// each: copies would double the memory). It is the PlotCurves its charts draw from: the
// result's time base and one pyramid per curve or bound.

#include <QColor>
#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ui/plot/channel_groups.h"
#include "ui/plot/min_max_pyramid.h"
#include "ui/plot/plot_curves.h"
#include "ui/plot/result_spans.h"
#include "core/analysis/uncertainty.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/pipeline/processing_result.h"

namespace geste::app {

// The groups of charts a user can show or hide (View menu). Velocity and position are one
// group, as are force and power: they come and go together.
enum class PlotGroup : int {
  kRawVoltages,        // the session's channels (TimePlotsView's charts)
  kAngles,             // roll, pitch, yaw (static) or θ (dynamic)
  kAcceleration,       // calibrated acceleration, sensor frame, |G| against g
  kField,              // calibrated field, sensor frame, |H| against its reference
  kEarthAcceleration,  // dynamic: earth-frame acceleration, gravity removed
  kKinematics,         // dynamic: velocity and position
  kForcePower,         // dynamic with a mass: force and power
  kAngularRate,        // fusion: calibrated angular rate and the filter's gyro bias
};
inline constexpr PlotGroup kAllPlotGroups[] = {
    PlotGroup::kAngles,      PlotGroup::kEarthAcceleration, PlotGroup::kKinematics,
    PlotGroup::kForcePower,  PlotGroup::kAngularRate,       PlotGroup::kAcceleration,
    PlotGroup::kField,       PlotGroup::kRawVoltages,
};
QString plotGroupName(PlotGroup group);       // the View menu's words: "Attitude angles"
QString plotGroupSettingsKey(PlotGroup group);  // "angles", "raw", ... (QSettings, project)
bool plotGroupShownByDefault(PlotGroup group);  // all but the raw voltages

// The Eq. 9 bounds of the calibrated readings, value ∓ ΔA per axis (analysis::
// computeUncertainty gives ΔA; the bounds are what a band is drawn between).
struct UncertaintyBounds {
  std::array<std::vector<double>, 3> acc_lower, acc_upper;
  std::array<std::vector<double>, 3> field_lower, field_upper;
};
// The bounds around the result's calibrated curves. Empty (no curves) when the result has no
// calibrated readings or the sizes differ.
UncertaintyBounds uncertaintyBounds(const pipeline::ProcessingResult& result,
                                    const analysis::UncertaintySeries& uncertainty);

// One chart of a result.
struct ResultChart {
  PlotGroup group = PlotGroup::kAngles;
  QString id;              // "angles", "acceleration", "field", "earth_acceleration", ...
  ChannelGroup channels;   // title, value axis title, curves (indices of this data's curves)
  std::optional<double> reference;  // a dashed horizontal line: g, |Ht|
  QString reference_label;          // its legend text: "g = 9.81 m/s²"
  struct Band {
    std::size_t lower = 0;  // curve indices of the two bounds
    std::size_t upper = 0;
    QColor colour;
  };
  std::vector<Band> bands;  // Eq. 9 bands (empty without bounds)
  unsigned shading = 0;     // spanBit() of the SpanKinds this chart shades
};

class ResultPlotData final : public PlotCurves {
 public:
  // Builds the charts, pyramids and spans of `result` (never null). `bounds` (optional) adds
  // the bands. Progress 0..1 over the pyramids; false cancels (Error::cancelled()).
  static Result<std::shared_ptr<const ResultPlotData>> build(
      std::shared_ptr<const pipeline::ProcessingResult> result,
      std::optional<UncertaintyBounds> bounds = std::nullopt, const ProgressCallback& progress = {});

  const pipeline::ProcessingResult& result() const { return *result_; }
  std::shared_ptr<const pipeline::ProcessingResult> sharedResult() const { return result_; }
  const TimeBase& time() const override;
  std::size_t curveCount() const override { return pyramids_.size(); }
  const MinMaxPyramid& pyramid(std::size_t index) const override { return pyramids_[index]; }
  const std::vector<ResultChart>& charts() const { return charts_; }
  // The same charts described again in the language installed now (titles, axis titles,
  // legends, references); the curve indices are the same. Cheap: no curve is touched.
  std::vector<ResultChart> chartsInCurrentLanguage() const;
  const std::vector<SpanSet>& spans() const { return spans_; }
  // The chart of that id, or null.
  const ResultChart* chart(const QString& id) const;
  // The values of curve `index` (a result curve or a bound).
  std::span<const double> values(std::size_t index) const;
  bool hasBands() const { return has_bands_; }

  struct Store;  // what the charts' curves live in (result_groups.cpp)

 private:
  ResultPlotData() = default;

  std::shared_ptr<const pipeline::ProcessingResult> result_;
  std::shared_ptr<const Store> store_;
  std::vector<MinMaxPyramid> pyramids_;  // one per store_->curves
  std::vector<ResultChart> charts_;
  std::vector<SpanSet> spans_;
  bool has_bands_ = false;
};

}  // namespace geste::app
