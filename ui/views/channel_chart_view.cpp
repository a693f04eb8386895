#include "ui/views/channel_chart_view.h"

#include <QChart>
#include <QFontMetrics>
#include <QLocale>
#include <QKeyEvent>
#include <QLegend>
#include <QLegendMarker>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/plot/axis_ticks.h"
#include "ui/plot/decimation.h"

namespace geste::app {

namespace {
constexpr double kKeyPanFraction = 0.1;    // an arrow key pans by a tenth of the span
constexpr double kMinRubberBandPx = 4.0;   // a shorter drag is a click, not a zoom
constexpr double kLabelGapPx = 14.0;     // between two time labels
constexpr double kValuePxPerTick = 28.0;  // a value label's height and a gap
constexpr double kValueMargin = 0.05;  // of the data's span, above and below
// The value axis spans at least this fraction of the level: a steady 5.000 V supply with
// 0.2 mV of noise would otherwise fill its chart with the noise and read as a wild signal.
constexpr double kMinValueSpanFraction = 0.01;
const QMargins kBaseMargins{4, 2, 12, 2};
}  // namespace

ChannelChartView::ChannelChartView(std::shared_ptr<const PlotCurves> curves, ChannelGroup group,
                                   TimeWindow* window, QWidget* parent)
    : QChartView(new QChart, parent),
      curves_(std::move(curves)),
      group_(std::move(group)),
      window_(window),
      time_axis_(new QCategoryAxis(this)),
      value_axis_(new QValueAxis(this)),
      rubber_band_(new QRubberBand(QRubberBand::Rectangle, viewport())) {
  QChart* c = chart();
  c->setTitle(group_.title);
  c->setAnimationOptions(QChart::NoAnimation);
  c->setBackgroundRoundness(0);
  c->setMargins(kBaseMargins);
  QFont title_font = c->titleFont();
  title_font.setBold(true);
  c->setTitleFont(title_font);
  // On the right, not under the title: a line of height per chart is worth more than the
  // width of a short list, and TimePlotsView pads the right edges level as well.
  c->legend()->setAlignment(Qt::AlignRight);
  c->legend()->setVisible(true);

  c->setLocalizeNumbers(true);
  time_axis_->setTitleVisible(false);
  time_axis_->setTitleText(tr("Time (s)"));
  time_axis_->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  value_axis_->setTitleText(group_.value_axis_title);
  c->addAxis(time_axis_, Qt::AlignBottom);
  c->addAxis(value_axis_, Qt::AlignLeft);

  for (const PlotChannel& channel : group_.channels) {
    auto* line = new QLineSeries(this);
    line->setName(channel.label);
    QColor colour = channel.colour;
    if (channel.wrapped_deg) colour.setAlpha(0);  // drawn by drawForeground, broken at ±180°
    QPen pen(colour);
    pen.setWidthF(1.0);
    pen.setCosmetic(true);
    line->setPen(pen);
    c->addSeries(line);
    line->attachAxis(time_axis_);
    line->attachAxis(value_axis_);
    series_.push_back(line);
  }
  buffers_.resize(series_.size());
  wrapped_runs_.resize(series_.size());
  const QList<QLegendMarker*> markers = c->legend()->markers();
  for (std::size_t k = 0; k < series_.size() && k < static_cast<std::size_t>(markers.size());
       ++k) {
    if (group_.channels[k].wrapped_deg) markers[static_cast<int>(k)]->setBrush(group_.channels[k].colour);
  }
  for (int i = 0; i < markers.size(); ++i) {
    connect(markers[i], &QLegendMarker::clicked, this, [this, i] { toggleSeries(i); });
  }

  // Drops go to the main window, which opens the file (QGraphicsView would swallow them).
  setAcceptDrops(false);
  viewport()->setAcceptDrops(false);
  setRubberBand(QChartView::NoRubberBand);
  setFocusPolicy(Qt::ClickFocus);
  setMinimumHeight(150);
  rubber_band_->hide();

  redraw_timer_.setSingleShot(true);
  redraw_timer_.setInterval(0);
  connect(&redraw_timer_, &QTimer::timeout, this, &ChannelChartView::redraw);
  connect(window_, &TimeWindow::visibleChanged, this, &ChannelChartView::redraw);
  connect(time_axis_, &QValueAxis::rangeChanged, this, &ChannelChartView::followTimeAxis);
  connect(c, &QChart::plotAreaChanged, this, &ChannelChartView::onPlotAreaChanged);
  redraw();
}

QRectF ChannelChartView::plotRect() const {
  // Not mapFromScene(): it rounds to whole pixels, and the columns follow the exact width.
  return viewportTransform().mapRect(chart()->mapRectToScene(chart()->plotArea()));
}

void ChannelChartView::setTimeTitleVisible(bool visible) { time_axis_->setTitleVisible(visible); }

void ChannelChartView::setExtraMargins(qreal left, qreal right) {
  extra_left_ = std::max<qreal>(0.0, left);
  extra_right_ = std::max<qreal>(0.0, right);
  QMargins margins = kBaseMargins;
  margins.setLeft(kBaseMargins.left() + static_cast<int>(std::lround(extra_left_)));
  margins.setRight(kBaseMargins.right() + static_cast<int>(std::lround(extra_right_)));
  chart()->setMargins(margins);
}

void ChannelChartView::redraw() {
  const TimeRange visible = window_->visible();
  const QRectF plot = chart()->plotArea();
  // Before the first layout the plot area is empty: the widget's width is a fair guess, and
  // the layout's plotAreaChanged will redraw at the true width.
  const double width_px = plot.width() > 1.0 ? plot.width() : std::max(1, width() - 100);
  columns_ = columnsFor(width_px);

  const TimeBase& time = curves_->time();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    if (!series_[k]->isVisible()) continue;
    const std::size_t channel = group_.channels[k].index;
    decimate(curves_->pyramid(channel), time, visible, columns_, &buffers_[k]);
    for (const QPointF& p : buffers_[k]) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }

