// Static mode (docs/method.md §5): the attitude of every sample, its confidence, the gaps
// interpolated, the low-pass of the angle series (each reliable stretch on its own), the
// quaternions of the output angles.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <vector>

#include "core/attitude/static_batch.h"
#include "core/common/parallel.h"
#include "core/dsp/butterworth.h"
#include "core/dsp/lowpass_fit.h"
#include "core/dsp/sos.h"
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

// How a reliable stretch's ends next to a gap are extended (zero-phase only): by the odd
// reflection of the stretch about a line fitted to its last kFitCutoffPeriods / cut-off
// seconds (0.2 s at 2 Hz), over one pass's settling time (dsp::lowpassSettleSeconds: 1.1 s at
// 2 Hz order 5) or the stretch's length − 1 if shorter. The session's own ends keep scipy's
// pad, so a stretch that is the whole session is filtered exactly as one pass.
//
// Why not scipy's 18-sample pad at a gap too: a session's ends are usually at rest, a gap's
// are in the middle of a motion (the flags say so), and the start-up transient of a short pad
// then biases the filtered angles far more than the noise it removes (the archery raise, whose
// flags flicker: reliable roll and pitch 6.7° and 8.6° off the truth with it, 0.7° and 1.1°
// with the reflection, the raw angles' 0.7° and 1.1°). A reflection about the last sample
// itself (scipy's odd pad, made long) would carry that one sample's noise into the level of
// the whole extension (the anchor's yaw before the shot: 0.29° off instead of 0.08°).
constexpr double kFitCutoffPeriods = 0.4;

struct GapEnds {
  bool before = false;  // an unreliable sample just before the stretch
  bool after = false;   // just after
  std::size_t reflection = 0;  // samples of each gap end's extension (before the size cap)
  std::size_t fit_window = 1;  // samples of the line fitted at each gap end
};

// The low-pass of one stretch [begin, end) of the angles, in place. Roll and yaw are unwrapped
// first: filtering across the ±180° seam would average 179° and −179° to 0° (yaw as the
// output contract asks; roll has the same seam, met by every pose upside down). Pitch has none:
// it stays in [−90°, 90°], clamped after the filter, whose overshoot could step past the pole.
Status lowpassStretch(const ProcessingOptions& o, ProcessingResult& r, std::size_t begin,
                      std::size_t end, const GapEnds& gaps, const ProgressCallback& progress) {
  const std::size_t n = end - begin;
  const std::span<double> roll = std::span(r.roll_deg).subspan(begin, n);
  const std::span<double> pitch = std::span(r.pitch_deg).subspan(begin, n);
  const std::span<double> yaw = std::span(r.yaw_deg).subspan(begin, n);
  unwrapDeg(roll);
  unwrapDeg(yaw);
  const std::span<double> angles[] = {roll, pitch, yaw};
  const bool extend = o.filter.zero_phase && (gaps.before || gaps.after);
  if (!extend) {
    if (Status s = lowpassChannels(angles, r.sample_rate_hz, o.filter.lowpass_hz,
                                   o.filter.order, o.filter.zero_phase, "{lowpass_hz}", progress);
        !s) {
      return s;
    }
  } else {
    const std::size_t length = std::min(gaps.reflection, n - 1);
    const std::size_t window = std::min(gaps.fit_window, n);
    const std::size_t left = gaps.before ? length : 0;
    const std::size_t right = gaps.after ? length : 0;
    std::vector<std::vector<double>> extended(3);
    for (int c = 0; c < 3; ++c) {
      std::vector<double>& e = extended[static_cast<std::size_t>(c)];
      e.reserve(left + n + right);
      if (left > 0) {
        const std::vector<double> head = oddExtensionAboutFit(angles[c], left, window, true);
        e.insert(e.end(), head.begin(), head.end());
      }
      e.insert(e.end(), angles[c].begin(), angles[c].end());
      if (right > 0) {
        const std::vector<double> tail = oddExtensionAboutFit(angles[c], right, window, false);
        e.insert(e.end(), tail.begin(), tail.end());
      }
    }
    const std::span<double> spans[] = {extended[0], extended[1], extended[2]};
    if (Status s = lowpassChannels(spans, r.sample_rate_hz, o.filter.lowpass_hz,
                                   o.filter.order, true, "{lowpass_hz}", progress);
        !s) {
      return s;
    }
    for (int c = 0; c < 3; ++c) {
      const std::vector<double>& e = extended[static_cast<std::size_t>(c)];
      std::copy(e.begin() + static_cast<std::ptrdiff_t>(left),
                e.begin() + static_cast<std::ptrdiff_t>(left + n), angles[c].begin());
    }
  }
  wrapDeg(roll);
  wrapDeg(yaw);
  for (double& p : pitch) p = std::clamp(p, -90.0, 90.0);
  return {};
}

