#pragma once
// Signed runs of a velocity curve, shared by the protocols that cut a motion into phases:
// a run is a maximal stretch of samples of one sign (0 breaks a run: the zero-velocity
// updates set the still periods to exactly 0), its ends the zero crossings interpolated
// between samples. Runs whose peak speed or travel is below the thresholds are noise (the
// velocity wobbling about 0 near a turnaround) and are dropped; two significant runs of the
// same sign with only noise between them are one phase.

#include <cstddef>
#include <span>
#include <vector>

#include "core/model/session.h"

namespace geste::protocols {

struct PhaseRun {
  int sign = 0;               // +1 or −1
  std::size_t first = 0;      // first sample of the run
  std::size_t last = 0;       // last sample of the run (inclusive)
  double start_s = 0.0;       // interpolated zero crossing before `first` [s]
  double end_s = 0.0;         // interpolated zero crossing after `last` [s]
  double peak_abs = 0.0;      // largest |v| in the run
  std::size_t peak_sample = 0;
  double travel_abs = 0.0;    // |∫ v dt| over the run (trapezoid)
};

struct PhaseRunOptions {
  double min_peak_abs = 0.15;    // [unit of v]
  double min_travel_abs = 0.10;  // [unit of v · s]
};

std::vector<PhaseRun> significantRuns(std::span<const double> v, const TimeBase& time,
                                      const PhaseRunOptions& options);

}  // namespace geste::protocols