  // Qt Charts recomputes (and strokes, for hit testing) every curve of a chart synchronously
  // on each axis change: emptied first, the curves make those updates free, and each is
  // computed once, by its replace().
  for (std::size_t k = 0; k < series_.size(); ++k) {
    if (series_[k]->isVisible() && series_[k]->count() > 0) series_[k]->clear();
  }
  applying_ = true;
  setTimeRange(visible.begin_s, visible.end_s, width_px);
  applying_ = false;
  const double height_px = plot.height() > 1.0 ? plot.height() : 100.0;
  if (value_zoom_) {
    setValueRange(value_zoom_->first, value_zoom_->second, height_px);
  } else if (lo <= hi) {  // else nothing is visible: the value axis stays as it is
    const double level = std::max(std::abs(lo), std::abs(hi));
    const double min_span = std::max(kMinValueSpanFraction * level, 1e-9);
    if (hi - lo < min_span) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.5 * min_span;
      hi = mid + 0.5 * min_span;
    }
    const double pad = kValueMargin * (hi - lo);
    setValueRange(lo - pad, hi + pad, height_px);
  }
  for (std::size_t k = 0; k < series_.size(); ++k) {
    if (series_[k]->isVisible()) series_[k]->replace(buffers_[k]);
    wrapped_runs_[k] = {};
    if (!group_.channels[k].wrapped_deg || !series_[k]->isVisible()) continue;
    std::vector<PlotPoint> points(static_cast<std::size_t>(buffers_[k].size()));
    for (qsizetype i = 0; i < buffers_[k].size(); ++i) {
      points[static_cast<std::size_t>(i)] = {buffers_[k][i].x(), buffers_[k][i].y()};
    }
    wrapped_runs_[k] = breakAtWraps(points, AngleSamples::kWrapped);
  }
  viewport()->update();
}

void ChannelChartView::drawForeground(QPainter* painter, const QRectF& rect) {
  QChartView::drawForeground(painter, rect);
  QChart* c = chart();
  painter->save();
  painter->setClipRect(c->mapRectToScene(c->plotArea()));
  painter->setRenderHint(QPainter::Antialiasing, renderHints().testFlag(QPainter::Antialiasing));
  QPolygonF line;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const PolylineRuns& runs = wrapped_runs_[k];
    if (runs.points.empty() || !series_[k]->isVisible()) continue;
    QPen pen = series_[k]->pen();
    pen.setColor(group_.channels[k].colour);
    painter->setPen(pen);
    for (std::size_t r = 0; r < runs.runCount(); ++r) {
      line.clear();
      for (const PlotPoint& p : runs.run(r)) {
        line << c->mapToScene(c->mapToPosition(QPointF(p.x, p.y), series_[k]));
      }
      if (line.size() == 1) line << line.front();  // a lone sample: a dot
      painter->drawPolyline(line);
    }
  }
  painter->restore();
}

