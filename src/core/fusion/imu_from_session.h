#pragma once
// A session with gyroscope channels (gx gy gz next to ax ay az and, for 9D, hx hy hz) as the
// ImuSeries the filters read: units converted to rad/s, m/s² and µT, the time base made uniform.
//
// Units: from each channel's unit (a header "gx (deg/s)", an LVM unit, a --columns file's
// header) or, when the file says nothing, from ImuUnitOptions (CLI --acc-unit, --gyr-unit,
// --mag-unit), which also override what the file says. Accepted: acceleration m/s^2 (m/s², mps2)
// or g (9.80665 m/s²); rate rad/s (rps) or deg/s (°/s, dps); field uT (µT), nT, gauss (G), mG,
// or counts (raw readings: only the field's direction and relative norm are used, so any
// consistent unit gives the same orientation).
// Time: a uniform time base is taken as it is. Explicit times are checked: repeated samples (a
// time equal to the previous one, as loggers write when a sensor did not update) are dropped;
// if the remaining steps jitter by more than `max_jitter` of their median step, the channels are
// resampled linearly onto a uniform grid at the median rate (the filters assume one step). Each
// of these is a warning in the result.

#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/model/imu_series.h"
#include "core/model/session.h"

namespace geste::fusion {

struct ImuUnitOptions {
  std::string acc_unit;  // "" = the channel's unit, else m/s^2
  std::string gyr_unit;  // "" = the channel's unit, else rad/s
  std::string mag_unit;  // "" = the channel's unit, else uT
  double max_jitter = 0.01;  // relative step deviation tolerated without resampling [-]
  bool isValid(std::string* why) const;
};

// Factor to the filters' unit, or an input Error naming the accepted units.
Result<double> accelerationScale(const std::string& unit);  // → m/s²
Result<double> rateScale(const std::string& unit);          // → rad/s
Result<double> fieldScale(const std::string& unit);         // → µT

// The session on a uniform time base, per the rules above: nullopt when it already is one
// (uniform, or explicit times without repeats whose jitter is within max_jitter), else a copy
// with the repeated samples dropped and, when the jitter is too large, every channel resampled
// linearly onto the median step's grid. Warnings say what was done. Errors: fewer than 2
// samples, times that go backwards, all samples at one time.
Result<std::optional<Session>> uniformTimeBase(const Session& session, double max_jitter,
                                               std::vector<std::string>* warnings);

// Errors: a missing ax ay az or gx gy gz channel (hx hy hz are optional), an unknown unit, fewer
// than 2 samples, times that go backwards.
Result<ImuSeries> imuSeriesFromSession(const Session& session, const ImuUnitOptions& options = {});

}  // namespace geste::fusion
