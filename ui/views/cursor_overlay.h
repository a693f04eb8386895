#pragma once
// What the reading tools draw over one chart, and the mouse gestures that drive them: the
// crosshair (a dotted line under the pointer and a box with the values of
// this chart's curves there), cursors A and B (solid lines, draggable), the selected range
// (shaded), and the event markers (dashed lines with their names).
//
// A transparent child of the chart's viewport rather than code in ChannelChartView: the
// result charts (a subclass) already paint their shading in drawForeground, and
// one overlay class serves both kinds without touching either. The overlay never takes the
// mouse itself (WA_TransparentForMouseEvents); an event filter on the viewport sees every
// event first and takes only its own gestures, so the chart's zoom and pan keep working:
// - a click (no drag) places cursor A, Ctrl+click places cursor B;
// - a press within kGrabPx of cursor A or B drags it;
// - Shift+drag selects a range (right or middle drag pans);
// - moving the pointer moves the crosshair; leaving the chart hides it.

#include <QPointer>
#include <QWidget>
#include <optional>

namespace geste::app {

class ChannelChartView;
class ToolsController;

class CursorOverlay : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kGrabPx = 5.0;  // how near a cursor line a press grabs it
  static constexpr double kClickPx = 4.0;  // a shorter move between press and release is a click

  CursorOverlay(ChannelChartView* chart, ToolsController* tools);

  ChannelChartView* chart() const { return chart_; }
  // The x (viewport pixels) of time t on this chart, and back (linear over the plot area).
  double xOfTime(double t_s) const;
  double timeOfX(double x_px) const;
  // The crosshair's value box in viewport pixels (empty when it is not shown), for tests.
  QRectF valueBoxRect() const { return value_box_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

 private:
  enum class Drag { kNone, kCursorA, kCursorB, kRange };

  bool onPress(const QPointF& pos, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
  bool onMove(const QPointF& pos);
  bool onRelease(const QPointF& pos, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
  // Which cursor line, if any, is within kGrabPx of x.
  Drag cursorNear(double x_px) const;
  void paintValueBox(class QPainter& painter, const QRectF& plot, double x_px);

  QPointer<ChannelChartView> chart_;
  ToolsController* tools_;
  Drag drag_ = Drag::kNone;
  std::optional<QPointF> press_pos_;  // a left press the chart handles (a click, or its zoom)
  double range_anchor_s_ = 0.0;
  QRectF value_box_;
};

}  // namespace geste::app
