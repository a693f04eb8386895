#pragma once
// One scrolling chart of the live panel: the curves of a LiveTrace over the last `span_s`
// seconds of the stream, redrawn on each of the controller's frames. Each curve is decimated
// to its minimum and maximum per pixel column (at most two points a column, in time order),
// so a 10 kHz stream costs the same to draw as a 200 Hz one; the value axis fits what is
// shown. Imitates ChannelChartView (QtCharts, the axis colours, units in the axis title) but
// follows the stream's end rather than the analysis' shared TimeWindow, which a live view
// must not move.

#include <QChartView>
#include <QList>
#include <QPointF>
#include <QString>
#include <deque>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace geste::app {

struct LiveTrace;

// The points of one curve over [t0, t1] in `columns` pixel columns: every sample when there
// are at most two a column, else each column's min and max in the order they occur.
void decimateLive(const std::deque<double>& time_s, const std::deque<double>& values, double t0,
                  double t1, int columns, QList<QPointF>* out);

class LiveChart : public QChartView {
  Q_OBJECT

 public:
  // `curves`: indices into the trace's curves shown here (all when empty). `wrapped`: the
  // curves that are angles in (−180°, 180°] (roll, yaw), cut where they cross ±180°
  // (angle_wrap.h) instead of drawn across the chart.
  LiveChart(const QString& title, std::vector<int> curves = {}, std::vector<int> wrapped = {},
            QWidget* parent = nullptr);

  // Draws `trace` up to `end_s`, the stream's newest time [s].
  void show(const LiveTrace& trace, double end_s);
  void setSpan(double span_s) { span_s_ = span_s; }
  void setTimeTitleVisible(bool visible);
  double span() const { return span_s_; }
  const std::vector<QLineSeries*>& series() const { return series_; }
  QValueAxis* timeAxis() const { return time_axis_; }
  QValueAxis* valueAxis() const { return value_axis_; }

 private:
  void makeSeries(const LiveTrace& trace);

  QString title_;
  std::vector<int> wanted_;
  std::vector<int> shown_;  // trace curve of each series
  QStringList names_;       // the trace's names the series were made for
  std::vector<int> wrapped_;
  std::vector<QLineSeries*> series_;
  std::vector<QList<QPointF>> buffers_;
  // Per series, the further runs of a wrapped angle (same pen, no legend entry), reused.
  std::vector<std::vector<QLineSeries*>> runs_;
  QValueAxis* time_axis_;
  QValueAxis* value_axis_;
  double span_s_ = 10.0;
};

}  // namespace geste::app
