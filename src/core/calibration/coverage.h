#pragma once
// How much of the sphere of directions a calibration saw, and what the operator should do about
// the rest. The sphere is cut into the cells of a subdivided icosahedron (near-equal areas, no
// crowding at the poles as a latitude/longitude grid has); a cell is covered when the used
// samples spend at least QualityOptions::min_cell_time_s in it. Uncovered cells are grouped
// into connected regions, and each region's mean direction becomes an instruction:
//   accelerometer: at rest it reads the specific force, i.e. the "up" direction in the sensor
//     frame; a missing reading along d means d never pointed up: "turn the sensor so that +z
//     points down" when d = −z;
//   magnetometer: it reads the field as its profile reports it (the medallion: −B); a missing
//     reading along d means that direction never pointed along the field line: "turn the
//     sensor so that +z points along the magnetic field (towards magnetic north, 64° below the
//     horizontal)".

#include <span>
#include <string>
#include <vector>

#include "core/calibration/calibration_options.h"
#include "core/calibration/ellipsoid_linear.h"
#include "core/common/math_types.h"

namespace geste::calib {

// The cells of a subdivided icosahedron: 20·4^subdivisions near-equal triangles on the sphere.
class Icosphere {
 public:
  static const Icosphere& withSubdivisions(int subdivisions);  // 0..4, cached
  std::size_t size() const { return centres_.size(); }
  const Vec3& centre(std::size_t cell) const { return centres_[cell]; }
  // Cells sharing an edge with `cell`.
  const std::vector<std::size_t>& neighbours(std::size_t cell) const { return neighbours_[cell]; }
  // The cell holding the direction of `v` (non-zero; nearest centre).
  std::size_t cellOf(const Vec3& v) const;

 private:
  explicit Icosphere(int subdivisions);
  std::vector<Vec3> centres_;
  std::vector<std::vector<std::size_t>> neighbours_;
};

struct MissingRegion {
  Vec3 direction = Vec3::Zero();  // mean direction of the region's cells, sensor frame, unit
  std::size_t cells = 0;
  std::string axes;    // the nearest of the 26 axis/diagonal directions: "-z", "+x-z", ...
  std::string advice;  // what to do, in words (see above)
};

struct Coverage {
  std::size_t cells = 0;    // cells of the sphere
  std::size_t covered = 0;  // cells with enough used samples
  double fraction = 0.0;    // covered / cells
  std::vector<MissingRegion> missing;  // largest region first
};

// What the guidance words depend on.
struct GuidanceContext {
  SensorKind kind = SensorKind::kAccelerometer;
  FieldPolarity polarity = FieldPolarity::kMinusB;
  double inclination_deg = kSeedInclination_deg;
};

// `vectors`: the calibrated readings (any norm, sensor frame); `sample_period_s` the time each
// sample stands for.
Coverage computeCoverage(std::span<const Vec3> vectors, SampleMask use, double sample_period_s,
                         const QualityOptions& options, const GuidanceContext& context);

// The nearest of the 26 directions with components in {−1, 0, +1}, as "+x", "-y+z", ...
std::string nearestAxesName(const Vec3& direction);
// The instruction for a reading never seen along `direction` (see the header comment).
std::string adviceFor(const Vec3& direction, const GuidanceContext& context);

}  // namespace geste::calib
