#pragma once
// Static mode over a whole recording: per sample, the attitude (Euler angles and quaternion),
// its confidence, and why it is missing when it is. Built for the CLI's budget (≥ 1.2 M samples
// per second in total): the solver is set up once, nothing is allocated per sample, and the
// caller may write into its own buffers chunk by chunk (computeStaticAttitudeInto) to keep the
// memory of an hour-long 1 kHz session flat.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/attitude/confidence.h"
#include "core/attitude/references.h"
#include "core/attitude/rotation.h"
#include "core/attitude/static_attitude.h"
#include "core/common/progress.h"
#include "core/common/result.h"

namespace geste::attitude {

struct StaticBatchOptions {
  StaticMethod method = StaticMethod::kTriad;  // docs/cli.md: the CLI's default is triad
  ObservationNoise noise;                      // Wahba weights (ignored by triad and raw)
  ConfidenceOptions confidence;                // moving / disturbed thresholds
  bool isValid(std::string* why) const;
};

// Where the batch writes. Each non-empty span must hold exactly one element per input sample;
// an empty span is not computed (so a caller that only wants angles pays only for angles).
// Samples whose status is not kOk get NaN angles and a NaN quaternion.
struct StaticBatchOutputs {
  std::span<EulerZyxDeg> euler;
  std::span<Quat> sensor_to_earth;
  std::span<SampleQuality> quality;
  std::span<PairStatus> status;
};

struct StaticBatchSummary {
  std::size_t samples = 0;
  std::size_t unusable = 0;   // status != kOk: no attitude (counted when angles, quaternion
                              // or status are computed)
  std::size_t moving = 0;     // quality.moving (counted only when quality is computed)
  std::size_t disturbed = 0;  // quality.disturbed (idem)
};

// acc [m/s²] and field [field unit] in the sensor frame, same length. Errors: lengths differ,
// an output span has the wrong size, invalid options or references, cancelled by progress.
Result<StaticBatchSummary> computeStaticAttitudeInto(std::span<const Vec3> acc_sensor_mps2,
                                                     std::span<const Vec3> field_sensor_unit,
                                                     const AttitudeReferences& references,
                                                     const StaticBatchOptions& options,
                                                     const StaticBatchOutputs& outputs,
                                                     const ProgressCallback& progress = {});

struct StaticAttitudeSeries {
  std::vector<EulerZyxDeg> euler;
  std::vector<Quat> sensor_to_earth;
  std::vector<SampleQuality> quality;
  std::vector<PairStatus> status;
  StaticBatchSummary summary;
};

// Everything, in freshly allocated vectors.
Result<StaticAttitudeSeries> computeStaticAttitude(std::span<const Vec3> acc_sensor_mps2,
                                                   std::span<const Vec3> field_sensor_unit,
                                                   const AttitudeReferences& references,
                                                   const StaticBatchOptions& options = {},
                                                   const ProgressCallback& progress = {});

}  // namespace geste::attitude
