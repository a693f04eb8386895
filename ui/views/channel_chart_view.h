#pragma once
// One chart of the time plots: the channels of one group (ChannelGroup) over the shared
// TimeWindow. It draws what decimate() gives for the visible range and its plot width, and
// turns the mouse into requests to the window: the wheel zooms around the time under the
// cursor, a left drag draws a rubber band to zoom into, a right/middle drag pans, arrow keys
// pan and +/- zoom. The window clamps and tells every chart. Shift+wheel zooms this chart's
// value axis around the value under the pointer (until resetValueZoom(); otherwise the value
// axis fits what is visible).
//
// Ticks: 5 to 10 round ones on each axis (axis_ticks.h), fewer only when the labels would
// not fit; the time axis reads m:ss past ten minutes. Numbers in the user's locale.
//
// The chart's own time axis follows the window; if anything else moves it (QChart::zoom,
// a later feature), rangeChanged feeds the window, guarded by applying_ so the echo of our
// own setRange() never loops back.

#include <QCategoryAxis>
#include <QChartView>
#include <QLineSeries>
#include <QList>
#include <QPointF>
#include <QRubberBand>
#include <QTimer>
#include <QValueAxis>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ui/models/time_window.h"
#include "ui/plot/channel_groups.h"
#include "ui/plot/angle_wrap.h"
#include "ui/plot/plot_curves.h"

namespace geste::app {

class ChannelChartView : public QChartView {
  Q_OBJECT

 public:
  // `group`'s channel indices are curve indices of `curves`.
  ChannelChartView(std::shared_ptr<const PlotCurves> curves, ChannelGroup group,
                   TimeWindow* window, QWidget* parent = nullptr);

  const ChannelGroup& group() const { return group_; }
  // What this chart draws from (the cursors' readouts and range statistics read it too).
  const std::shared_ptr<const PlotCurves>& curves() const { return curves_; }
  QValueAxis* timeAxis() const { return time_axis_; }
  // The time axis' tick labels as shown, left to right.
  QStringList timeLabels() const { return time_axis_->categoriesLabels(); }
  QValueAxis* valueAxis() const { return value_axis_; }
  const std::vector<QLineSeries*>& series() const { return series_; }
  // The line drawn for series k when it is a wrapped angle, in runs broken at ±180° (empty
  // runs otherwise).
  const PolylineRuns& wrappedRuns(std::size_t k) const { return wrapped_runs_[k]; }

  // The plot area (where the curves are) in this widget's coordinates.
  QRectF plotRect() const;
  // The pixel columns the curves are decimated to (device pixels of the plot's width).
  int columns() const { return columns_; }
  void setTimeTitleVisible(bool visible);
  // Extra margins, so the plot areas of stacked charts line up (TimePlotsView).
  qreal extraLeftMargin() const { return extra_left_; }
  qreal extraRightMargin() const { return extra_right_; }
  void setExtraMargins(qreal left, qreal right);

  // Re-decimates every visible curve for the window's range and the current plot width.
  void redraw();
  // Zooms the value axis by `factor` (< 1: in) around `anchor`; it then no longer fits the
  // visible curves until resetValueZoom().
  void zoomValuesAround(double anchor, double factor);
  void resetValueZoom();
  bool isValueZoomed() const { return value_zoom_.has_value(); }

 signals:
  void plotRectChanged();

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  // The wrapped angles' lines, broken at ±180° (see wrapped_runs_).
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  enum class Drag { kNone, kZoom, kPan };

  void followTimeAxis(qreal min, qreal max);
  void onPlotAreaChanged();
  int columnsFor(double width_px) const;
  void toggleSeries(int index);
  void setTimeRange(double min, double max, double width_px);
  void setValueRange(double min, double max, double height_px);
  double timeAtX(double x_px) const;
  double valueAtY(double y_px) const;

  std::shared_ptr<const PlotCurves> curves_;
  ChannelGroup group_;
  TimeWindow* window_;
  QCategoryAxis* time_axis_;
  QValueAxis* value_axis_;
  std::vector<QLineSeries*> series_;
  std::vector<QList<QPointF>> buffers_;  // one per series, reused across redraws
  // Per series: for a wrapped angle (PlotChannel::wrapped_deg), its decimated line cut into
  // runs at the ±180° seam (ui/plot/angle_wrap.h), painted by drawForeground; its QLineSeries
  // keeps the points (the legend, the tools, hit tests) with a transparent pen, because a
  // QLineSeries cannot leave a gap and would cross the chart at every wrap. Empty otherwise.
  std::vector<PolylineRuns> wrapped_runs_;
  QTimer redraw_timer_;                  // coalesces the redraws a resize asks for
  int columns_ = 0;
  bool applying_ = false;
  qreal extra_left_ = 0.0;
  qreal extra_right_ = 0.0;
  std::optional<std::pair<double, double>> value_zoom_;  // min, max when zoomed by hand

  Drag drag_ = Drag::kNone;
  QPointF press_pos_;
  TimeRange press_range_;
  QRubberBand* rubber_band_;
};

}  // namespace geste::app
