// Static mode (seed-methods §5): the attitude of every sample, its confidence, the gaps
// interpolated, the low-pass of the angle series, the quaternions of the output angles.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <vector>

#include "core/attitude/static_batch.h"
#include "core/common/parallel.h"
#include "core/pipeline/series_ops.h"
#include "core/pipeline/steps.h"

namespace geste::pipeline::detail {
namespace {

// The batch runs in blocks so that its per-sample records (Euler triple, quality, status:
// ≈ 70 bytes) never exist for the whole session at once: a 1-hour 1 kHz session would
// otherwise allocate (and page-fault) 250 MB just to scatter them into the curves.
constexpr std::size_t kBlock = 1 << 16;

constexpr double kAttitudeShare = 0.7;  // of this step's progress
constexpr double kFilterShare = 0.2;

// One worker's scratch: a block's per-sample records and, without a whole-session series,
// its calibrated readings (≈ 7 MB, allocated when the worker takes its first block).
struct BlockScratch {
  std::vector<attitude::EulerZyxDeg> euler;
  std::vector<attitude::SampleQuality> quality;
  std::vector<attitude::PairStatus> status;
  std::vector<Vec3> acc, field;
};

// What one block found: its first sample without an attitude (n = none), and its error.
struct BlockOutcome {
  std::size_t first_unusable = static_cast<std::size_t>(-1);
  attitude::PairStatus first_status = attitude::PairStatus::kOk;
  std::optional<Error> error;
};

Status attitudeBlocks(const CalibratedBlocks& blocks, const analysis::CalibratedSeries* series,
                      const ProcessingOptions& o, ProcessingResult& r,
                      std::size_t* first_unusable, attitude::PairStatus* first_status,
                      const ProgressCallback& progress) {
  const std::size_t n = blocks.size();
  attitude::StaticBatchOptions batch;
  batch.method = o.method;
  batch.noise = o.noise;
  batch.confidence = o.confidence;
  const bool keep_quality = o.contents.quality;
  if (keep_quality) {
    allocateCurve(r.gravity_norm_error_mps2, n);
    allocateCurve(r.field_norm_error, n);
    allocateCurve(r.dip_error_deg, n);
  }
  // The blocks are independent (each sample's attitude is its own), so they are shared out
  // over the cores; each writes its own range of the curves, and the first failure in sample
  // order is the one reported, as with one thread.
  const std::size_t block_count = (n + kBlock - 1) / kBlock;
  const int workers = parallelWorkerCount(o.threads, block_count);
  std::vector<BlockScratch> scratch(static_cast<std::size_t>(workers));
  std::vector<BlockOutcome> outcomes(block_count);
  auto run_block = [&](std::size_t b, int worker) {
    BlockOutcome& outcome = outcomes[b];
    outcome.first_unusable = n;
    const std::size_t begin = b * kBlock;
    const std::size_t m = std::min(kBlock, n - begin);
    BlockScratch& s = scratch[static_cast<std::size_t>(worker)];
    if (s.euler.size() < m) {
      const std::size_t size = std::min(n, kBlock);
      s.euler.resize(size);
      s.quality.resize(size);
      s.status.resize(size);
      if (series == nullptr) {
        s.acc.resize(size);
        s.field.resize(size);
      }
    }
    const attitude::StaticBatchOutputs out{std::span(s.euler).first(m), {},
                                           std::span(s.quality).first(m),
                                           std::span(s.status).first(m)};
    std::span<const Vec3> acc, field;
    if (series != nullptr) {
      acc = std::span(series->acc_sensor_mps2).subspan(begin, m);
      field = std::span(series->field_sensor_unit).subspan(begin, m);
    } else {
      const auto a = std::span(s.acc).first(m), h = std::span(s.field).first(m);
      if (Status converted = blocks.convert(begin, a, h); !converted) {
        outcome.error = std::move(converted.error());
        return false;
      }
      acc = a;
      field = h;
    }
    auto summary =
        attitude::computeStaticAttitudeInto(acc, field, r.attitude_references, batch, out);
    if (!summary) {
      outcome.error = std::move(summary.error());
      return false;
    }
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = begin + j;
      r.roll_deg[i] = s.euler[j].roll_deg;
      r.pitch_deg[i] = s.euler[j].pitch_deg;
      r.yaw_deg[i] = s.euler[j].yaw_deg;
      if (s.status[j] != attitude::PairStatus::kOk && outcome.first_unusable == n) {
        outcome.first_unusable = i;
        outcome.first_status = s.status[j];
      }
      r.flags[i] = staticSampleFlags(s.quality[j], s.status[j]);
    }
    if (keep_quality) {
      for (std::size_t j = 0; j < m; ++j) {
        r.gravity_norm_error_mps2[begin + j] = s.quality[j].gravity_norm_error_mps2;
        r.field_norm_error[begin + j] = s.quality[j].field_norm_error;
        r.dip_error_deg[begin + j] = s.quality[j].dip_error_deg;
      }
    }
    return true;
  };
  if (!reportProgress(progress, 0.0)) return Error::cancelled();
  const bool all = parallelFor(block_count, workers, run_block, progress);
  for (const BlockOutcome& outcome : outcomes) {
    if (outcome.error) return *outcome.error;
  }
  if (!all) return Error::cancelled();
  for (const BlockOutcome& outcome : outcomes) {
    if (outcome.first_unusable < n) {
      *first_unusable = outcome.first_unusable;
      *first_status = outcome.first_status;
      break;
    }
  }
  return {};
}

}  // namespace

