#pragma once
// The WGS 84 ellipsoid (NIMA TR8350.2, table 3.1), shared by the magnetic model's geodetic ->
// geocentric conversion. Normal gravity takes the same constants from GeographicLib.

namespace geste::earth {

inline constexpr double kWgs84A_m = 6378137.0;              // semi-major axis [m]
inline constexpr double kWgs84F = 1.0 / 298.257223563;       // flattening
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  // first eccentricity squared

}  // namespace geste::earth
