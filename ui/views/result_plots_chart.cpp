#include "ui/views/result_plots_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QPainter>
#include <QPen>
#include <algorithm>

#include "ui/plot/decimation.h"

namespace geste::app {

namespace {
constexpr int kMinimumHeightPx = 130;  // a result has more charts than a session has groups
constexpr int kBandAlpha = 70;
// Spans closer than this are painted as one: at a full-session zoom a flickering flag would
// otherwise be thousands of one-pixel rectangles.
constexpr double kMergeGapPx = 1.0;

QColor withAlpha(QColor colour, int alpha) {
  colour.setAlpha(alpha);
  return colour;
}
}  // namespace

QBrush ResultChartView::spanBrush(SpanKind kind) {
  switch (kind) {
    case SpanKind::kStill:
      return QBrush(QColor(0x64, 0x78, 0xa0, 36));  // a quiet blue-grey: "held still"
    case SpanKind::kMoving:
      return QBrush(QColor(0x60, 0x60, 0x60, 110), Qt::BDiagPattern);
    case SpanKind::kDisturbed:
      return QBrush(QColor(0xff, 0x8c, 0x00, 70));  // orange: a warning
    case SpanKind::kUnconstrained:
      return QBrush(QColor(0x94, 0x47, 0xb8, 120), Qt::FDiagPattern);
    case SpanKind::kNoAttitude:
      return QBrush(QColor(0xd6, 0x27, 0x28, 120), Qt::DiagCrossPattern);
  }
  return QBrush();
}

QString ResultChartView::spanLabel(SpanKind kind) {
  switch (kind) {
    case SpanKind::kStill:
      return tr("still");
    case SpanKind::kMoving:
      return tr("moving");
    case SpanKind::kDisturbed:
      return tr("field disturbed");
    case SpanKind::kUnconstrained:
      return tr("off the free axis");
    case SpanKind::kNoAttitude:
      return tr("no attitude");
  }
  return QString();
}

ResultChartView::ResultChartView(std::shared_ptr<const ResultPlotData> data, ResultChart spec,
                                 TimeWindow* window, QWidget* parent)
    : ChannelChartView(data, spec.channels, window, parent),
      data_(std::move(data)),
      spec_(std::move(spec)),
      time_window_(window) {
  setMinimumHeight(kMinimumHeightPx);
  QChart* c = chart();
  if (spec_.reference) {
    reference_ = new QLineSeries(this);
    reference_->setName(spec_.reference_label);
    QPen pen(kScalarColour);
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.0);
    pen.setCosmetic(true);
    reference_->setPen(pen);
    const TimeRange full = window->full();
    reference_->append(full.begin_s, *spec_.reference);
    reference_->append(full.end_s, *spec_.reference);
    c->addSeries(reference_);
    reference_->attachAxis(timeAxis());
    reference_->attachAxis(valueAxis());
    QLegendMarker* marker = c->legend()->markers(reference_).value(0);
    if (marker != nullptr) {
      connect(marker, &QLegendMarker::clicked, this, [this] {
        reference_->setVisible(!reference_->isVisible());
        QLegendMarker* m = chart()->legend()->markers(reference_).value(0);
        if (m != nullptr) m->setVisible(true);
      });
    }
  }
  for (const ResultChart::Band& band : spec_.bands) {
    auto* lower = new QLineSeries(this);
    auto* upper = new QLineSeries(this);
    auto* area = new QAreaSeries(upper, lower);
    area->setParent(this);
    area->setName(tr("Eq. 9 uncertainty"));
    area->setPen(Qt::NoPen);
    area->setBrush(withAlpha(band.colour, kBandAlpha));
    area->setVisible(false);
    c->addSeries(area);
    area->attachAxis(timeAxis());
    area->attachAxis(valueAxis());
    bands_.push_back(area);
  }
  band_buffers_.resize(2 * bands_.size());
  // One legend entry per kind of shading shown: an empty area series in its brush.
  for (const SpanSet& set : data_->spans()) {
    if ((spec_.shading & spanBit(set.kind)) == 0) continue;
    shaded_.push_back(&set);
    auto* swatch = new QAreaSeries(new QLineSeries(this));
    swatch->setParent(this);
    swatch->setName(spanLabel(set.kind));
    swatch->setBrush(spanBrush(set.kind));
    // The legend square takes the series' brush and pen: the shading's own colour is too
    // faint to read there, so its border is the colour at full strength.
    QColor border = spanBrush(set.kind).color();
    border.setAlpha(255);
    swatch->setPen(QPen(border, 1.5));
    c->addSeries(swatch);
    swatch->attachAxis(timeAxis());
    swatch->attachAxis(valueAxis());
    QBrush legend_brush = spanBrush(set.kind);
    QColor legend_colour = legend_brush.color();
    legend_colour.setAlpha(std::max(legend_colour.alpha(), 120));
    legend_brush.setColor(legend_colour);
    for (QLegendMarker* m : c->legend()->markers(swatch)) m->setBrush(legend_brush);
  }
  for (QAreaSeries* area : bands_) {
    for (QLegendMarker* m : c->legend()->markers(area)) m->setVisible(false);
  }
  connect(window, &TimeWindow::visibleChanged, this, [this] {
    redrawBands();
    viewport()->update();
  });
  connect(this, &ChannelChartView::plotRectChanged, this, [this] {
    redrawBands();
    viewport()->update();
  });
}

