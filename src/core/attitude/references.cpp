#include "core/attitude/references.h"

#include <cmath>

#include "core/attitude/rotation.h"

namespace geste::attitude {

AttitudeReferences AttitudeReferences::fromSite(double gravity_mps2, double inclination_deg,
                                                FieldPolarity polarity,
                                                double declination_deg) {
  double si, ci, sd, cd;
  sinCosDeg(inclination_deg, &si, &ci);
  sinCosDeg(declination_deg, &sd, &cd);
  const Vec3 plus_b(ci * cd, -ci * sd, -si);
  AttitudeReferences r;
  r.gravity_earth_mps2 = Vec3(0.0, 0.0, gravity_mps2);
  r.field_earth_unit = polarity == FieldPolarity::kPlusB ? plus_b : Vec3(-plus_b);
  return r;
}

AttitudeReferences AttitudeReferences::reportDefaults() {
  return fromSite(kSeedGravity_mps2, kSeedInclination_deg, FieldPolarity::kMinusB);
}

Vec3 AttitudeReferences::reportFieldEarthUnit() {
  double si, ci;
  sinCosDeg(kSeedInclination_deg, &si, &ci);
  return Vec3(-ci, 0.0, si);
}

bool AttitudeReferences::isValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!gravity_earth_mps2.allFinite() || !field_earth_unit.allFinite()) {
    return fail("the reference gravity and field must be finite");
  }
  const double g = gravity_earth_mps2.norm();
  const double h = field_earth_unit.norm();
  if (!(g > 0.0)) return fail("the reference gravity must not be zero");
  if (!(h > 0.0)) return fail("the reference field must not be zero");
  const double sine = gravity_earth_mps2.cross(field_earth_unit).norm() / (g * h);
  if (sine < std::sin(1.0 * kRadPerDeg)) {
    return fail("the reference field is within 1° of the vertical: the heading is undefined");
  }
  return true;
}

double AttitudeReferences::dipAngleDeg() const {
  return std::atan2(gravity_earth_mps2.cross(field_earth_unit).norm(),
                    gravity_earth_mps2.dot(field_earth_unit)) *
         kDegPerRad;
}

}  // namespace geste::attitude
