#include "ui/views/cursor_charts.h"

#include <QEvent>
#include <QScrollArea>
#include <algorithm>

#include "ui/controllers/tools_controller.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_overlay.h"
#include "ui/views/result_plots_chart.h"
#include "ui/views/time_plots_view.h"

namespace geste::app {

CursorCharts::CursorCharts(TimePlotsView* plots, ToolsController* tools, QObject* parent)
    : QObject(parent), plots_(plots), tools_(tools) {
  if (auto* scroll = plots_->findChild<QScrollArea*>()) content_ = scroll->widget();
  if (content_ != nullptr) content_->installEventFilter(this);
  rescan_timer_.setSingleShot(true);
  rescan_timer_.setInterval(0);
  connect(&rescan_timer_, &QTimer::timeout, this, &CursorCharts::rescan);
  tools_->addCurveProvider([this] { return visibleCurves(); });
  rescan();
}

bool CursorCharts::eventFilter(QObject* watched, QEvent* event) {
  if (watched == content_) {
    switch (event->type()) {
      case QEvent::ChildAdded:
      case QEvent::ChildRemoved:
      case QEvent::LayoutRequest:
        rescan_timer_.start();
        break;
      default:
        break;
    }
  }
  return false;
}

std::vector<ChannelChartView*> CursorCharts::shownCharts() const {
  std::vector<ChannelChartView*> shown;
  if (content_ == nullptr) return shown;
  for (ChannelChartView* chart :
       content_->findChildren<ChannelChartView*>(Qt::FindDirectChildrenOnly)) {
    if (!chart->isHidden()) shown.push_back(chart);
  }
  std::stable_sort(shown.begin(), shown.end(),
                   [](const ChannelChartView* a, const ChannelChartView* b) {
                     return a->y() < b->y();
                   });
  return shown;
}

std::vector<CurveRef> CursorCharts::visibleCurves() const {
  std::vector<CurveRef> curves;
  for (ChannelChartView* chart : shownCharts()) {
    const std::shared_ptr<const LoadedSession>& loaded = chart->loadedSession();
    if (!loaded) continue;
    // A result chart's plot session names its curves but the values live in the result,
    // kept alive by the chart's plot data, not by the plot session.
    std::shared_ptr<const void> owner = loaded;
    if (const auto* result_chart = qobject_cast<const ResultChartView*>(chart)) {
      owner = result_chart->data();
    }
    const ChannelGroup& group = chart->group();
    const QString unit = unitOfAxisTitle(group.value_axis_title);
    for (std::size_t k = 0; k < group.channels.size() && k < chart->series().size(); ++k) {
      if (!chart->series()[k]->isVisible()) continue;
      const PlotChannel& channel = group.channels[k];
      if (channel.index >= loaded->pyramids.size()) continue;
      CurveRef ref;
      ref.label = channel.label;
      ref.unit = unit;
      ref.colour = channel.colour;
      ref.chart = chart;
      ref.time = &loaded->session->time;
      ref.values = loaded->pyramids[channel.index].values();
      ref.owner = owner;
      curves.push_back(std::move(ref));
    }
  }
  return curves;
}

void CursorCharts::rescan() {
  for (ChannelChartView* chart : shownCharts()) {
    if (chart->viewport()->findChild<CursorOverlay*>(QString(), Qt::FindDirectChildrenOnly)) {
      continue;
    }
    new CursorOverlay(chart, tools_);
    // A curve hidden or shown from the legend changes the panel's rows.
    for (QLineSeries* line : chart->series()) {
      connect(line, &QLineSeries::visibleChanged, tools_, &ToolsController::notifyCurvesChanged,
              Qt::UniqueConnection);
    }
  }
  tools_->notifyCurvesChanged();
}

}  // namespace geste::app
