#include "ui/views/cursor_overlay.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ui/controllers/tools_controller.h"
#include "ui/models/time_window.h"
#include "ui/views/channel_chart_view.h"
#include "ui/views/cursor_style.h"

namespace geste::app {

CursorOverlay::CursorOverlay(ChannelChartView* chart, ToolsController* tools)
    : QWidget(chart->viewport()), chart_(chart), tools_(tools) {
  setObjectName(QStringLiteral("cursorOverlay"));
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_TranslucentBackground);
  setGeometry(chart->viewport()->rect());
  chart->viewport()->setMouseTracking(true);
  chart->viewport()->installEventFilter(this);
  raise();
  show();

  const auto repaint = [this] { update(); };
  CursorModel* cursors = tools_->cursors();
  connect(cursors, &CursorModel::hoverChanged, this, repaint);
  connect(cursors, &CursorModel::cursorsChanged, this, repaint);
  connect(cursors, &CursorModel::rangeChanged, this, repaint);
  connect(tools_->markers(), &MarkerModel::markersChanged, this, repaint);
  connect(tools_->timeWindow(), &TimeWindow::visibleChanged, this, repaint);
  connect(chart, &ChannelChartView::plotRectChanged, this, repaint);
}

double CursorOverlay::xOfTime(double t_s) const {
  const QRectF plot = chart_->plotRect();
  const TimeRange visible = tools_->timeWindow()->visible();
  if (!visible.isValid()) return plot.left();
  return plot.left() + (t_s - visible.begin_s) / visible.spanS() * plot.width();
}

double CursorOverlay::timeOfX(double x_px) const {
  const QRectF plot = chart_->plotRect();
  return timeAtPixel(tools_->timeWindow()->visible(), plot.left(), plot.width(), x_px);
}

CursorOverlay::Drag CursorOverlay::cursorNear(double x_px) const {
  // B first: placed later, usually on top; when both are within reach, the nearer wins.
  double best = kGrabPx;
  Drag which = Drag::kNone;
  const CursorModel* c = tools_->cursors();
  for (const auto& [t, kind] : {std::pair{c->cursorBS(), Drag::kCursorB},
                                std::pair{c->cursorAS(), Drag::kCursorA}}) {
    if (!t) continue;
    const double d = std::abs(xOfTime(*t) - x_px);
    if (d <= best) {
      best = d;
      which = kind;
    }
  }
  return which;
}

bool CursorOverlay::eventFilter(QObject* watched, QEvent* event) {
  if (chart_ == nullptr || watched != chart_->viewport()) return false;
  switch (event->type()) {
    case QEvent::Resize:
      setGeometry(chart_->viewport()->rect());
      return false;
    case QEvent::MouseButtonPress: {
      const auto* e = static_cast<QMouseEvent*>(event);
      return onPress(e->position(), e->button(), e->modifiers());
    }
    case QEvent::MouseMove:
      return onMove(static_cast<QMouseEvent*>(event)->position());
    case QEvent::MouseButtonRelease: {
      const auto* e = static_cast<QMouseEvent*>(event);
      return onRelease(e->position(), e->button(), e->modifiers());
    }
    case QEvent::Leave:
      if (drag_ == Drag::kNone) tools_->cursors()->setHover(std::nullopt);
      return false;
    default:
      return false;
  }
}

bool CursorOverlay::onPress(const QPointF& pos, Qt::MouseButton button,
                            Qt::KeyboardModifiers modifiers) {
  press_pos_.reset();
  if (button != Qt::LeftButton || !chart_->plotRect().contains(pos)) return false;
  if (modifiers.testFlag(Qt::ShiftModifier)) {
    drag_ = Drag::kRange;
    range_anchor_s_ = tools_->clampToSession(timeOfX(pos.x()));
    tools_->cursors()->setRange(std::nullopt);
    return true;
  }
  if (const Drag near = cursorNear(pos.x()); near != Drag::kNone) {
    drag_ = near;
    chart_->viewport()->setCursor(Qt::SizeHorCursor);
    return true;
  }
  press_pos_ = pos;  // the chart's own gesture (its rubber-band zoom) goes on
  return false;
}

bool CursorOverlay::onMove(const QPointF& pos) {
  const QRectF plot = chart_->plotRect();
  const double x = std::clamp(pos.x(), plot.left(), plot.right());
  const double t = tools_->clampToSession(timeOfX(x));
  switch (drag_) {
    case Drag::kCursorA:
      tools_->cursors()->setCursorA(t);
      break;
    case Drag::kCursorB:
      tools_->cursors()->setCursorB(t);
      break;
    case Drag::kRange:
      tools_->cursors()->setRange(TimeRange{range_anchor_s_, t});
      break;
    case Drag::kNone:
      if (plot.contains(pos)) {
        tools_->cursors()->setHover(t);
        if (!press_pos_) {
          const bool grab = cursorNear(pos.x()) != Drag::kNone;
          if (grab) {
            chart_->viewport()->setCursor(Qt::SizeHorCursor);
          } else {
            chart_->viewport()->unsetCursor();
          }
        }
      } else {
        tools_->cursors()->setHover(std::nullopt);
      }
      return false;  // the chart's rubber band or pan follows the pointer too
  }
  tools_->cursors()->setHover(t);
  return true;
}

