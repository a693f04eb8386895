#include "ui/views/result_plots.h"

#include <QAction>
#include <QSettings>

#include "ui/views/result_plots_chart.h"
#include "ui/views/time_plots_view.h"

namespace geste::app {

namespace {
QString settingsKey(PlotGroup group) {
  return QStringLiteral("view/plots/") + plotGroupSettingsKey(group);
}
const QString kBandsKey = QStringLiteral("view/uncertaintyBands");
}  // namespace

ResultPlots::ResultPlots(ProcessingState* state, TimePlotsView* plots, TimeWindow* window,
                         QObject* parent)
    : QObject(parent),
      state_(state),
      plots_(plots),
      window_(window),
      bands_action_(new QAction(tr("&Uncertainty bands (Eq. 9)"), this)) {
  const QSettings settings;
  for (PlotGroup group : kAllPlotGroups) {
    auto* action = new QAction(plotGroupName(group), this);
    action->setCheckable(true);
    action->setChecked(settings.value(settingsKey(group), plotGroupShownByDefault(group)).toBool());
    action->setObjectName(QStringLiteral("plotGroup_") + plotGroupSettingsKey(group));
    connect(action, &QAction::toggled, this,
            [this, group](bool shown) { setGroupShown(group, shown); });
    group_actions_.push_back(action);
    by_group_[group] = action;
  }
  bands_action_->setCheckable(true);
  bands_action_->setChecked(settings.value(kBandsKey, false).toBool());
  bands_action_->setStatusTip(
      tr("Shade the Eq. 9 bound of the calibrated acceleration and field around each axis"));
  connect(bands_action_, &QAction::toggled, this, &ResultPlots::setBandsShown);
  state_->setBandsWanted(bands_action_->isChecked());
  connect(state_, &ProcessingState::runChanged, this, &ResultPlots::showRun);
  showRun(state_->run());
}

ResultPlots::~ResultPlots() {
  for (const QPointer<ResultChartView>& chart : charts_) delete chart.data();
}

QAction* ResultPlots::actionFor(PlotGroup group) const {
  const auto it = by_group_.find(group);
  return it == by_group_.end() ? nullptr : it->second;
}

bool ResultPlots::isGroupShown(PlotGroup group) const {
  const QAction* action = actionFor(group);
  return action != nullptr && action->isChecked();
}

void ResultPlots::setGroupShown(PlotGroup group, bool shown) {
  QAction* action = actionFor(group);
  if (action == nullptr) return;
  if (action->isChecked() != shown) action->setChecked(shown);  // comes back here once
  QSettings().setValue(settingsKey(group), shown);
  applyVisibility();
}

bool ResultPlots::bandsShown() const { return bands_action_->isChecked(); }

void ResultPlots::setBandsShown(bool shown) {
  if (bands_action_->isChecked() != shown) bands_action_->setChecked(shown);
  QSettings().setValue(kBandsKey, shown);
  state_->setBandsWanted(shown);
  for (const QPointer<ResultChartView>& chart : charts_) {
    if (chart) chart->setBandsVisible(shown);
  }
}

std::vector<ResultChartView*> ResultPlots::charts() const {
  std::vector<ResultChartView*> charts;
  for (const QPointer<ResultChartView>& chart : charts_) {
    if (chart) charts.push_back(chart);
  }
  return charts;
}

ResultChartView* ResultPlots::chart(const QString& id) const {
  for (const QPointer<ResultChartView>& chart : charts_) {
    if (chart && chart->spec().id == id) return chart;
  }
  return nullptr;
}

void ResultPlots::showRun(const std::shared_ptr<const ProcessedRun>& run) {
  // The new charts first, then the old ones go: both in this one event, so no frame shows
  // the plots without charts.
  std::vector<QPointer<ResultChartView>> old = std::move(charts_);
  charts_.clear();
  std::vector<ChannelChartView*> leading;
  if (run) {
    for (ResultChart& spec : run->plots->chartsInCurrentLanguage()) {
      auto* chart = new ResultChartView(run->plots, std::move(spec), window_, plots_);
      chart->setBandsVisible(bandsShown());
      charts_.emplace_back(chart);
      leading.push_back(chart);
    }
  }
  plots_->setLeadingCharts(leading);
  for (const QPointer<ResultChartView>& chart : old) delete chart.data();
  applyVisibility();
  emit chartsChanged();
}

void ResultPlots::applyVisibility() {
  for (const QPointer<ResultChartView>& chart : charts_) {
    if (chart) chart->setVisible(isGroupShown(chart->spec().group));
  }
  const bool any_result_shown = std::any_of(
      charts_.begin(), charts_.end(),
      [](const QPointer<ResultChartView>& c) { return c && !c->isHidden(); });
  plots_->setChannelChartsVisible(isGroupShown(PlotGroup::kRawVoltages) || !any_result_shown);
  plots_->requestAlignment();
}

}  // namespace geste::app
