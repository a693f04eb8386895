#pragma once
// The two ways a rule set meets data:
// - live: an acquisition delivers blocks of raw channels (volts for the medallion); a
//   LiveCalibrator turns each block into calibrated readings sample by sample (the same
//   numbers as analysis::applyCalibration, bit for bit) and the engine takes them;
// - offline: a recorded session, calibrated and fed to the same engine, as one block or cut
//   into blocks of any sizes — the decisions are the same (tests/core/feedback).

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/analysis/calibrated_series.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/feedback/engine.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::feedback {

class LiveCalibrator {
 public:
  // `channel_names`: the stream's raw channels in order; ax ay az hx hy hz are required, vcc
  // is used per sample when present (else the calibration's vcc). A ratiometric profile
  // needs both calibration entries; a generic one without a calibration passes its readings
  // through (an accelerometer in g when acc_unit_is_g).
  static Result<LiveCalibrator> create(const std::optional<Calibration>& calibration,
                                       const SensorProfile& profile,
                                       const std::vector<std::string>& channel_names,
                                       bool acc_unit_is_g = false);
  // channels[k] is the block of channel_names[k]; acc and field are as long as each.
  // Fails on a vcc sample that is not a usable supply (below 1 V or not finite).
  Status convert(std::span<const std::span<const double>> channels, std::span<Vec3> acc,
                 std::span<Vec3> field) const;

 private:
  LiveCalibrator() = default;
  int index_[6] = {};
  int vcc_index_ = -1;
  double vcc_V_ = 1.0;
  double acc_scale_ = 1.0;
  LinearModel acc_model_, field_model_;
};

struct OfflineOptions {
  // Samples per block: 0 = the whole session at once. `block_sizes`, when set, is asked for
  // each block's size instead (tests cut the stream at random).
  std::size_t block_samples = 0;
  std::function<std::size_t()> block_sizes;
  attitude::AttitudeReferences references = attitude::AttitudeReferences::reportDefaults();
  analysis::ApplyCalibrationOptions apply;
  ProgressCallback progress;  // fraction of the samples fed; false cancels
};

struct OfflineRun {
  std::vector<Decision> decisions;
  std::vector<std::string> warnings;  // from the calibration
  std::size_t samples = 0;
};

// Runs `rules` over a recorded session as the live stream would have: errors are the
// calibration's (missing channels, entries), the engine's (a rule on a channel the session
// lacks) and kCancelled.
Result<OfflineRun> runOnSession(const Session& session,
                                const std::optional<Calibration>& calibration,
                                const SensorProfile& profile, const RuleSet& rules,
                                const OfflineOptions& options = {});

}  // namespace geste::feedback