void ChannelChartView::setTimeRange(double min, double max, double width_px) {
  // 5 to 10 ticks, fewer only when the widest label would not fit between them.
  std::vector<AxisTick> ticks = timeTicks(min, max);
  const QFontMetrics metrics(time_axis_->labelsFont());
  int widest = 0;
  for (const AxisTick& tick : ticks) {
    widest = std::max(widest, metrics.horizontalAdvance(QString::fromStdString(tick.label)));
  }
  const double room_px = widest + kLabelGapPx;
  if (!ticks.empty() && static_cast<double>(ticks.size()) * room_px > width_px) {
    const int fit = std::max(2, static_cast<int>(width_px / (2.0 * room_px)));
    ticks = timeTicks(min, max, fit, 2 * fit);
  }
  const TimeLabels labels = timeLabelsFor(min, max);
  const QString title = labels == TimeLabels::kSeconds ? tr("Time (s)")
                        : labels == TimeLabels::kMinutes ? tr("Time (min:s)")
                                                         : tr("Time (h:min:s)");
  if (time_axis_->titleText() != title) time_axis_->setTitleText(title);
  const QChar point = QLocale().decimalPoint().front();
  for (const QString& old : time_axis_->categoriesLabels()) time_axis_->remove(old);
  time_axis_->setRange(min, max);
  time_axis_->setStartValue(min);
  for (const AxisTick& tick : ticks) {
    QString label = QString::fromStdString(tick.label);
    if (point != QLatin1Char('.')) label.replace(QLatin1Char('.'), point);
    time_axis_->append(label, tick.value);
  }
}

void ChannelChartView::setValueRange(double min, double max, double height_px) {
  const int fit = std::clamp(static_cast<int>(height_px / kValuePxPerTick), 2, kMinTicks);
  const TickStep step = roundTickStep(min, max, fit, 2 * fit);
  value_axis_->setTickType(QValueAxis::TicksDynamic);
  value_axis_->setLabelFormat(QStringLiteral("%.%1f").arg(step.decimals));
  // Range and interval change one after the other, and Qt lays out the ticks in between:
  // a wide range with the old fine interval would create thousands of labels for nothing
  // (seconds of work). So widen the interval first, or narrow the range first.
  const bool coarser = step.interval >= value_axis_->tickInterval();
  if (coarser) value_axis_->setTickInterval(step.interval);
  value_axis_->setTickAnchor(std::floor(min / step.interval) * step.interval);
  value_axis_->setRange(min, max);
  if (!coarser) value_axis_->setTickInterval(step.interval);
}

void ChannelChartView::zoomValuesAround(double anchor, double factor) {
  const double min = value_zoom_ ? value_zoom_->first : value_axis_->min();
  const double max = value_zoom_ ? value_zoom_->second : value_axis_->max();
  if (!(max > min) || !(factor > 0.0)) return;
  const double f = std::clamp(factor, 1e-6, 1e6);
  value_zoom_ = std::make_pair(anchor - (anchor - min) * f, anchor + (max - anchor) * f);
  redraw();
}

void ChannelChartView::resetValueZoom() {
  if (!value_zoom_) return;
  value_zoom_.reset();
  redraw();
}

double ChannelChartView::valueAtY(double y_px) const {
  const QRectF plot = plotRect();
  if (plot.height() <= 0.0) return 0.5 * (value_axis_->min() + value_axis_->max());
  const double fraction = (plot.bottom() - y_px) / plot.height();
  return value_axis_->min() + fraction * (value_axis_->max() - value_axis_->min());
}

void ChannelChartView::followTimeAxis(qreal min, qreal max) {
  if (!applying_) window_->setVisible({min, max});
}

int ChannelChartView::columnsFor(double width_px) const {
  // At least one column per device pixel: with columns even a hair wider than a pixel, the
  // rounding of their x now and then skips a pixel, which shows as a white line through a
  // dense curve.
  return std::max(1, static_cast<int>(std::ceil(width_px * devicePixelRatioF() - 1e-6)));
}

void ChannelChartView::onPlotAreaChanged() {
  if (columnsFor(chart()->plotArea().width()) != columns_) redraw_timer_.start();
  emit plotRectChanged();
}

