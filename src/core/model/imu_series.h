#pragma once
// A 9-axis (or 6-axis) inertial recording in physical units on one time base: what the
// orientation filters read. Readers fill it (BROAD HDF5, delimited text with gyro columns, a
// session with gx gy gz channels); the fusion module turns it into orientations.

#include <array>
#include <string>
#include <vector>

namespace geste {

struct ImuSeries {
  std::string source_path;
  double sample_rate_hz = 0.0;          // the common rate of the three sensors [Hz]
  std::vector<double> time_s;           // one per sample [s]
  std::vector<std::array<double, 3>> gyr_rps;   // angular rate, sensor frame [rad/s]
  std::vector<std::array<double, 3>> acc_mps2;  // specific force, sensor frame [m/s²]
  std::vector<std::array<double, 3>> mag;       // field, sensor frame [µT]; empty: none
  std::vector<std::string> warnings;

  std::size_t size() const { return time_s.size(); }
  bool hasMagnetometer() const { return !mag.empty(); }
};

}  // namespace geste
