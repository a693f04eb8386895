#pragma once
// ToolsController: navigation and reading values. It owns the cursors
// (crosshair, A, B, range) and the event markers, knows the visible curves through a
// CurveProvider, and answers what the right panel and the charts' overlays show: each
// curve's value at A, at B and their difference, the values under the crosshair, the range
// statistics (RangeStatsIndex, full resolution), and the attitude at the focus time.
//
// It computes nothing of the science: values are samples read from the session or the
// pipeline's result, statistics are of those samples, the attitude is the result's.

#include <QObject>
#include <QPointer>
#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ui/models/attitude_source.h"
#include "ui/models/curve_readout.h"
#include "ui/models/cursors.h"
#include "ui/models/markers.h"
#include "ui/models/range_stats.h"

namespace geste::app {

class TimeWindow;

class ToolsController : public QObject {
  Q_OBJECT

 public:
  explicit ToolsController(TimeWindow* window, QObject* parent = nullptr);

  CursorModel* cursors() const { return cursors_; }
  MarkerModel* markers() const { return markers_; }
  TimeWindow* timeWindow() const { return window_; }

  // Where the visible curves come from (MainWindow: every chart of the plots). More than one
  // may be added; their curves are listed in the order they were added. A provider lives as
  // long as its `owner`: a window rebuilt in another language drops the old one.
  void addCurveProvider(const QObject* owner, CurveProvider provider);
  std::vector<CurveRef> curves() const;
  // A curve was shown or hidden, charts were replaced: the panel refreshes.
  void notifyCurvesChanged() { emit curvesChanged(); }

  struct CursorReadout {
    CurveRef curve;
    std::optional<double> at_a;  // the sample nearest to A (nullopt: no A, or outside)
    std::optional<double> at_b;
    std::optional<double> delta() const {
      if (!at_a || !at_b) return std::nullopt;
      return *at_b - *at_a;
    }
  };
  std::vector<CursorReadout> cursorReadouts() const;

  struct CurveValue {
    CurveRef curve;
    double value = 0.0;
    double sample_time_s = 0.0;  // the time of the sample read (nearest to the time asked)
  };
  // Every visible curve's value at `t_s` (only those drawn on `chart` when it is not null).
  std::vector<CurveValue> valuesAt(double t_s, const QObject* chart = nullptr) const;

  struct RangeRow {
    CurveRef curve;
    RangeStats stats;
  };
  // The statistics of every visible curve over the selected range (empty without a range).
  std::vector<RangeRow> rangeStats() const;

  // The attitude shown by the 3-D view (set by whoever has a processing result; an empty
  // function = unprocessed).
  void setAttitudeSource(AttitudeAt source);
  bool hasAttitudeSource() const { return static_cast<bool>(attitude_); }
  std::optional<Attitude> attitudeAt(double t_s) const;

  // Commands (menus, keys, panel buttons). Without a time: at the crosshair if the pointer is
  // over a chart, else in the middle of the visible range. Times are clamped to the session.
  void placeCursorA(std::optional<double> t_s = std::nullopt);
  void placeCursorB(std::optional<double> t_s = std::nullopt);
  int addMarker(std::optional<double> t_s = std::nullopt, const QString& name = QString());
  // Centres the visible range on the marker (zoom kept) and puts cursor A on it.
  void goToMarker(int id);
  void goToNextMarker();
  void goToPreviousMarker();
  bool selectRangeBetweenCursors() { return cursors_->setRangeFromCursors(); }
  void clearCursors() { cursors_->clear(); }
  // A new session: cursors, range and markers belong to the old one.
  void resetForNewSession();

  // The command time when none is given (see above), and a time clamped into the session.
  double defaultTimeS() const;
  double clampToSession(double t_s) const;

 signals:
  void curvesChanged();
  void attitudeSourceChanged();

 private:
  const RangeStatsIndex& indexFor(const CurveRef& curve) const;

  TimeWindow* window_;
  CursorModel* cursors_;
  MarkerModel* markers_;
  struct OwnedProvider {
    QPointer<const QObject> owner;
    CurveProvider provide;
  };
  std::vector<OwnedProvider> providers_;
  AttitudeAt attitude_;

  // Built on first use per curve (O(n), ~1 ms per 100 k samples), dropped with its owner.
  struct CachedIndex {
    std::weak_ptr<const void> owner;
    std::shared_ptr<RangeStatsIndex> index;
  };
  mutable std::map<std::pair<const double*, std::size_t>, CachedIndex> indexes_;
};

}  // namespace geste::app
