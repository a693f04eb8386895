#pragma once
// The static mode run as the samples arrive (the live pipeline of docs/acquisition.md):
// calibration, TRIAD / Wahba with its confidence flags, the causal low-pass of the angles
// (and the causal prefilter), the quaternions of the output angles, and the still verdicts
// of the static-period detector. Fed block by block, it gives for every sample the numbers
// process() gives in static mode with FilterOptions::zero_phase = false, because it runs the
// same code: SampleCalibrator, computeStaticAttitudeInto, staticSampleFlags, AngleUnwrapper,
// dsp::SosFilter (state carried across blocks), wrapDegValue, StillnessDetector.
//
// What cannot be the batch's, and why:
// - a zero-phase filter looks ahead: refused (create() fails, naming the option);
// - a sample without an attitude (parallel vectors, a bad supply) is interpolated by the
//   batch from its neighbours, which are not there yet: here it holds the last angles and is
//   flagged kFlagNoAttitude (before the first usable sample the angles are NaN);
// - the still periods' edges (pass 2 of detectStaticPeriods) need the period's end: only the
//   per-sample verdicts of pass 1 are given, `stillDelay()` samples late (half the window).
//
// One thread at a time; nothing is shared between instances. No allocation once the
// scratch buffers have grown to the largest block seen.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/static_periods.h"
#include "core/attitude/static_batch.h"
#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/dsp/sos_filter.h"
#include "core/pipeline/calibrated_blocks.h"
#include "core/pipeline/process.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/series_ops.h"

namespace geste::pipeline {

// One sample's outputs: the columns of process()'s static result at that sample.
struct LiveSample {
  std::uint64_t index = 0;  // sample index since the start (0-based)
  double time_s = 0.0;      // index / rate [s]
  Vec3 acc_mps2 = Vec3::Zero();  // calibrated, sensor frame (after the prefilter) [m/s²]
  Vec3 field = Vec3::Zero();     // calibrated, sensor frame [field unit]
  double acc_norm_mps2 = 0.0;
  double field_norm = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;  // Z-Y-X, low-passed when asked
  double q_w = 1.0, q_x = 0.0, q_y = 0.0, q_z = 0.0;      // of the output angles
  double gravity_norm_error_mps2 = 0.0, field_norm_error = 0.0, dip_error_deg = 0.0;
  std::uint8_t flags = 0;  // SampleFlag bits
};

// The static-period detector's verdict on one sample (pass 1: its centred window is still).
struct StillVerdict {
  std::uint64_t index = 0;
  bool still = false;
};

struct LiveOutputs {
  std::vector<LiveSample> samples;  // appended by process(), in sample order
  std::vector<StillVerdict> still;  // appended, stillDelay() samples behind `samples`
  void clear() {
    samples.clear();
    still.clear();
  }
};

class LiveStatic {
 public:
  // `channel_names` / `channel_units` are the block's channels in scan order (the medallion's
  // ax ay az hx hy hz [vcc], any order, other channels ignored); `rate_hz` the scan rate.
  // Errors: invalid options (kUsage), a dynamic mode or a zero-phase filter (kUsage: "a live
  // filter cannot look ahead"), missing channels or calibration entries (applyCalibration's
  // messages), the site's model.
  static Result<LiveStatic> create(const ProcessingOptions& options,
                                   const std::vector<std::string>& channel_names,
                                   const std::vector<std::string>& channel_units, double rate_hz);

  // `scans` scans of `channels` values each (scan-major: values[scan * channels + c]), whose
  // first is sample `first_index`. Samples must come in order without repeats; a jump in
  // first_index (lost samples) is allowed and the filters simply go on. Appends to `out`.
  void process(std::span<const double> values, std::size_t channels, std::uint64_t first_index,
               LiveOutputs& out);
  // The still verdicts of the last stillDelay() samples (window cut at the last one); call
  // once at the end of the stream.
  void finish(LiveOutputs& out);

  std::size_t stillDelay() const { return still_ ? still_->delay() : 0; }
  double rateHz() const { return rate_hz_; }
  const RunReferences& references() const { return references_; }
  // applyCalibration's warnings (no vcc channel, ...).
  const std::vector<std::string>& warnings() const { return calibrator_->warnings(); }
  // Samples whose logged vcc was unusable (flagged kFlagNoAttitude, NaN readings), and the
  // first one's message (applyCalibration's words).
  std::uint64_t unusableSupplySamples() const { return unusable_supply_; }
  const std::optional<Error>& firstSupplyError() const { return first_supply_error_; }

 private:
  LiveStatic() = default;

  ProcessingOptions options_;  // progress cleared
  double rate_hz_ = 0.0;
  RunReferences references_;
  std::optional<SampleCalibrator> calibrator_;
  attitude::StaticBatchOptions batch_;
  int volts_channel_[6] = {};  // where ax ay az hx hy hz are in a scan
  int vcc_channel_ = -1;
  bool prefilter_ = false, lowpass_ = false;
  std::vector<dsp::SosFilter> prefilters_;  // acc x y z, field x y z
  std::vector<dsp::SosFilter> lowpass_filters_;  // roll, pitch, yaw
  AngleUnwrapper unwrap_roll_, unwrap_yaw_;
  bool started_ = false;       // the first sample has been seen (the prefilter primed)
  bool angles_started_ = false;  // a usable attitude has been seen (the low-pass primed)
  double last_roll_ = 0.0, last_pitch_ = 0.0, last_yaw_ = 0.0;  // held when unusable
  std::optional<analysis::StillnessDetector> still_;
  std::vector<unsigned char> still_scratch_;
  // Sample indices of the samples in the detector awaiting a verdict (a ring longer than the
  // delay), so a verdict names its sample even across lost samples.
  std::vector<std::uint64_t> still_indices_;
  std::uint64_t still_pushed_ = 0;
  std::uint64_t unusable_supply_ = 0;
  std::optional<Error> first_supply_error_;
  // Per-block scratch.
  std::vector<Vec3> acc_, field_;
  std::vector<attitude::EulerZyxDeg> euler_;
  std::vector<attitude::SampleQuality> quality_;
  std::vector<attitude::PairStatus> status_;
  std::vector<unsigned char> bad_supply_;
};

}  // namespace geste::pipeline
