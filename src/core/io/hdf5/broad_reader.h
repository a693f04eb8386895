#pragma once
// Reader for trials of the BROAD orientation-estimation benchmark (D. Laidig, M. Caruso,
// A. Cereatti, T. Seel, "BROAD — A Benchmark for Robust Inertial Orientation Estimation",
// Data 6(7), 2021), in the benchmark's HDF5 layout:
//   imu_acc (N×3, m/s²), imu_gyr (N×3, rad/s), imu_mag (N×3, µT) — the IMU, sensor frame;
//   opt_quat (N×4, w x y z) — the optical orientation, sensor → ENU with y magnetic north, NaN
//   where the markers were not seen; opt_pos (N×3, m, optional);
//   movement (N, bool or integer) — the samples the benchmark scores;
//   root attributes sampling_rate (Hz) and info (text, optional).
// Any HDF5 file with this layout is read (other IMUs, other trials); the time base is uniform
// at sampling_rate from 0.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/model/imu_series.h"
#include "core/model/session.h"

namespace geste::io {

struct BroadTrial {
  ImuSeries imu;                                    // gyr, acc, mag, time, rate
  std::vector<std::array<double, 4>> opt_quat_enu;  // w x y z, sensor → ENU; NaN: not seen
  std::vector<std::array<double, 3>> opt_pos_m;     // empty when the file has none
  std::vector<std::uint8_t> movement;               // 1: scored
  std::string info;
};

// Errors name the file and what is missing or malformed ("no dataset 'imu_gyr'", "imu_mag has
// 3 columns × 1000 rows, expected 58412 rows", "not an HDF5 file").
Result<BroadTrial> readBroadTrial(const std::string& path);

// The trial's IMU as a session, so every command and the pipeline read it like any other file:
// channels ax ay az (m/s^2), gx gy gz (rad/s), hx hy hz (uT), uniform time base at the trial's
// rate from 0, format "hdf5", the trial's info as metadata.
Session sessionFromBroadTrial(const BroadTrial& trial);

// True when the file starts with the HDF5 signature (what the CLI uses to pick the reader).
bool looksLikeHdf5(const std::string& path);

}  // namespace geste::io