void ChannelChartView::toggleSeries(int index) {
  QLineSeries* line = series_[static_cast<std::size_t>(index)];
  line->setVisible(!line->isVisible());
  // Qt hides the marker with its series; keep it, dimmed, so the curve can come back.
  QLegendMarker* marker = chart()->legend()->markers(line).value(0);
  if (marker != nullptr) {
    marker->setVisible(true);
    QColor label = marker->labelBrush().color();
    label.setAlphaF(line->isVisible() ? 1.0 : 0.35);
    marker->setLabelBrush(label);
  }
  redraw();
}

double ChannelChartView::timeAtX(double x_px) const {
  const QRectF plot = plotRect();
  return timeAtPixel(window_->visible(), plot.left(), plot.width(), x_px);
}

void ChannelChartView::wheelEvent(QWheelEvent* event) {
  const QPoint delta = event->angleDelta();
  if (delta.y() != 0 && event->modifiers().testFlag(Qt::ShiftModifier)) {
    zoomValuesAround(valueAtY(event->position().y()), std::pow(kWheelZoomPerNotch, delta.y() / 120.0));
  } else if (delta.x() != 0 && event->modifiers().testFlag(Qt::ShiftModifier)) {
    // Some systems turn Shift+wheel into a horizontal wheel: still the value axis.
    zoomValuesAround(valueAtY(event->position().y()), std::pow(kWheelZoomPerNotch, delta.x() / 120.0));
  } else if (delta.y() != 0) {
    window_->zoomAround(timeAtX(event->position().x()),
                        std::pow(kWheelZoomPerNotch, delta.y() / 120.0));
  } else if (delta.x() != 0) {  // a horizontal wheel or trackpad swipe pans
    window_->pan(-delta.x() / 120.0 * kKeyPanFraction * window_->visible().spanS());
  }
  event->accept();
}

void ChannelChartView::mousePressEvent(QMouseEvent* event) {
  const QRectF plot = plotRect();
  if (!plot.contains(event->position())) {
    QChartView::mousePressEvent(event);  // the legend's markers
    return;
  }
  press_pos_ = event->position();
  press_range_ = window_->visible();
  const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
  if (event->button() == Qt::LeftButton && !shift) {
    drag_ = Drag::kZoom;
    rubber_band_->setGeometry(
        QRect(QPoint(static_cast<int>(press_pos_.x()), static_cast<int>(plot.top())),
              QSize(1, static_cast<int>(plot.height()))));
    rubber_band_->show();
  } else {
    drag_ = Drag::kPan;
    viewport()->setCursor(Qt::ClosedHandCursor);
  }
  event->accept();
}

void ChannelChartView::mouseMoveEvent(QMouseEvent* event) {
  const QRectF plot = plotRect();
  const double x = std::clamp(event->position().x(), plot.left(), plot.right());
  if (drag_ == Drag::kZoom) {
    const double left = std::min(x, press_pos_.x());
    rubber_band_->setGeometry(
        QRectF(left, plot.top(), std::abs(x - press_pos_.x()), plot.height()).toAlignedRect());
  } else if (drag_ == Drag::kPan && plot.width() > 0.0) {
    const double dx = event->position().x() - press_pos_.x();
    window_->setVisible(panned(press_range_, -dx / plot.width() * press_range_.spanS()));
  } else {
    QChartView::mouseMoveEvent(event);
    return;
  }
  event->accept();
}

void ChannelChartView::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::kNone) {
    QChartView::mouseReleaseEvent(event);
    return;
  }
  if (drag_ == Drag::kZoom) {
    rubber_band_->hide();
    const QRectF plot = plotRect();
    const double x = std::clamp(event->position().x(), plot.left(), plot.right());
    if (std::abs(x - press_pos_.x()) >= kMinRubberBandPx) {
      const double a = timeAtPixel(press_range_, plot.left(), plot.width(), press_pos_.x());
      const double b = timeAtPixel(press_range_, plot.left(), plot.width(), x);
      window_->setVisible({std::min(a, b), std::max(a, b)});
    }
  } else {
    viewport()->unsetCursor();
  }
  drag_ = Drag::kNone;
  event->accept();
}

void ChannelChartView::keyPressEvent(QKeyEvent* event) {
  const double span = window_->visible().spanS();
  switch (event->key()) {
    case Qt::Key_Left:
      window_->pan(-kKeyPanFraction * span);
      break;
    case Qt::Key_Right:
      window_->pan(kKeyPanFraction * span);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      window_->zoomIn();
      break;
    case Qt::Key_Minus:
      window_->zoomOut();
      break;
    default:
      QChartView::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace geste::app
