#pragma once
// What a kind of sensor is: how its channels are read (ratiometric voltages or physical
// readings), its ranges and noise, and the polarity of its magnetometer.

#include <string>
#include <string_view>

#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste {

enum class FieldPolarity {
  kMinusB,  // the medallion: channels report -B (docs/method.md §2), Ht = (-cos I, 0, sin I)
  kPlusB,   // a standard magnetometer: +B, Ht = (cos I, 0, -sin I) in NWU
};

struct SensorProfile {
  std::string name;                 // "medallion" | "generic"
  bool ratiometric = true;          // channels are voltages converted through Eq. 3
  double nominal_vcc_V = 5.0;       // supply used when no Vcc channel is logged [V]
  double accel_range_mps2 = 6.0 * kSeedGravity_mps2;  // full scale, ± [m/s²]
  double field_range_gauss = 6.0;   // magnetometer full scale, ± [gauss]
  double accel_noise_V = 0.7e-3;    // static output noise σ, accelerometer channels [V]
  double field_noise_V = 1.0e-3;    // static output noise σ, magnetometer channels [V]
  double vcc_noise_V = 0.2e-3;      // supply noise σ [V]
  double bandwidth_hz = 200.0;      // analog output bandwidth [Hz]
  double adc_range_V = 10.0;        // acquisition input range ± [V] (NI USB-6259, RSE)
  int adc_bits = 16;                // acquisition resolution [bits]
  FieldPolarity field_polarity = FieldPolarity::kMinusB;

  // The LETI medallion of the report: LIS3L02AQ (±6 g) + HMC1023, read by an NI USB-6259.
  static SensorProfile medallion();
  // A digital IMU whose readings are already physical (Vcc ≡ 1, +B field).
  static SensorProfile generic();
  // "medallion" or "generic"; an Error naming the known profiles otherwise.
  static Result<SensorProfile> byName(std::string_view name);

  // The normalised earth field as this sensor reports it, in NWU, for a magnetic
  // inclination [deg] (positive when the field points down, as in Paris: 64°).
  Vec3 referenceFieldNWU(double inclination_deg) const;
};

}  // namespace geste
