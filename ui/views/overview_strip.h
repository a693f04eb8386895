#pragma once
// The overview strip under the plots (docs/workbench.md: "as audio editors do"): the whole
// session drawn small — the first chart's curves, each column's min and max from the pyramids — with the
// visible range framed and the rest dimmed, cursors A/B and the markers as ticks. Dragging in
// it moves the visible range (a press outside the frame first centres the frame there); the
// wheel zooms around the pointer. So a one-hour session is one drag away.

#include <QList>
#include <QPointF>
#include <QWidget>
#include <memory>
#include <vector>

#include "ui/models/loaded_session.h"
#include "ui/plot/channel_groups.h"
#include "ui/plot/time_range.h"

namespace geste::app {

class TimeWindow;
class ToolsController;

class OverviewStrip : public QWidget {
  Q_OBJECT

 public:
  // `tools` (may be null) gives the cursors and markers drawn as ticks.
  OverviewStrip(TimeWindow* window, ToolsController* tools, QWidget* parent = nullptr);

  void setSession(std::shared_ptr<const LoadedSession> session);
  // The frame of the visible range, in widget pixels (empty without a session).
  QRectF visibleFrame() const;
  double xOfTime(double t_s) const;
  double timeOfX(double x_px) const;

  QSize sizeHint() const override { return {600, 56}; }
  QSize minimumSizeHint() const override { return {100, 40}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QRectF area() const;  // where the curves are drawn
  void rebuild();       // re-decimates for the current width

  TimeWindow* window_;
  ToolsController* tools_;
  std::shared_ptr<const LoadedSession> session_;
  ChannelGroup group_;
  std::vector<QList<QPointF>> curves_;  // per channel of group_, over the whole session
  double lo_ = 0.0;
  double hi_ = 1.0;
  bool dragging_ = false;
  double grab_offset_s_ = 0.0;  // pointer time − visible begin, while dragging
};

}  // namespace geste::app
