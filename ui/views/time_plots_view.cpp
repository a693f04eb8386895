#include "ui/views/time_plots_view.h"

#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/plot/channel_groups.h"
#include "ui/views/channel_chart_view.h"

namespace geste::app {

namespace {
constexpr double kMinimumSamplesShown = 8.0;
}  // namespace

TimeRange sessionTimeRange(const Session& session) {
  const TimeBase& time = session.time;
  if (time.size() == 0) return {0.0, 1.0};
  const TimeRange range{time.at(0), time.at(time.size() - 1)};
  return range.isValid() ? range : TimeRange{range.begin_s - 0.5, range.begin_s + 0.5};
}

double minimumTimeSpanS(const Session& session) {
  const double step = session.time.meanStepS();
  return step > 0.0 ? kMinimumSamplesShown * step : 1e-3;
}

TimePlotsView::TimePlotsView(TimeWindow* window, QWidget* parent)
    : QWidget(parent), window_(window), content_(new QWidget), layout_(new QVBoxLayout(content_)) {
  layout_->setContentsMargins(0, 0, 0, 0);
  layout_->setSpacing(0);
  // Many generic channels would squash the charts: past their minimum height they scroll.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setWidget(content_);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);

  align_timer_.setSingleShot(true);
  align_timer_.setInterval(0);
  connect(&align_timer_, &QTimer::timeout, this, &TimePlotsView::alignPlotAreas);
}

void TimePlotsView::setSession(std::shared_ptr<const LoadedSession> session) {
  for (ChannelChartView* chart : charts_) delete chart;
  charts_.clear();
  const Session& s = *session->session;
  // The window first, so the new charts start at the new session's range.
  window_->setFull(sessionTimeRange(s), minimumTimeSpanS(s));
  for (ChannelGroup& group : groupChannels(s)) {
    // Three-axis charts get more height than a single supply or generic channel.
    const int stretch = group.channels.size() >= 3 ? 3 : 2;
    auto* chart = new ChannelChartView(session, std::move(group), window_, content_);
    layout_->addWidget(chart, stretch);
    connect(chart, &ChannelChartView::plotRectChanged, &align_timer_, qOverload<>(&QTimer::start));
    chart->setVisible(channel_charts_visible_);
    charts_.push_back(chart);
  }
  updateTimeTitles();
  requestAlignment();
}

void TimePlotsView::setLeadingCharts(const std::vector<ChannelChartView*>& charts) {
  for (const QPointer<ChannelChartView>& old : leading_) {
    if (old) layout_->removeWidget(old);
  }
  leading_.clear();
  int at = 0;
  for (ChannelChartView* chart : charts) {
    layout_->insertWidget(at++, chart, 3);
    connect(chart, &ChannelChartView::plotRectChanged, &align_timer_, qOverload<>(&QTimer::start),
            Qt::UniqueConnection);
    leading_.emplace_back(chart);
  }
  updateTimeTitles();
  requestAlignment();
}

void TimePlotsView::setChannelChartsVisible(bool visible) {
  channel_charts_visible_ = visible;
  for (ChannelChartView* chart : charts_) chart->setVisible(visible);
  updateTimeTitles();
  requestAlignment();
}

void TimePlotsView::requestAlignment() {
  publishShownCharts(shownCharts());
  align_timer_.start();
}

std::vector<ChannelChartView*> TimePlotsView::shownCharts() const {
  std::vector<ChannelChartView*> shown;
  for (const QPointer<ChannelChartView>& chart : leading_) {
    if (chart && !chart->isHidden()) shown.push_back(chart);
  }
  for (ChannelChartView* chart : charts_) {
    if (!chart->isHidden()) shown.push_back(chart);
  }
  return shown;
}

void TimePlotsView::setBanner(QWidget* banner) {
  static_cast<QVBoxLayout*>(layout())->insertWidget(0, banner);
}

void TimePlotsView::resetValueZoom() {
  for (const QPointer<ChannelChartView>& chart : leading_) {
    if (chart) chart->resetValueZoom();
  }
  for (ChannelChartView* chart : charts_) chart->resetValueZoom();
}

void TimePlotsView::updateTimeTitles() {
  // One "Time (s)" under the lowest chart shown.
  const std::vector<ChannelChartView*> shown = shownCharts();
  for (const QPointer<ChannelChartView>& chart : leading_) {
    if (chart) chart->setTimeTitleVisible(!shown.empty() && chart == shown.back());
  }
  for (ChannelChartView* chart : charts_) {
    chart->setTimeTitleVisible(!shown.empty() && chart == shown.back());
  }
}

void TimePlotsView::publishShownCharts(const std::vector<ChannelChartView*>& shown) {
  const bool same = std::equal(shown.begin(), shown.end(), published_.begin(), published_.end(),
                               [](ChannelChartView* a, const QPointer<ChannelChartView>& b) {
                                 return a == b.data();
                               });
  if (same) return;
  published_.assign(shown.begin(), shown.end());
  emit shownChartsChanged(shown);
}

void TimePlotsView::alignPlotAreas() {
  // Each chart's plot area starts after its own value labels and ends before its own legend,
  // which differ in width; extra margins pad every chart to the widest, so the time axes
  // coincide and one instant is one vertical line through all the charts.
  // Hidden charts are left out: their plot areas are stale and nobody sees them.
  const std::vector<ChannelChartView*> charts = shownCharts();
  updateTimeTitles();
  publishShownCharts(charts);
  qreal left = 0.0;
  qreal right = 0.0;
  std::vector<qreal> natural_left(charts.size());
  std::vector<qreal> natural_right(charts.size());
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const QRectF plot = charts[i]->plotRect();
    natural_left[i] = plot.left() - charts[i]->extraLeftMargin();
    natural_right[i] = charts[i]->width() - plot.right() - charts[i]->extraRightMargin();
    left = std::max(left, natural_left[i]);
    right = std::max(right, natural_right[i]);
  }
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const qreal extra_left = left - natural_left[i];
    const qreal extra_right = right - natural_right[i];
    if (std::abs(extra_left - charts[i]->extraLeftMargin()) >= 0.5 ||
        std::abs(extra_right - charts[i]->extraRightMargin()) >= 0.5) {
      charts[i]->setExtraMargins(extra_left, extra_right);
    }
  }
}

}  // namespace geste::app