bool CursorOverlay::onRelease(const QPointF& pos, Qt::MouseButton button,
                              Qt::KeyboardModifiers modifiers) {
  if (button != Qt::LeftButton) return false;
  if (drag_ != Drag::kNone) {
    drag_ = Drag::kNone;
    chart_->viewport()->unsetCursor();
    return true;
  }
  if (press_pos_ && std::abs(pos.x() - press_pos_->x()) < kClickPx &&
      chart_->plotRect().contains(pos)) {
    const double t = timeOfX(pos.x());
    if (modifiers.testFlag(Qt::ControlModifier)) {
      tools_->placeCursorB(t);
    } else {
      tools_->placeCursorA(t);
    }
  }
  press_pos_.reset();
  return false;  // the chart ends its own gesture (a too-short rubber band does nothing)
}

void CursorOverlay::paintEvent(QPaintEvent*) {
  value_box_ = QRectF();
  if (chart_ == nullptr) return;
  const QRectF plot = chart_->plotRect();
  if (plot.width() <= 1.0) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setClipRect(plot.adjusted(-1, -1, 1, 1));
  const CursorModel* c = tools_->cursors();

  if (const auto range = c->range()) {
    const double x0 = std::clamp(xOfTime(range->begin_s), plot.left(), plot.right());
    const double x1 = std::clamp(xOfTime(range->end_s), plot.left(), plot.right());
    if (x1 > x0) painter.fillRect(QRectF(x0, plot.top(), x1 - x0, plot.height()), kRangeFill);
  }

  QFont small = font();
  small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1.0));
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  for (const Marker& m : tools_->markers()->markers()) {
    const double x = xOfTime(m.time_s);
    if (x < plot.left() || x > plot.right()) continue;
    QPen pen(kMarkerColour, 1.0, Qt::DashLine);
    painter.setPen(pen);
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    const QString name = metrics.elidedText(m.name, Qt::ElideRight, 140.0);
    const QRectF text(x + 3.0, plot.top() + 1.0, metrics.horizontalAdvance(name) + 4.0,
                      metrics.height());
    painter.fillRect(text, QColor(255, 255, 255, 200));
    painter.drawText(text, Qt::AlignCenter, name);
  }

  const auto drawCursor = [&](std::optional<double> t, const QColor& colour, const QString& tag) {
    if (!t) return;
    const double x = xOfTime(*t);
    if (x < plot.left() - 0.5 || x > plot.right() + 0.5) return;
    painter.setPen(QPen(colour, 1.5));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    const QRectF box(x - 7.0, plot.bottom() - metrics.height() - 2.0, 14.0, metrics.height());
    painter.fillRect(box, colour);
    painter.setPen(Qt::white);
    painter.drawText(box, Qt::AlignCenter, tag);
  };
  drawCursor(c->cursorAS(), kCursorAColour, tr("A"));
  drawCursor(c->cursorBS(), kCursorBColour, tr("B"));

  if (const auto hover = c->hoverS()) {
    const double x = xOfTime(*hover);
    if (x >= plot.left() && x <= plot.right()) {
      painter.setPen(QPen(kCrosshairColour, 1.0, Qt::DotLine));
      painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
      painter.setClipping(false);
      paintValueBox(painter, plot, x);
    }
  }
}

void CursorOverlay::paintValueBox(QPainter& painter, const QRectF& plot, double x_px) {
  const auto hover = tools_->cursors()->hoverS();
  const std::vector<ToolsController::CurveValue> values = tools_->valuesAt(*hover, chart_);
  if (values.empty()) return;
  const QFontMetricsF metrics(painter.font());
  QStringList lines;
  lines << tr("t = %1 s").arg(formatTimeS(values.front().sample_time_s));
  for (const ToolsController::CurveValue& v : values) {
    lines << (v.curve.unit.isEmpty()
                  ? tr("%1 = %2").arg(v.curve.label, formatReading(v.value))
                  : tr("%1 = %2 %3").arg(v.curve.label, formatReading(v.value), v.curve.unit));
  }
  double width = 0.0;
  for (const QString& line : lines) width = std::max(width, metrics.horizontalAdvance(line));
  const double pad = 4.0;
  const double line_h = metrics.height();
  QRectF box(0.0, plot.top() + 4.0, width + 2.0 * pad, line_h * lines.size() + 2.0 * pad);
  // Right of the line, or left of it near the right edge, never over it.
  box.moveLeft(x_px + 8.0 + box.width() <= plot.right() ? x_px + 8.0 : x_px - 8.0 - box.width());
  value_box_ = box;
  painter.setPen(QPen(kCrosshairColour, 1.0));
  painter.setBrush(QColor(255, 255, 255, 225));
  painter.drawRect(box);
  for (int i = 0; i < lines.size(); ++i) {
    const QColor colour =
        i == 0 ? QColor(Qt::black) : values[static_cast<std::size_t>(i - 1)].curve.colour;
    painter.setPen(colour);
    painter.drawText(QPointF(box.left() + pad, box.top() + pad + metrics.ascent() + i * line_h),
                     lines[i]);
  }
}

}  // namespace geste::app
