#include "core/model/sensor_profile.h"

#include <cmath>

namespace geste {

SensorProfile SensorProfile::medallion() {
  SensorProfile p;
  p.name = "medallion";
  return p;
}

SensorProfile SensorProfile::generic() {
  SensorProfile p;
  p.name = "generic";
  p.ratiometric = false;
  p.nominal_vcc_V = 1.0;
  p.accel_range_mps2 = 16.0 * kSeedGravity_mps2;
  p.field_range_gauss = 8.0;
  // A digital sensor has no analog chain: noise is in its own units and unknown here.
  p.accel_noise_V = 0.0;
  p.field_noise_V = 0.0;
  p.vcc_noise_V = 0.0;
  p.adc_range_V = 0.0;
  p.adc_bits = 0;
  p.field_polarity = FieldPolarity::kPlusB;
  return p;
}

Result<SensorProfile> SensorProfile::byName(std::string_view name) {
  if (name == "medallion") return medallion();
  if (name == "generic") return generic();
  return Error::usage("unknown sensor profile '" + std::string(name) +
                      "'; expected medallion or generic");
}

Vec3 SensorProfile::referenceFieldNWU(double inclination_deg) const {
  const double i = inclination_deg * kRadPerDeg;
  const Vec3 plus_b(std::cos(i), 0.0, -std::sin(i));  // +B: north and down for I > 0
  return field_polarity == FieldPolarity::kPlusB ? plus_b : Vec3(-plus_b);
}

}  // namespace geste
