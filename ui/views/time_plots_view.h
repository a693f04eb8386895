#pragma once
// The central plots: one ChannelChartView per channel group, stacked, all on the shared
// TimeWindow, their plot areas lined up so one instant sits at one x on every chart.
// Whoever works on the charts shown (the cursors' overlays, the plot export) is told by
// shownChartsChanged() whenever the set or its order changes, rather than searching the
// widget tree.

#include <QPointer>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <vector>

#include "ui/models/loaded_session.h"
#include "ui/models/time_window.h"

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

  // Charts another view makes (the processing results): laid out above the channel
  // charts, in this order, on the same time axis and lined up with them. The caller keeps
  // them (deleting one takes it out); a new call replaces the previous list in the layout.
  void setLeadingCharts(const std::vector<ChannelChartView*>& charts);
  // Shows or hides the channel charts (View > Raw voltages), for this and later sessions.
  void setChannelChartsVisible(bool visible);
  bool channelChartsVisible() const { return channel_charts_visible_; }
  // Lines up the plot areas again soon, and says the charts shown if they changed (a
  // leading chart was shown or hidden).
  // Publishes the charts shown now (a tool reading the cursors never sees a deleted chart's
  // gap) and aligns their plot areas on the next event, once their layout has settled.
  void requestAlignment();

  // A bar shown over the charts, outside their scrolling (the window's failure banner).
  void setBanner(QWidget* banner);

  // Every chart's value axis back to fitting its visible curves (after Shift+wheel).
  void resetValueZoom();

  // The charts shown, top to bottom: the leading charts, then the channel charts.
  std::vector<ChannelChartView*> shownCharts() const;

 signals:
  void shownChartsChanged(const std::vector<geste::app::ChannelChartView*>& charts);

 private:
  void alignPlotAreas();
  void updateTimeTitles();
  void publishShownCharts(const std::vector<ChannelChartView*>& shown);

  TimeWindow* window_;
  QWidget* content_;
  QVBoxLayout* layout_;
  std::vector<ChannelChartView*> charts_;
  std::vector<QPointer<ChannelChartView>> leading_;
  std::vector<QPointer<ChannelChartView>> published_;  // as last said by shownChartsChanged
  bool channel_charts_visible_ = true;
  QTimer align_timer_;  // coalesces the alignments that relayouts ask for
};

// The time extent of a session as the plots show it: first to last sample; the narrowest
// zoom is a few sample intervals.
TimeRange sessionTimeRange(const Session& session);
double minimumTimeSpanS(const Session& session);

}  // namespace geste::app
