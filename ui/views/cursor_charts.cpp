#include "ui/views/cursor_charts.h"

#include <algorithm>

#include "ui/controllers/tools_controller.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_overlay.h"

namespace geste::app {

CursorCharts::CursorCharts(ToolsController* tools, QObject* parent)
    : QObject(parent), tools_(tools) {
  tools_->addCurveProvider(this, [this] { return visibleCurves(); });
}

std::vector<ChannelChartView*> CursorCharts::shownCharts() const {
  std::vector<ChannelChartView*> shown;
  for (const QPointer<ChannelChartView>& chart : charts_) {
    if (chart) shown.push_back(chart);
  }
  return shown;
}

std::vector<CurveRef> CursorCharts::visibleCurves() const {
  std::vector<CurveRef> curves;
  for (ChannelChartView* chart : shownCharts()) {
    const std::shared_ptr<const PlotCurves>& plotted = chart->curves();
    if (!plotted) continue;
    const ChannelGroup& group = chart->group();
    const QString unit = unitOfAxisTitle(group.value_axis_title);
    for (std::size_t k = 0; k < group.channels.size() && k < chart->series().size(); ++k) {
      if (!chart->series()[k]->isVisible()) continue;
      const PlotChannel& channel = group.channels[k];
      if (channel.index >= plotted->curveCount()) continue;
      CurveRef ref;
      ref.label = channel.label;
      ref.group = group.title;
      ref.unit = unit;
      ref.colour = channel.colour;
      ref.chart = chart;
      ref.time = &plotted->time();
      ref.values = plotted->pyramid(channel.index).values();
      ref.owner = plotted;  // keeps the samples alive while the tools hold the reference
      ref.wrapped_deg = channel.wrapped_deg;
      curves.push_back(std::move(ref));
    }
  }
  return curves;
}

void CursorCharts::setCharts(const std::vector<ChannelChartView*>& charts) {
  charts_.assign(charts.begin(), charts.end());
  std::erase_if(with_overlay_, [](const QPointer<ChannelChartView>& c) { return c.isNull(); });
  for (ChannelChartView* chart : charts) {
    if (std::find(with_overlay_.begin(), with_overlay_.end(), chart) != with_overlay_.end()) continue;
    new CursorOverlay(chart, tools_);
    with_overlay_.emplace_back(chart);
    // A curve hidden or shown from the legend changes the panel's rows.
    for (QLineSeries* line : chart->series()) {
      connect(line, &QLineSeries::visibleChanged, tools_, &ToolsController::notifyCurvesChanged,
              Qt::UniqueConnection);
    }
  }
  tools_->notifyCurvesChanged();
}

}  // namespace geste::app
