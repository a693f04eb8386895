#pragma once
// Where the user is reading values: the crosshair (the time under the pointer, while it is
// over a chart), the two cursors A and B, and the selected range. Times only [s]; what the
// curves read there is computed by ToolsController, and drawn by CursorOverlay.
//
// Every setter emits its signal only when something really changed, so views can connect
// straight to repaints without loops.

#include <QObject>
#include <optional>

#include "ui/plot/time_range.h"

namespace geste::app {

class CursorModel : public QObject {
  Q_OBJECT

 public:
  explicit CursorModel(QObject* parent = nullptr);

  std::optional<double> hoverS() const { return hover_s_; }
  std::optional<double> cursorAS() const { return a_s_; }
  std::optional<double> cursorBS() const { return b_s_; }
  // B − A [s], when both are placed.
  std::optional<double> deltaS() const;
  // The selected range (begin < end), if any.
  std::optional<TimeRange> range() const { return range_; }
  // The time the 3-D view follows: the crosshair while over a chart, else cursor A.
  std::optional<double> focusS() const { return hover_s_ ? hover_s_ : a_s_; }

  void setHover(std::optional<double> t_s);
  void setCursorA(std::optional<double> t_s);
  void setCursorB(std::optional<double> t_s);
  // An empty or reversed range is put in order; a zero-length one clears the range.
  void setRange(std::optional<TimeRange> range);
  // The range between the cursors; false (and no change) unless both are placed apart.
  bool setRangeFromCursors();
  // Cursors and range gone (the crosshair stays with the pointer).
  void clear();

 signals:
  void hoverChanged(std::optional<double> t_s);
  void cursorsChanged();
  void rangeChanged(std::optional<geste::app::TimeRange> range);
  void focusChanged(std::optional<double> t_s);

 private:
  void emitFocusIfChanged(std::optional<double> before);

  std::optional<double> hover_s_;
  std::optional<double> a_s_;
  std::optional<double> b_s_;
  std::optional<TimeRange> range_;
};

}  // namespace geste::app
