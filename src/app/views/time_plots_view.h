#pragma once
// The central plots: one ChannelChartView per channel group, stacked, all on the shared
// TimeWindow, their plot areas lined up so one instant sits at one x on every chart.

#include <QTimer>
#include <QWidget>
#include <memory>
#include <vector>

#include "app/models/loaded_session.h"
#include "app/models/time_window.h"

class QVBoxLayout;

namespace geste::app {

class ChannelChartView;

class TimePlotsView : public QWidget {
  Q_OBJECT

 public:
  explicit TimePlotsView(TimeWindow* window, QWidget* parent = nullptr);

  // Replaces the charts with those of `session` and shows all of it.
  void setSession(std::shared_ptr<const LoadedSession> session);
  const std::vector<ChannelChartView*>& charts() const { return charts_; }

 private:
  void alignPlotAreas();

  TimeWindow* window_;
  QWidget* content_;
  QVBoxLayout* layout_;
  std::vector<ChannelChartView*> charts_;
  QTimer align_timer_;  // coalesces the alignments that relayouts ask for
};

// The time extent of a session as the plots show it: first to last sample; the narrowest
// zoom is a few sample intervals.
TimeRange sessionTimeRange(const Session& session);
double minimumTimeSpanS(const Session& session);

}  // namespace geste::app
