#include "core/attitude/static_batch.h"

#include <algorithm>
#include <limits>

namespace geste::attitude {

namespace {
// Progress is reported (and cancellation honoured) once per block: often enough for a
// progress bar (≈ 20 times a second at the target speed), rare enough to cost nothing.
constexpr std::size_t kProgressBlock = 1 << 16;

template <typename T>
bool sizeFits(std::span<T> s, std::size_t n) {
  return s.empty() || s.size() == n;
}
}  // namespace

bool StaticBatchOptions::isValid(std::string* why) const {
  return noise.isValid(why) && confidence.isValid(why);
}

Result<StaticBatchSummary> computeStaticAttitudeInto(std::span<const Vec3> acc,
                                                     std::span<const Vec3> field,
                                                     const AttitudeReferences& references,
                                                     const StaticBatchOptions& options,
                                                     const StaticBatchOutputs& out,
                                                     const ProgressCallback& progress) {
  const std::size_t n = acc.size();
  if (field.size() != n) {
    return Error::processing("the acceleration has " + std::to_string(n) +
                             " samples but the field has " + std::to_string(field.size()));
  }
  if (!sizeFits(out.euler, n) || !sizeFits(out.sensor_to_earth, n) ||
      !sizeFits(out.quality, n) || !sizeFits(out.status, n)) {
    return Error::processing("an output buffer does not have one element per sample (" +
                             std::to_string(n) + ")");
  }
  std::string why;
  if (!options.isValid(&why)) return Error::input(why);
  auto solver = StaticSolver::create(references, options.method, options.noise);
  if (!solver.ok()) return solver.error();
  const ConfidenceAssessor assessor(references, options.confidence);

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const EulerZyxDeg nan_euler{kNaN, kNaN, kNaN};
  const Quat nan_quat(kNaN, kNaN, kNaN, kNaN);
  const bool want_rotation = !out.euler.empty() || !out.sensor_to_earth.empty();

  StaticBatchSummary summary;
  summary.samples = n;
  for (std::size_t begin = 0; begin < n; begin += kProgressBlock) {
    if (!reportProgress(progress, static_cast<double>(begin) / static_cast<double>(n))) {
      return Error::cancelled();
    }
    const std::size_t end = std::min(n, begin + kProgressBlock);
    for (std::size_t i = begin; i < end; ++i) {
      PairStatus status = PairStatus::kOk;
      if (want_rotation || !out.status.empty()) {
        Mat3 c;
        status = solver->solve(acc[i], field[i], &c);
        const bool ok = status == PairStatus::kOk;
        if (!out.euler.empty()) out.euler[i] = ok ? eulerFromMatrix(c) : nan_euler;
        if (!out.sensor_to_earth.empty()) {
          out.sensor_to_earth[i] = ok ? quaternionFromMatrix(c) : nan_quat;
        }
        if (!out.status.empty()) out.status[i] = status;
        if (!ok) ++summary.unusable;
      }
      if (!out.quality.empty()) {
        const SampleQuality q = assessor.assess(acc[i], field[i]);
        out.quality[i] = q;
        summary.moving += q.moving ? 1 : 0;
        summary.disturbed += q.disturbed ? 1 : 0;
      }
    }
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return summary;
}

Result<StaticAttitudeSeries> computeStaticAttitude(std::span<const Vec3> acc,
                                                   std::span<const Vec3> field,
                                                   const AttitudeReferences& references,
                                                   const StaticBatchOptions& options,
                                                   const ProgressCallback& progress) {
  if (field.size() != acc.size()) {
    return Error::processing("the acceleration has " + std::to_string(acc.size()) +
                             " samples but the field has " + std::to_string(field.size()));
  }
  StaticAttitudeSeries series;
  const std::size_t n = acc.size();
  series.euler.resize(n);
  series.sensor_to_earth.resize(n);
  series.quality.resize(n);
  series.status.resize(n);
  auto summary = computeStaticAttitudeInto(
      acc, field, references, options,
      StaticBatchOutputs{series.euler, series.sensor_to_earth, series.quality, series.status},
      progress);
  if (!summary.ok()) return summary.error();
  series.summary = *summary;
  return series;
}

}  // namespace geste::attitude
