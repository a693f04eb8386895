#pragma once
// WGS 84 normal gravity: the magnitude of gravity (attraction + centrifugal) of the reference
// ellipsoid, the value an accelerometer at rest reads on a level, mass-free Earth.

namespace geste::earth {

// |gamma| at geodetic latitude [deg] and height above the WGS 84 ellipsoid [m] [m/s²].
// On the ellipsoid this is Somigliana's formula (9.7803253359 at the equator, 9.8321849378 at
// the poles); above or below it, the exact closed form of the normal field (GeographicLib's
// NormalGravity), not the linear free-air correction -3.086e-6 m/s² per metre, which is off
// by ~1e-6 m/s² at 1 km. Latitude outside [-90, 90] or non-finite input gives NaN.
double normalGravity_mps2(double latitude_deg, double height_m);

}  // namespace geste::earth
