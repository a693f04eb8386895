#pragma once
// A curve as the reading tools see it: what a chart draws (label, unit, colour) and the
// full-resolution samples behind it (time base + values), kept alive by `owner`. The cursors'
// readouts, the crosshair's values and the range statistics all read these, never the
// decimated points of a chart.

#include <QColor>
#include <QString>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "ui/plot/time_range.h"
#include "core/model/session.h"

class QObject;

namespace geste::app {

struct CurveRef {
  QString label;  // the legend's text: "ax", "roll", "|G|"
  QString group;  // the title of the chart that draws it: "Calibrated acceleration (sensor frame)"
  QString unit;   // "V", "deg", "m/s²"; empty when unknown
  QColor colour;
  const QObject* chart = nullptr;  // the chart that draws it (null: drawn nowhere)
  const TimeBase* time = nullptr;  // never null in a valid ref
  std::span<const double> values;  // one per sample of *time
  std::shared_ptr<const void> owner;  // keeps *time and values alive
  bool wrapped_deg = false;  // an angle in (−180°, 180°]: its range statistics are circular

  bool isValid() const { return time != nullptr && values.size() == time->size(); }
};

// The visible curves of the window, top chart first, each chart's curves in legend order.
using CurveProvider = std::function<std::vector<CurveRef>()>;

// The sample nearest to `t_s` (the earlier one on a tie); nullopt for an empty time base or a
// time outside [first sample, last sample]. Nearest, not interpolated: a readout shows a
// value that was measured.
std::optional<std::size_t> nearestSample(const TimeBase& time, double t_s);

// The samples whose times lie in [range.begin_s, range.end_s]: [first, last).
std::pair<std::size_t, std::size_t> samplesIn(const TimeBase& time, TimeRange range);

// "V" from "Voltage (V)", "m/s²" from "Acceleration (m/s²)": the unit a value-axis title
// ends with in parentheses ("" when none).
QString unitOfAxisTitle(const QString& title);

// How the reading tools write numbers, in the user's locale (files use docs/cli.md's
// contracts, never this): a value with `digits` significant digits, trailing zeros kept so a
// column's points line up ("-88.00" at 4 digits, "2.50123", "-0.000412"; exponent form below
// 1e-4 and from 10^digits), a time in seconds with millisecond digits ("12.345").
QString formatReading(double value, int digits = 6);
QString formatTimeS(double t_s);

}  // namespace geste::app