void ResultChartView::setBandsVisible(bool visible) {
  bands_visible_ = visible;
  for (QAreaSeries* area : bands_) {
    area->setVisible(visible);
    for (QLegendMarker* m : chart()->legend()->markers(area)) m->setVisible(false);
  }
  redrawBands();
}

void ResultChartView::redrawBands() {
  if (!bands_visible_ || bands_.empty()) return;
  const TimeRange visible = time_window_->visible();
  for (std::size_t b = 0; b < bands_.size(); ++b) {
    const ResultChart::Band& band = spec_.bands[b];
    decimate(data_->pyramid(band.lower), data_->time(), visible, columns(),
             &band_buffers_[2 * b]);
    decimate(data_->pyramid(band.upper), data_->time(), visible, columns(),
             &band_buffers_[2 * b + 1]);
    bands_[b]->lowerSeries()->replace(band_buffers_[2 * b]);
    bands_[b]->upperSeries()->replace(band_buffers_[2 * b + 1]);
  }
}

std::vector<QRectF> ResultChartView::spanRects(const SpanSet& set, const QRectF& plot) const {
  std::vector<QRectF> rects;
  const double t0 = timeAxis()->min();
  const double t1 = timeAxis()->max();
  if (!(t1 > t0) || plot.width() <= 0.0) return rects;
  const double px_per_s = plot.width() / (t1 - t0);
  const auto [first, last] = visibleSpans(set.spans, {t0, t1});
  for (std::size_t i = first; i < last; ++i) {
    const double x0 = std::max(plot.left(), plot.left() + (set.spans[i].begin_s - t0) * px_per_s);
    const double x1 = std::min(plot.right(), plot.left() + (set.spans[i].end_s - t0) * px_per_s);
    if (x1 < x0) continue;
    if (!rects.empty() && x0 - rects.back().right() <= kMergeGapPx) {
      rects.back().setRight(std::max(rects.back().right(), x1));
    } else {
      rects.emplace_back(QPointF(x0, plot.top()), QPointF(std::max(x1, x0 + 1.0), plot.bottom()));
    }
  }
  return rects;
}

std::vector<QRectF> ResultChartView::shadedRects(SpanKind kind) const {
  for (const SpanSet* set : shaded_) {
    if (set->kind == kind) return spanRects(*set, plotRect());
  }
  return {};
}

void ResultChartView::drawForeground(QPainter* painter, const QRectF& rect) {
  ChannelChartView::drawForeground(painter, rect);
  if (shaded_.empty()) return;
  // The painter is in scene coordinates here.
  const QRectF plot = chart()->mapRectToScene(chart()->plotArea());
  painter->save();
  painter->setClipRect(plot);
  painter->setPen(Qt::NoPen);
  for (const SpanSet* set : shaded_) {
    painter->setBrush(spanBrush(set->kind));
    for (const QRectF& r : spanRects(*set, plot)) painter->drawRect(r);
  }
  painter->restore();
}

}  // namespace geste::app
