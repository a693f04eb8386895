#pragma once
// What a chart draws from: one time base and one min/max pyramid per curve, whose values()
// are the full-resolution samples (the cursors' readouts and range statistics read them). A
// loaded session is one (its channels), a processing result's plot data another (its curves
// and bounds); a chart holds it by shared_ptr, which keeps the samples alive.

#include <cstddef>

#include "core/model/session.h"
#include "ui/plot/min_max_pyramid.h"

namespace geste::app {

class PlotCurves {
 public:
  virtual ~PlotCurves() = default;

  virtual const TimeBase& time() const = 0;
  virtual std::size_t curveCount() const = 0;
  // Curve `index` < curveCount().
  virtual const MinMaxPyramid& pyramid(std::size_t index) const = 0;
};

}  // namespace geste::app
