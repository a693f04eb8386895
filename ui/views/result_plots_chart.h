#pragma once
// One chart of a processing result: a ChannelChartView over the result's curves (same
// decimation, zoom, pan, legend and time axis as the channel charts) plus what a result needs
// on top (docs/workbench.md, "The main window"):
// - a dashed reference line (g under |G|, the reference |H| under |H|);
// - shaded spans: still periods, and the samples flagged moving, disturbed, unconstrained or
//   without an attitude, painted over the plot area in the chart's foreground, each kind in
//   its own colour or hatch, with a legend entry per kind shown;
// - Eq. 9 uncertainty bands around the calibrated components, on demand.
// Everything is decimated from the result's pyramids, like the curves.

#include <QAreaSeries>
#include <QLineSeries>
#include <memory>
#include <vector>

#include "ui/plot/result_groups.h"
#include "ui/views/channel_chart_view.h"

namespace geste::app {

class ResultChartView : public ChannelChartView {
  Q_OBJECT

 public:
  // `spec` is one of data's charts (ResultPlotData::chartsInCurrentLanguage()).
  ResultChartView(std::shared_ptr<const ResultPlotData> data, ResultChart spec,
                  TimeWindow* window, QWidget* parent = nullptr);

  const ResultChart& spec() const { return spec_; }
  const std::shared_ptr<const ResultPlotData>& data() const { return data_; }
  QLineSeries* referenceSeries() const { return reference_; }
  const std::vector<QAreaSeries*>& bandSeries() const { return bands_; }
  bool bandsVisible() const { return bands_visible_; }
  void setBandsVisible(bool visible);

  // The spans this chart shades, by kind (only kinds it shows and the result has).
  const std::vector<const SpanSet*>& shadedSpans() const { return shaded_; }
  // The pixel rectangles shaded now for `kind`, in viewport coordinates (what is painted).
  std::vector<QRectF> shadedRects(SpanKind kind) const;

  static QBrush spanBrush(SpanKind kind);
  static QString spanLabel(SpanKind kind);

 protected:
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  void redrawBands();
  std::vector<QRectF> spanRects(const SpanSet& set, const QRectF& plot) const;

  std::shared_ptr<const ResultPlotData> data_;
  ResultChart spec_;
  TimeWindow* time_window_;
  QLineSeries* reference_ = nullptr;
  std::vector<QAreaSeries*> bands_;
  std::vector<QList<QPointF>> band_buffers_;  // lower, upper per band
  std::vector<const SpanSet*> shaded_;
  bool bands_visible_ = false;
};

}  // namespace geste::app
