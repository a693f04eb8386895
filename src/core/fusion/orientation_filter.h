#pragma once
// One interface over the orientation filters, for live use and offline use alike: the
// acquisition stream feeds it sample by sample (or block by block), estimateOrientation feeds it
// a whole recording, and both produce the same numbers because they make the same calls (a test
// checks block-by-block against one pass to the last bit).
//
// Outputs: orientation() is the 9D estimate (sensor → NWU, magnetic north) when the filter uses
// the magnetometer, else the 6D one (sensor → an earth frame with z up and an arbitrary heading
// that drifts with the gyro); orientation6d() is always the 6D one.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/fusion/complementary.h"
#include "core/fusion/quaternion.h"
#include "core/fusion/vqf.h"
#include "core/model/imu_series.h"

namespace geste::fusion {

enum class FilterKind {
  kVqf,         // the VQF filter, causal (live)
  kVqfOffline,  // VQF forward–backward smoother (recordings only; see estimateOrientation)
  kMadgwick,
  kMahony,
};

// "vqf", "vqf-offline", "madgwick", "mahony".
std::string_view filterName(FilterKind kind);
Result<FilterKind> parseFilterKind(std::string_view name);  // a usage Error naming the choices

struct FusionOptions {
  FilterKind filter = FilterKind::kVqf;
  bool use_magnetometer = true;  // false: 6D (gyro + accelerometer), judged on inclination
  VqfParams vqf;                 // defaults: the paper's
  MadgwickParams madgwick;       // beta 0.12
  MahonyParams mahony;           // Kp 0.74, Ki 0.0012
  // Forward–backward passes of kVqfOffline after the first forward one (1: backward then a
  // second forward pass, each started from the other's final state) [-].
  int offline_passes = 1;

  bool isValid(std::string* why) const;
};

using FilterState = std::variant<VqfState, MadgwickState, MahonyState>;

class OrientationFilter {
 public:
  virtual ~OrientationFilter() = default;
  // `mag` may be null (a sample without a field reading; a 6D filter ignores it).
  virtual void update(const Vec3d& gyr_rps, const Vec3d& acc_mps2, const Vec3d* mag) = 0;
  virtual Quaternion orientation() const = 0;
  virtual Quaternion orientation6d() const = 0;
  virtual Vec3d gyroBiasRps() const = 0;  // the filter's bias estimate (0 when it has none)
  virtual bool restDetected() const { return false; }
  virtual bool magDisturbed() const { return false; }
  virtual FilterState state() const = 0;
  // Fails (state unchanged) when `state` belongs to another kind of filter.
  virtual Status setState(const FilterState& state) = 0;
  virtual FilterKind kind() const = 0;
};

// A live filter for samples at `sample_rate_hz`. kVqfOffline is not live: an input Error.
Result<std::unique_ptr<OrientationFilter>> makeOrientationFilter(const FusionOptions& options,
                                                                 double sample_rate_hz);

struct OrientationSeries {
  bool nine_d = true;                  // quaternions map to NWU (else the 6D frame)
  std::vector<Quaternion> quaternion;  // one per sample, w ≥ 0
  std::vector<Vec3d> gyro_bias_rps;    // the filter's bias estimate per sample
  std::vector<std::uint8_t> rest;      // 1 where the filter detected rest (VQF)
  std::vector<std::uint8_t> mag_disturbed;  // 1 where the field was judged disturbed (VQF 9D)
};

// The whole recording through the chosen filter. kVqfOffline runs VQF forward, then backward in
// time (negated rates, each gyro sample paired with the orientation it starts from), then
// forward again, each pass started from the state the previous one ended in (orientation, bias,
// field reference), and averages the last forward and backward orientations sample by sample:
// the lags of a causal filter run in opposite directions in the two passes and cancel, and
// neither pass has a start-up transient. Errors: invalid options, sizes that differ, no sample,
// a non-positive rate, cancelled.
Result<OrientationSeries> estimateOrientation(const ImuSeries& imu, const FusionOptions& options,
                                              const ProgressCallback& progress = {});

}  // namespace geste::fusion
