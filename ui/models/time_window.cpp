#include "ui/models/time_window.h"

namespace geste::app {

namespace {
constexpr double kStepZoomFactor = 0.5;  // one menu/key zoom step halves the span
}

TimeWindow::TimeWindow(QObject* parent) : QObject(parent) {}

void TimeWindow::setFull(TimeRange full, double min_span_s) {
  full_ = full.isValid() ? full : TimeRange{full.begin_s - 0.5, full.begin_s + 0.5};
  min_span_s_ = min_span_s > 0.0 ? min_span_s : 1e-3;
  visible_ = full_;
  emit visibleChanged(visible_);
}

void TimeWindow::setVisible(TimeRange range) {
  const TimeRange clamped = clampedTo(range, full_, min_span_s_);
  if (clamped == visible_) return;
  visible_ = clamped;
  emit visibleChanged(visible_);
}

void TimeWindow::zoomAround(double anchor_s, double factor) {
  setVisible(zoomedAround(visible_, anchor_s, factor));
}

void TimeWindow::pan(double delta_s) { setVisible(panned(visible_, delta_s)); }

void TimeWindow::zoomIn() { zoomAround(visible_.centreS(), kStepZoomFactor); }

void TimeWindow::zoomOut() { zoomAround(visible_.centreS(), 1.0 / kStepZoomFactor); }

void TimeWindow::reset() { setVisible(full_); }

}  // namespace geste::app
