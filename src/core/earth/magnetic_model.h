#pragma once
// The main geomagnetic field from a spherical-harmonic model in NOAA's COF format: the World
// Magnetic Model 2025 (data/wmm/WMM2025.COF), degree 12, epoch 2025.0, valid 2025.0-2030.0.
//
// The evaluation follows the WMM2025 technical report (Chulliat et al., NOAA NCEI / BGS):
// geodetic -> geocentric spherical coordinates on WGS 84, Schmidt semi-normalised associated
// Legendre functions, coefficients g(t) = g + (t - epoch) gdot, the field's spherical components
// rotated back to the geodetic north/east/down frame, then the elements D, I, H, F and their
// yearly rates. Written here rather than taken from GeographicLib's MagneticModel because that
// class reads its own binary format (not the COF NOAA publishes) and its Debian package ships no
// model data; the COF is 93 lines of text we can ship and test against NOAA's own test values.

#include <array>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace geste::earth {

// A point given on the WGS 84 ellipsoid.
struct GeodeticPoint {
  double latitude_deg = 0.0;   // geodetic latitude, positive north, -90..90 [deg]
  double longitude_deg = 0.0;  // positive east, any value (wraps) [deg]
  double height_m = 0.0;       // above the WGS 84 ellipsoid (not above sea level) [m]
};

// The field's elements in the local geodetic frame: north (X), east (Y), down (Z).
struct MagneticElements {
  double north_nT = 0.0;          // X
  double east_nT = 0.0;           // Y
  double down_nT = 0.0;           // Z (positive when the field points down)
  double horizontal_nT = 0.0;     // H = |(X, Y)|
  double total_nT = 0.0;          // F = |(X, Y, Z)|
  double inclination_deg = 0.0;   // I = atan2(Z, H): dip below the horizontal [deg]
  double declination_deg = 0.0;   // D = atan2(Y, X): magnetic north east of true north [deg]
};

// Yearly rates of the same elements (the model's secular variation).
struct MagneticElementRates {
  double north_nT_per_year = 0.0;
  double east_nT_per_year = 0.0;
  double down_nT_per_year = 0.0;
  double horizontal_nT_per_year = 0.0;
  double total_nT_per_year = 0.0;
  double inclination_deg_per_year = 0.0;
  double declination_deg_per_year = 0.0;
};

struct MagneticFieldAt {
  MagneticElements field;
  MagneticElementRates rates;
};

class MagneticModel {
 public:
  static constexpr int kMaxDegree = 12;
  // A model is trusted from 1 km below the ellipsoid to 850 km above (WMM2025 report, sec. 1).
  static constexpr double kMinHeight_m = -1000.0;
  static constexpr double kMaxHeight_m = 850000.0;
  // The WMM is issued for five years from its epoch; the COF file does not say so itself.
  static constexpr double kValidityYears = 5.0;

  // Parses COF text: a header line "EPOCH NAME DATE", then rows "n m g h gdot hdot" (nT,
  // nT/year) read by whitespace, ending at a line of 9s. Every (n, m) of degrees 1..N must be
  // there once. Errors name `source_name`, the line and the column.
  static Result<MagneticModel> parseCof(std::string_view text, std::string_view source_name);
  static Result<MagneticModel> readCof(const std::string& path);

  // "WMM2025" for the header's "WMM-2025": the name docs/cli.md's `geste site --json` prints.
  const std::string& name() const { return name_; }
  double epochYear() const { return epoch_year_; }
  double validFromYear() const { return epoch_year_; }
  double validUntilYear() const { return epoch_year_ + kValidityYears; }
  int degree() const { return degree_; }

  // The field and its rates at `point` on `decimal_year` (e.g. 2027.5). Refused, not
  // extrapolated: a date outside [validFromYear, validUntilYear], a height outside
  // [kMinHeight_m, kMaxHeight_m], a latitude outside [-90, 90], non-finite input. At the
  // geographic poles D is the limit along the given longitude's meridian.
  Result<MagneticFieldAt> evaluate(const GeodeticPoint& point, double decimal_year) const;

 private:
  static constexpr int kSize = kMaxDegree + 1;
  using Table = std::array<std::array<double, kSize>, kSize>;  // [n][m]
  std::string name_;
  double epoch_year_ = 0.0;
  int degree_ = 0;
  Table g_{}, h_{}, g_dot_{}, h_dot_{};  // [nT], [nT/year]
};

}  // namespace geste::earth
