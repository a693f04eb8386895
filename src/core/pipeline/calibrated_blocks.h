#pragma once
// A session's voltages turned into calibrated readings block by block: the same numbers as
// analysis::applyCalibration (bit for bit: a test checks it on every profile and vcc case),
// without its session-long temporaries. applyCalibration builds two volt arrays, two supply
// arrays and the two outputs for the whole session (≈ 130 MB and 30 000 page faults for a
// 20-minute 1 kHz session, a third of `geste attitude`'s time there); the static mode needs
// only one block of readings at a time.
//
// The checks and warnings are applyCalibration's own (missing channels, a calibration without
// an entry, no vcc channel, readings in g): create() runs it on the first row, since they
// depend only on the channels and the calibration; the per-sample vcc check is done here,
// with the same words and the row in the whole session.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/calibrated_series.h"
#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::pipeline {

class CalibratedBlocks {
 public:
  // Keeps references to `session` and a copy of the models: the session must outlive it.
  static Result<CalibratedBlocks> create(const Session& session, const Calibration& calibration,
                                         const SensorProfile& profile,
                                         const analysis::ApplyCalibrationOptions& options);

  std::size_t size() const { return n_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Samples [begin, begin + acc.size()) into acc [m/s²] and field [field unit], sensor frame.
  // Fails (kInput, naming the row and time) on a logged vcc that is not a usable supply.
  Status convert(std::size_t begin, std::span<Vec3> acc, std::span<Vec3> field) const;

  // The whole session at once (what the dynamic mode and the still periods need).
  Result<analysis::CalibratedSeries> all() const;

 private:
  CalibratedBlocks() = default;

  const Session* session_ = nullptr;
  std::size_t n_ = 0;
  const double* volts_[6] = {};  // ax ay az hx hy hz
  const double* vcc_channel_ = nullptr;  // nullptr: constant vcc_V_
  double vcc_V_ = 1.0;
  double min_vcc_V_ = 1.0;
  double acc_unit_scale_ = 1.0;
  LinearModel acc_model_, field_model_;
  std::vector<std::string> warnings_;
};

}  // namespace geste::pipeline
