#pragma once
// The one time axis every chart shares: the session's whole extent and the visible range.
// Charts never move their axes on their own; they ask the window, which clamps the request
// and tells every chart, so zooming or panning one zooms or pans all.

#include <QObject>

#include "ui/plot/time_range.h"

namespace geste::app {

class TimeWindow : public QObject {
  Q_OBJECT

 public:
  explicit TimeWindow(QObject* parent = nullptr);

  TimeRange full() const { return full_; }
  TimeRange visible() const { return visible_; }
  double minimumSpanS() const { return min_span_s_; }

  // A new session: its extent, the narrowest range worth showing (a few samples), and the
  // whole session visible.
  void setFull(TimeRange full, double min_span_s);

  // Clamped into full(); emits visibleChanged only when the range really changes.
  void setVisible(TimeRange range);
  void zoomAround(double anchor_s, double factor);
  void pan(double delta_s);
  void zoomIn();  // around the centre, for the menu and keyboard
  void zoomOut();
  void reset();  // the whole session

 signals:
  void visibleChanged(geste::app::TimeRange visible);

 private:
  TimeRange full_;
  TimeRange visible_;
  double min_span_s_ = 1e-3;
};

}  // namespace geste::app

Q_DECLARE_METATYPE(geste::app::TimeRange)
