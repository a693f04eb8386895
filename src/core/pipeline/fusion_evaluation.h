#pragma once
// A fusion run scored against an orientation reference the way the BROAD benchmark scores
// (docs/fusion.md, "Evaluation"): the run's quaternions (sensor → NWU) turned into the
// benchmark's ENU by nwuToEnu and nothing else, then fusion::scoreOrientation over the marked
// samples that have a reference. `geste evaluate` and the workbench's error table both call
// this, so they give the same numbers for the same run.

#include <array>
#include <cstdint>
#include <span>

#include "core/common/result.h"
#include "core/fusion/evaluation.h"
#include "core/pipeline/processing_result.h"

namespace geste::pipeline {

// Errors (kProcessing): the run has no quaternions, or not one per reference sample; no
// scored sample with a reference (scoreOrientation's).
Result<fusion::OrientationErrors> scoreAgainstReference(
    const ProcessingResult& result, std::span<const std::array<double, 4>> reference_enu,
    std::span<const std::uint8_t> scored);

}  // namespace geste::pipeline
