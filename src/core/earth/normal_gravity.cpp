#include "core/earth/normal_gravity.h"

#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <limits>

namespace geste::earth {

double normalGravity_mps2(double latitude_deg, double height_m) {
  if (!std::isfinite(latitude_deg) || !std::isfinite(height_m) || latitude_deg < -90.0 ||
      latitude_deg > 90.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // GeographicLib's WGS84() is a function-local static: built once, thread-safe.
  double north_mps2 = 0.0, up_mps2 = 0.0;
  GeographicLib::NormalGravity::WGS84().Gravity(latitude_deg, height_m, north_mps2, up_mps2);
  return std::hypot(north_mps2, up_mps2);
}

}  // namespace geste::earth
