#include "ui/views/overview_strip.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/controllers/tools_controller.h"
#include "ui/plot/time_range.h"
#include "ui/models/time_window.h"
#include "ui/plot/decimation.h"
#include "ui/views/cursor_style.h"

namespace geste::app {

namespace {
constexpr int kMarginPx = 3;
}  // namespace

OverviewStrip::OverviewStrip(TimeWindow* window, ToolsController* tools, QWidget* parent)
    : QWidget(parent), window_(window), tools_(tools) {
  setObjectName(QStringLiteral("overviewStrip"));
  setMinimumHeight(minimumSizeHint().height());
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setFixedHeight(sizeHint().height());
  setToolTip(tr("The whole session: drag to move the view, wheel to zoom"));
  const auto repaint = [this] { update(); };
  connect(window_, &TimeWindow::visibleChanged, this, repaint);
  if (tools_ != nullptr) {
    connect(tools_->cursors(), &CursorModel::cursorsChanged, this, repaint);
    connect(tools_->markers(), &MarkerModel::markersChanged, this, repaint);
  }
}

void OverviewStrip::setSession(std::shared_ptr<const LoadedSession> session) {
  session_ = std::move(session);
  group_ = ChannelGroup();
  if (session_) {
    std::vector<ChannelGroup> groups = groupChannels(*session_->session);
    if (!groups.empty()) group_ = std::move(groups.front());
  }
  rebuild();
}

QRectF OverviewStrip::area() const {
  return QRectF(rect()).adjusted(kMarginPx, kMarginPx, -kMarginPx, -kMarginPx);
}

void OverviewStrip::resizeEvent(QResizeEvent*) { rebuild(); }

void OverviewStrip::rebuild() {
  curves_.clear();
  lo_ = std::numeric_limits<double>::infinity();
  hi_ = -lo_;
  if (session_) {
    const int columns = std::max(1, static_cast<int>(area().width()));
    for (const PlotChannel& channel : group_.channels) {
      QList<QPointF> points;
      decimate(session_->pyramids[channel.index], session_->session->time, window_->full(),
               columns, &points);
      for (const QPointF& p : points) {
        lo_ = std::min(lo_, p.y());
        hi_ = std::max(hi_, p.y());
      }
      curves_.push_back(std::move(points));
    }
  }
  if (!(lo_ < hi_)) {
    lo_ -= 0.5;
    hi_ += 0.5;
  }
  update();
}

double OverviewStrip::xOfTime(double t_s) const {
  const TimeRange full = window_->full();
  const QRectF a = area();
  return a.left() + (t_s - full.begin_s) / full.spanS() * a.width();
}

double OverviewStrip::timeOfX(double x_px) const {
  const QRectF a = area();
  return timeAtPixel(window_->full(), a.left(), a.width(), x_px);
}

QRectF OverviewStrip::visibleFrame() const {
  if (!session_) return {};
  const TimeRange v = window_->visible();
  const QRectF a = area();
  const double x0 = xOfTime(v.begin_s);
  const double x1 = std::max(xOfTime(v.end_s), x0 + 2.0);  // never thinner than 2 px
  return QRectF(x0, a.top(), x1 - x0, a.height());
}

void OverviewStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base));
  if (!session_) return;
  const QRectF a = area();
  painter.setRenderHint(QPainter::Antialiasing, false);
  for (std::size_t k = 0; k < curves_.size(); ++k) {
    QPolygonF line;
    line.reserve(curves_[k].size());
    for (const QPointF& p : curves_[k]) {
      line << QPointF(xOfTime(p.x()), a.bottom() - (p.y() - lo_) / (hi_ - lo_) * a.height());
    }
    painter.setPen(QPen(group_.channels[k].colour, 1.0));
    painter.drawPolyline(line);
  }
  // Dim what is not shown, frame what is.
  const QRectF frame = visibleFrame();
  const QColor dim(128, 128, 128, 90);
  painter.fillRect(QRectF(a.left(), a.top(), frame.left() - a.left(), a.height()), dim);
  painter.fillRect(QRectF(frame.right(), a.top(), a.right() - frame.right(), a.height()), dim);
  painter.setPen(QPen(palette().color(QPalette::Highlight), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(frame);
  if (tools_ == nullptr) return;
  for (const Marker& m : tools_->markers()->markers()) {
    painter.setPen(QPen(kMarkerColour, 1.0, Qt::DashLine));
    painter.drawLine(QPointF(xOfTime(m.time_s), a.top()), QPointF(xOfTime(m.time_s), a.bottom()));
  }
  const CursorModel* c = tools_->cursors();
  for (const auto& [t, colour] : {std::pair{c->cursorAS(), kCursorAColour},
                                  std::pair{c->cursorBS(), kCursorBColour}}) {
    if (!t) continue;
    painter.setPen(QPen(colour, 1.5));
    painter.drawLine(QPointF(xOfTime(*t), a.top()), QPointF(xOfTime(*t), a.bottom()));
  }
}

void OverviewStrip::mousePressEvent(QMouseEvent* event) {
  if (!session_ || event->button() != Qt::LeftButton) return;
  const double t = timeOfX(event->position().x());
  TimeRange v = window_->visible();
  if (!visibleFrame().contains(event->position())) {
    // Centre the view on the press, then drag from there.
    window_->setVisible(panned(v, t - v.centreS()));
    v = window_->visible();
  }
  grab_offset_s_ = t - v.begin_s;
  dragging_ = true;
  setCursor(Qt::ClosedHandCursor);
  event->accept();
}

void OverviewStrip::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return;
  const TimeRange v = window_->visible();
  const double begin = timeOfX(event->position().x()) - grab_offset_s_;
  window_->setVisible({begin, begin + v.spanS()});
  event->accept();
}

void OverviewStrip::mouseReleaseEvent(QMouseEvent* event) {
  dragging_ = false;
  unsetCursor();
  event->accept();
}

void OverviewStrip::wheelEvent(QWheelEvent* event) {
  if (!session_) return;
  const int dy = event->angleDelta().y();
  if (dy != 0) {
    window_->zoomAround(timeOfX(event->position().x()), std::pow(kWheelZoomPerNotch, dy / 120.0));
  }
  event->accept();
}

}  // namespace geste::app
