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

#include <cmath>
#include <cstddef>
#include <optional>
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

// The per-sample part: the models, the supply and the unit rule, decided once from the
// channels and the calibration. What CalibratedBlocks applies to a session's rows and the
// live pipeline to the samples as they arrive, so both give the same bits.
class SampleCalibrator {
 public:
  // Runs applyCalibration's checks on the first row of `session` (only its channel names,
  // units and first values are looked at), so errors and warnings are its own.
  static Result<SampleCalibrator> create(const Session& session, const Calibration& calibration,
                                         const SensorProfile& profile,
                                         const analysis::ApplyCalibrationOptions& options);

  const std::vector<std::string>& warnings() const { return warnings_; }
  // The logged vcc channel is used (else the constant vccV()).
  bool usesVccChannel() const { return vcc_from_channel_; }
  double vccV() const { return vcc_V_; }
  double minVccV() const { return min_vcc_V_; }
  // A logged vcc sample the conversion can use (finite, >= min_vcc_V).
  bool usableVcc(double vcc_V) const { return std::isfinite(vcc_V) && vcc_V >= min_vcc_V_; }

  // One sample: volts ax ay az hx hy hz and the supply it is converted with (the logged vcc
  // when usesVccChannel(), else vccV()).
  void convert(const double (&volts)[6], double vcc_V, Vec3& acc_mps2, Vec3& field) const {
    acc_mps2 = acc_model_.physicalFromVolts(Vec3(volts[0], volts[1], volts[2]), vcc_V) *
               acc_unit_scale_;
    field = field_model_.physicalFromVolts(Vec3(volts[3], volts[4], volts[5]), vcc_V);
  }

  // applyCalibration's words for an unusable logged vcc at `row` (0-based) and time `time_s`.
  Error vccError(const std::string& file, std::size_t row, double time_s, double vcc_V) const;

 private:
  SampleCalibrator() = default;

  bool vcc_from_channel_ = false;
  double vcc_V_ = 1.0;
  double min_vcc_V_ = 1.0;
  double acc_unit_scale_ = 1.0;
  LinearModel acc_model_, field_model_;
  std::vector<std::string> warnings_;
};

class CalibratedBlocks {
 public:
  // Keeps references to `session` and a copy of the models: the session must outlive it.
  static Result<CalibratedBlocks> create(const Session& session, const Calibration& calibration,
                                         const SensorProfile& profile,
                                         const analysis::ApplyCalibrationOptions& options);

  std::size_t size() const { return n_; }
  const std::vector<std::string>& warnings() const { return calibrator_->warnings(); }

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
  const double* vcc_channel_ = nullptr;  // nullptr: constant vcc
  std::optional<SampleCalibrator> calibrator_;
};

}  // namespace geste::pipeline
