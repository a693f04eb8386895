#pragma once
// Connects the reading tools to the charts shown in the central plots: one CursorOverlay on
// every chart (the channel charts, and the result charts above them), and the CurveProvider
// that tells the ToolsController which curves are visible, top chart first, each chart's
// curves in legend order.
//
// It is handed the charts (TimePlotsView::shownChartsChanged, in order, top to bottom)
// whenever they come, go, show or hide; a curve hidden or shown from a legend changes the
// visible curves too, and tells the tools.

#include <QObject>
#include <QPointer>
#include <vector>

#include "ui/models/curve_readout.h"

namespace geste::app {

class ChannelChartView;
class ToolsController;

class CursorCharts : public QObject {
  Q_OBJECT

 public:
  explicit CursorCharts(ToolsController* tools, QObject* parent = nullptr);

  // The charts shown, top to bottom.
  std::vector<ChannelChartView*> shownCharts() const;
  // The visible curves of the shown charts (what the provider gives the tools).
  std::vector<CurveRef> visibleCurves() const;
  // The charts shown now: overlays go on those that have none, the tools hear of the change.
  void setCharts(const std::vector<ChannelChartView*>& charts);

 private:
  ToolsController* tools_;
  std::vector<QPointer<ChannelChartView>> charts_;
  std::vector<QPointer<ChannelChartView>> with_overlay_;
};

}  // namespace geste::app
