#pragma once
// Connects the reading tools to whatever charts the central plots hold: one CursorOverlay on
// every ChannelChartView of the TimePlotsView (the channel charts, and the result charts
// "wbproc" lays out above them), and the CurveProvider that tells the ToolsController which
// curves are visible, top chart first, each chart's curves in legend order.
//
// It finds the charts instead of being handed them: charts come and go (a session opened, a
// result computed, a group shown or hidden) through code the tools do not own, and a chart
// added to the plots is a child added to their content widget. That event (and the layout
// request a chart shown or hidden causes) schedules one rescan on the next turn of the event
// loop; the rescan attaches overlays to new charts and tells the tools the curves changed.

#include <QObject>
#include <QTimer>
#include <vector>

#include "ui/models/curve_readout.h"

namespace geste::app {

class ChannelChartView;
class TimePlotsView;
class ToolsController;

class CursorCharts : public QObject {
  Q_OBJECT

 public:
  CursorCharts(TimePlotsView* plots, ToolsController* tools, QObject* parent = nullptr);

  // The charts shown, top to bottom.
  std::vector<ChannelChartView*> shownCharts() const;
  // The visible curves of the shown charts (what the provider gives the tools).
  std::vector<CurveRef> visibleCurves() const;
  // Attaches overlays to charts that have none and tells the tools the curves may have
  // changed (also done by itself soon after any chart comes, goes, shows or hides).
  void rescan();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  TimePlotsView* plots_;
  ToolsController* tools_;
  QWidget* content_ = nullptr;  // the widget the charts are laid out in
  QTimer rescan_timer_;
};

}  // namespace geste::app