// The low-pass of the angles (docs/pipeline.md, "The low-pass and unreliable samples"). The
// unreliable samples (kUnreliableFlags) cut the series into reliable stretches, each filtered
// on its own (zero-phase, its gap ends extended as GapEnds says; or causal, primed on its first
// sample), so no unreliable angle reaches a reliable sample through the filter's response
// (±0.5 s at 2 Hz) and none is itself smoothed into a value that looks measured: they keep
// their unfiltered angles, flagged kFlagUnfiltered. A reliable stretch not longer than scipy's
// pad is not filtered: it keeps its angles too, flagged, and one warning counts them.
// Rejected: bridging the gaps (interpolating across them, filtering, putting the raw values
// back), which lets the guess across a gap shape the filtered samples on both sides of it; and
// NaN in the gaps, which the output CSV's readers refuse.
Status lowpassAngles(const Session& session, const ProcessingOptions& o, ProcessingResult& r,
                     const ProgressCallback& progress) {
  const std::size_t n = r.size();
  const auto at_file = [&session](Status s) {
    if (!s && s.error().kind != ErrorKind::kCancelled) s.error().file = session.source_path;
    return s;
  };
  if (auto warning = lowpassTransientWarning(n, r.sample_rate_hz, o.filter.lowpass_hz,
                                             o.filter.order, o.filter.zero_phase, "{lowpass_hz}")) {
    r.warnings.push_back(std::move(*warning));
  }
  std::vector<analysis::SampleRange> stretches;
  for (std::size_t i = 0; i < n;) {
    if (r.flags[i] & kUnreliableFlags) {
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < n && !(r.flags[end] & kUnreliableFlags)) ++end;
    stretches.push_back({i, end});
    i = end;
  }
  // One pass over every sample: the same calls, so the same bits, as a session without
  // unreliable samples; a session too short for the filter fails here, whatever its flags.
  const bool whole = o.filter.across_unreliable ||
                     (stretches.size() == 1 && stretches[0].begin == 0 && stretches[0].end == n);
  if (whole) {
    if (Status s = at_file(lowpassStretch(o, r, 0, n, {}, progress)); !s) return s;
    r.summary.lowpass_stretches = 1;
    return {};
  }
  dsp::ButterworthSpec spec;
  spec.order = o.filter.order;
  spec.cutoff_hz = o.filter.lowpass_hz;
  spec.sample_rate_hz = r.sample_rate_hz;
  auto sos = dsp::designButterworth(spec);
  if (!sos) return at_file(Error::input("{lowpass_hz}: " + sos.error().message));
  const std::size_t pad = o.filter.zero_phase ? dsp::defaultPadLength(*sos) : 0;
  if (o.filter.zero_phase && n <= pad) return at_file(lowpassStretch(o, r, 0, n, {}, progress));
  GapEnds gap_ends;
  if (o.filter.zero_phase) {
    gap_ends.reflection = static_cast<std::size_t>(std::ceil(
        dsp::lowpassSettleSeconds(r.sample_rate_hz, o.filter.lowpass_hz, o.filter.order) *
        r.sample_rate_hz));
    gap_ends.fit_window = std::max<std::size_t>(
        1, static_cast<std::size_t>(
               std::lround(kFitCutoffPeriods * r.sample_rate_hz / o.filter.lowpass_hz)));
  }

  for (std::size_t i = 0; i < n; ++i) {
    if (r.flags[i] & kUnreliableFlags) r.flags[i] |= kFlagUnfiltered;
  }
  std::size_t reliable = 0;
  for (const analysis::SampleRange& s : stretches) reliable += s.size();
  std::size_t done = 0;
  std::size_t short_samples = 0;
  std::optional<std::size_t> first_short;
  for (const analysis::SampleRange& s : stretches) {
    if (s.size() <= pad) {
      for (std::size_t i = s.begin; i < s.end; ++i) r.flags[i] |= kFlagUnfiltered;
      ++r.summary.short_stretches;
      short_samples += s.size();
      if (!first_short) first_short = s.begin;
    } else {
      GapEnds ends = gap_ends;
      ends.before = s.begin > 0;
      ends.after = s.end < n;
      const double from = static_cast<double>(done) / static_cast<double>(reliable);
      const double to = static_cast<double>(done + s.size()) / static_cast<double>(reliable);
      if (Status st = at_file(
              lowpassStretch(o, r, s.begin, s.end, ends, subProgress(progress, from, to)));
          !st) {
        return st;
      }
      ++r.summary.lowpass_stretches;
    }
    done += s.size();
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  if (first_short) {
    r.warnings.push_back(
        "{lowpass_hz}: " + std::to_string(short_samples) + " reliable samples are not filtered: " +
        std::to_string(r.summary.short_stretches) + " of the stretches between unreliable "
        "samples are too short for the filter (" + std::to_string(pad) +
        " samples or fewer at order " + std::to_string(o.filter.order) +
        "; the first at t = " + number(r.time.at(*first_short), 6) +
        " s) and keep their unfiltered angles, flagged");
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
    if (Status s = lowpassAngles(session, o, r,
                                 subProgress(progress, kAttitudeShare,
                                             kAttitudeShare + kFilterShare));
        !s) {
      return s;
    }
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
