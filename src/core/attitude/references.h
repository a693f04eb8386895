#pragma once
// The earth-frame reference vectors the attitude is solved against: Gt (gravity as the
// accelerometer sees it at rest) and Ht (the earth field as *this sensor* reports it), both in
// NWU. Everything the site and the sensor's polarity decide is here, so the solvers never
// hard-code 64°, 9.81 or a sign.

#include <Eigen/Geometry>  // cross products on Vec3, everywhere in this module
#include <string>

#include "core/common/math_types.h"
#include "core/model/sensor_profile.h"

namespace geste::attitude {

struct AttitudeReferences {
  // Gt: specific force at rest, NWU [m/s²]; the report's (0, 0, 9.81).
  Vec3 gravity_earth_mps2 = Vec3(0.0, 0.0, kSeedGravity_mps2);
  // Ht: the field as the sensor reports it, NWU [field unit, normally |Ht| = 1]; the report's
  // medallion in Paris: (−cos 64°, 0, sin 64°).
  Vec3 field_earth_unit = reportFieldEarthUnit();

  // g [m/s²], inclination I [deg, positive when the field points down], declination D
  // [deg, positive east; 0 makes x magnetic north], the sensor's polarity. The field is
  // normalised (|Ht| = 1): +B = (cos I cos D, −cos I sin D, −sin I) in NWU, −B its opposite.
  static AttitudeReferences fromSite(double gravity_mps2, double inclination_deg,
                                     FieldPolarity polarity, double declination_deg = 0.0);
  // The report's constants: 9.81 m/s², 64°, the medallion's −B polarity.
  static AttitudeReferences reportDefaults();

  // Finite, non-zero vectors at least 1° from parallel (a site at a magnetic pole has no
  // usable heading), with the reason in *why.
  bool isValid(std::string* why) const;

  // Angle between Gt and Ht [deg]: the dip a sample's G and H must show. 26° for the
  // medallion in Paris (−B), 154° = 90° + 64° for a +B sensor.
  double dipAngleDeg() const;

 private:
  static Vec3 reportFieldEarthUnit();
};

}  // namespace geste::attitude
