#include "ui/views/live_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/controllers/acquisition_controller.h"
#include "ui/plot/angle_wrap.h"
#include "ui/plot/channel_groups.h"

namespace geste::app {

void decimateLive(const std::deque<double>& time_s, const std::deque<double>& values, double t0,
                  double t1, int columns, QList<QPointF>* out) {
  out->clear();
  if (time_s.empty() || columns <= 0 || !(t1 > t0)) return;
  const auto first = std::lower_bound(time_s.begin(), time_s.end(), t0);
  const std::size_t begin = static_cast<std::size_t>(first - time_s.begin());
  const std::size_t end = time_s.size();
  if (begin >= end) return;
  const std::size_t n = end - begin;
  if (n <= 2 * static_cast<std::size_t>(columns)) {
    out->reserve(static_cast<qsizetype>(n));
    for (std::size_t i = begin; i < end; ++i) {
      if (std::isfinite(values[i])) out->append(QPointF(time_s[i], values[i]));
    }
    return;
  }
  out->reserve(2 * columns);
  const double width = (t1 - t0) / columns;
  std::size_t i = begin;
  for (int col = 0; col < columns && i < end; ++col) {
    const double col_end = col + 1 == columns ? std::numeric_limits<double>::infinity()
                                              : t0 + (col + 1) * width;
    std::size_t lo = end, hi = end;
    for (; i < end && time_s[i] < col_end; ++i) {
      if (!std::isfinite(values[i])) continue;
      if (lo == end || values[i] < values[lo]) lo = i;
      if (hi == end || values[i] > values[hi]) hi = i;
    }
    if (lo == end) continue;
    const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
    out->append(QPointF(time_s[a], values[a]));
    if (b != a) out->append(QPointF(time_s[b], values[b]));
  }
}

LiveChart::LiveChart(const QString& title, std::vector<int> curves, std::vector<int> wrapped,
                     QWidget* parent)
    : QChartView(parent), title_(title), wanted_(std::move(curves)), wrapped_(std::move(wrapped)),
      time_axis_(new QValueAxis), value_axis_(new QValueAxis) {
  auto* chart = new QChart;
  chart->setMargins(QMargins(4, 0, 4, 0));
  // The title above the plot: an axis title would be cut to "Accelerati…" on a short chart.
  chart->setTitle(title_);
  QFont title_font = chart->titleFont();
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->legend()->setAlignment(Qt::AlignRight);
  // Small enough that the seven volts' entries fit the height of a chart of four.
  QFont legend_font = chart->legend()->font();
  legend_font.setPointSizeF(legend_font.pointSizeF() * 0.8);
  chart->legend()->setFont(legend_font);
  chart->setAnimationOptions(QChart::NoAnimation);
  time_axis_->setTitleText(tr("Time (s)"));
  time_axis_->setLabelFormat(QStringLiteral("%.0f"));
  time_axis_->setTickCount(6);
  value_axis_->setTickCount(5);
  chart->addAxis(time_axis_, Qt::AlignBottom);
  chart->addAxis(value_axis_, Qt::AlignLeft);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing, false);
  setMinimumHeight(120);
}

void LiveChart::setTimeTitleVisible(bool visible) {
  time_axis_->setTitleVisible(visible);
}

void LiveChart::makeSeries(const LiveTrace& trace) {
  for (QLineSeries* s : series_) {
    chart()->removeSeries(s);
    delete s;
  }
  for (auto& runs : runs_) {
    for (QLineSeries* s : runs) {
      chart()->removeSeries(s);
      delete s;
    }
  }
  runs_.clear();
  series_.clear();
  shown_.clear();
  buffers_.clear();
  names_ = trace.names;
  for (int i = 0; i < trace.names.size(); ++i) {
    if (!wanted_.empty() && std::find(wanted_.begin(), wanted_.end(), i) == wanted_.end()) {
      continue;
    }
    auto* s = new QLineSeries;
    const QString name = trace.names[i];
    s->setName(name);
    QPen pen(name.startsWith(QLatin1Char('|')) ? kScalarColour
                                               : channelColour(name.toStdString()));
    pen.setWidthF(1.2);
    // The magnetometer's volts dashed next to the accelerometer's, which share the colours.
    if (name.size() == 2 && name.startsWith(QLatin1Char('h'))) pen.setStyle(Qt::DashLine);
    s->setPen(pen);
    chart()->addSeries(s);
    s->attachAxis(time_axis_);
    s->attachAxis(value_axis_);
    series_.push_back(s);
    shown_.push_back(i);
  }
  buffers_.resize(series_.size());
  runs_.resize(series_.size());
  // Angles: roll red, pitch green, yaw blue (the axes they turn about).
  if (trace.names.size() == 3 && trace.units.value(0) == QStringLiteral("deg")) {
    const QColor colours[3] = {kAxisXColour, kAxisYColour, kAxisZColour};
    for (std::size_t k = 0; k < series_.size(); ++k) {
      QPen pen = series_[k]->pen();
      pen.setColor(colours[shown_[k] % 3]);
      series_[k]->setPen(pen);
    }
  }
}

void LiveChart::show(const LiveTrace& trace, double end_s) {
  if (trace.names != names_) makeSeries(trace);
  const double t1 = std::max(end_s, span_s_);
  const double t0 = t1 - span_s_;
  const int columns = std::max(16, static_cast<int>(chart()->plotArea().width()));
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  std::vector<PlotPoint> points;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const auto c = static_cast<std::size_t>(shown_[k]);
    if (c >= trace.values.size()) continue;
    decimateLive(trace.time_s, trace.values[c], t0, t1, columns, &buffers_[k]);
    for (const QPointF& p : buffers_[k]) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
    std::size_t used_runs = 0;
    if (std::find(wrapped_.begin(), wrapped_.end(), shown_[k]) != wrapped_.end()) {
      points.clear();
      for (const QPointF& p : buffers_[k]) points.push_back({p.x(), p.y()});
      const PolylineRuns runs = breakAtWraps(points, AngleSamples::kWrapped);
      for (std::size_t r = 0; r < runs.runCount(); ++r) {
        QList<QPointF> run;
        for (const PlotPoint& p : runs.run(r)) run.append(QPointF(p.x, p.y));
        if (r == 0) {
          buffers_[k] = std::move(run);
          continue;
        }
        if (used_runs == runs_[k].size()) {
          auto* extra = new QLineSeries;
          extra->setPen(series_[k]->pen());
          chart()->addSeries(extra);
          extra->attachAxis(time_axis_);
          extra->attachAxis(value_axis_);
          for (QLegendMarker* m : chart()->legend()->markers(extra)) m->setVisible(false);
          runs_[k].push_back(extra);
        }
        runs_[k][used_runs++]->replace(run);
      }
      if (runs.runCount() == 0) buffers_[k].clear();
    }
    for (std::size_t r = used_runs; r < runs_[k].size(); ++r) runs_[k][r]->clear();
    series_[k]->replace(buffers_[k]);
  }
  time_axis_->setRange(t0, t1);
  if (std::isfinite(lo)) {
    const double pad = std::max(0.05 * (hi - lo), 1e-3 * std::max(1.0, std::abs(hi)));
    value_axis_->setRange(lo - pad, hi + pad);
    value_axis_->applyNiceNumbers();
  }
}

}  // namespace geste::app
