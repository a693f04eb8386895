#pragma once
// The result charts in the central plots: for every finished run, one ResultChartView per
// chart of the result (attitude, earth-frame acceleration, velocity, position, force, power,
// calibrated acceleration and field), handed to TimePlotsView so they sit above the channel
// charts on the one time axis. The View menu's check actions choose the groups shown
// (remembered in QSettings, "view/plots/<group>"), and one shows the Eq. 9 bands.
// While there is no result the raw voltages are shown whatever their check says, so the
// window never goes blank.

#include <QObject>
#include <QPointer>
#include <map>
#include <memory>
#include <vector>

#include "ui/models/processing_state.h"
#include "ui/plot/result_groups.h"

class QAction;

namespace geste::app {

class ResultChartView;
class TimePlotsView;
class TimeWindow;

class ResultPlots : public QObject {
  Q_OBJECT

 public:
  ResultPlots(ProcessingState* state, TimePlotsView* plots, TimeWindow* window,
              QObject* parent = nullptr);
  ~ResultPlots() override;

  // One checkable action per plot group (kAllPlotGroups order), and the bands' toggle.
  const std::vector<QAction*>& groupActions() const { return group_actions_; }
  QAction* actionFor(PlotGroup group) const;
  QAction* bandsAction() const { return bands_action_; }

  bool isGroupShown(PlotGroup group) const;
  void setGroupShown(PlotGroup group, bool shown);  // remembered
  bool bandsShown() const;
  void setBandsShown(bool shown);

  // The charts of the current result, top to bottom (shown or not).
  std::vector<ResultChartView*> charts() const;
  ResultChartView* chart(const QString& id) const;  // "angles", "field", … or null

 signals:
  void chartsChanged();

 private:
  void showRun(const std::shared_ptr<const ProcessedRun>& run);
  void applyVisibility();

  ProcessingState* state_;
  TimePlotsView* plots_;
  TimeWindow* window_;
  std::vector<QPointer<ResultChartView>> charts_;
  std::vector<QAction*> group_actions_;
  std::map<PlotGroup, QAction*> by_group_;
  QAction* bands_action_;
};

}  // namespace geste::app