Status runStatic(const Session& session, const CalibratedBlocks& blocks,
                 const analysis::CalibratedSeries* series, const ProcessingOptions& o,
                 ProcessingResult& r, const ProgressCallback& progress) {
  const std::size_t n = blocks.size();
  // The curves' first touch (page faults: 20-40 ms for 1.2 M samples on a virtual machine)
  // shared out too, one curve per task.
  std::vector<double>* const curves[] = {&r.roll_deg, &r.pitch_deg, &r.yaw_deg};
  parallelFor(std::size(curves) + 1, parallelWorkerCount(o.threads, std::size(curves) + 1),
              [&](std::size_t k, int) {
                if (k < std::size(curves)) {
                  allocateCurve(*curves[k], n);
                } else {
                  r.flags.assign(n, 0);
                }
                return true;
              });
  std::size_t first_unusable = n;
  attitude::PairStatus first_status = attitude::PairStatus::kOk;
  if (Status s = attitudeBlocks(blocks, series, o, r, &first_unusable, &first_status,
                                subProgress(progress, 0.0, kAttitudeShare));
      !s) {
    return s;
  }

  if (first_unusable < n) {
    // Interpolated rather than left NaN: the low-pass would smear a NaN over the whole
    // series, and every reader of the output CSV refuses NaN. The samples stay flagged.
    const std::size_t filled = fillGaps(r.roll_deg, true);
    fillGaps(r.pitch_deg, false);
    fillGaps(r.yaw_deg, true);
    const std::string where = "(first at t = " + number(r.time.at(first_unusable), 6) +
                              " s: " + std::string(attitude::describePairStatus(first_status)) +
                              ")";
    if (filled == n) {
      return sessionError(session, ErrorKind::kProcessing,
                          "no sample gives an attitude " + where);
    }
    r.warnings.push_back(std::to_string(filled) + " of " + std::to_string(n) +
                         " samples give no attitude " + where +
                         "; their angles are interpolated from their neighbours");
  }

  if (o.filter.lowpass_hz > 0.0) {
    // Roll and yaw are unwrapped first: filtering across the ±180° seam would average 179°
    // and −179° to 0°. (interfaces.md asks it for yaw; roll has the same seam, met by every
    // pose upside down.) Pitch has none: it stays in [−90°, 90°] (clamped after the filter,
    // whose overshoot could step past the pole).
    unwrapDeg(r.roll_deg);
    unwrapDeg(r.yaw_deg);
    const std::span<double> angles[] = {r.roll_deg, r.pitch_deg, r.yaw_deg};
    if (Status s = lowpassChannels(angles, r.sample_rate_hz, o.filter.lowpass_hz,
                                   o.filter.order, o.filter.zero_phase, "--lowpass",
                                   subProgress(progress, kAttitudeShare,
                                               kAttitudeShare + kFilterShare));
        !s) {
      if (s.error().kind != ErrorKind::kCancelled) s.error().file = session.source_path;
      return s;
    }
    wrapDeg(r.roll_deg);
    wrapDeg(r.yaw_deg);
    for (double& p : r.pitch_deg) p = std::clamp(p, -90.0, 90.0);
  }

  if (o.contents.quaternions) {
    for (auto* v : {&r.q_w, &r.q_x, &r.q_y, &r.q_z}) allocateCurve(*v, n);
    for (std::size_t i = 0; i < n; ++i) {
      const attitude::Quat q =
          attitude::quaternionFromEuler({r.roll_deg[i], r.pitch_deg[i], r.yaw_deg[i]});
      r.q_w[i] = q.w();
      r.q_x[i] = q.x();
      r.q_y[i] = q.y();
      r.q_z[i] = q.z();
    }
  }

  if (o.contents.static_periods && series != nullptr) {
    auto periods = analysis::detectStaticPeriods(
        series->acc_sensor_mps2, series->field_sensor_unit, series->time, o.static_periods,
        subProgress(progress, kAttitudeShare + kFilterShare, 1.0));
    if (!periods) {
      // Too short a session for the window is not a reason to refuse its attitude.
      if (periods.error().kind == ErrorKind::kCancelled) return periods.error();
      r.warnings.push_back("no still periods detected: " + periods.error().message);
    } else {
      r.static_periods = std::move(*periods);
    }
  }
  return {};
}

}  // namespace geste::pipeline::detail
