#pragma once
// How far one (G, H) sample is from what a sensor at rest in an undisturbed field sees:
// |G| = |Gt|, |H| = |Ht| and the angle between them equal to the angle between Gt and Ht.
// The reference dip is derived from the reference vectors, never hard-coded, so it is right
// for either polarity (26° for the medallion's −B in Paris, 154° for a +B sensor).
//
// What the flags can and cannot see: "moving" catches accelerations that change |G|; an
// acceleration perpendicular to gravity changes |G| only to second order (a 1 m/s² sideways
// push: 0.05 m/s²) and a rotation at constant speed not at all. "disturbed" catches metal and
// soft iron that change the field's norm or its angle to the vertical; a field merely turned
// about the vertical (a heading error) is invisible to any single-sample check.

#include <string>

#include "core/attitude/references.h"
#include "core/common/math_types.h"

namespace geste::attitude {

struct ConfidenceOptions {
  // |(|G| − |Gt|)| above which the sample is "moving" [m/s²]. The report's noise on |G| is
  // σ ≈ 0.02 m/s² (0.7 mV at Vcc/S ≈ 0.036 V per m/s²): 0.25 is 12σ, leaves room for the
  // ~1–2 % scale error of a calibration (report's repeatability), and bounds the tilt error an
  // unflagged acceleration along gravity can cause to atan(0.25/9.81) ≈ 1.5°.
  double moving_threshold_mps2 = 0.25;
  // |(|H| − |Ht|)| above which the field is "disturbed" [field unit, |Ht| = 1 normally]. The
  // noise is σ ≈ 0.0012; a good calibration leaves ~1–2 %; metal close by gives tens of %.
  double field_norm_threshold = 0.10;
  // |dip − dip_ref| above which the field is "disturbed" [deg]. The per-sample dip noise is
  // √(2.0e-3² + 1.2e-3²) rad ≈ 0.13°; 3° also tolerates a calibration's axis errors and the
  // report's 64° being a few tenths off the site's real inclination.
  double dip_threshold_deg = 3.0;

  bool isValid(std::string* why) const;  // all finite and > 0
};

struct SampleQuality {
  double gravity_norm_error_mps2 = 0.0;  // |G| − |Gt| [m/s²]
  double field_norm_error = 0.0;         // |H| − |Ht| [field unit]
  double dip_error_deg = 0.0;            // angle(G, H) − angle(Gt, Ht) [deg]
  bool moving = false;     // |gravity_norm_error_mps2| > moving_threshold_mps2 (or not finite)
  bool disturbed = false;  // field norm or dip beyond its threshold (or not finite)

  bool trustworthy() const { return !moving && !disturbed; }
};

// Precomputes |Gt|, |Ht| and the reference dip once; assess() is allocation-free.
class ConfidenceAssessor {
 public:
  ConfidenceAssessor(const AttitudeReferences& references, const ConfidenceOptions& options);
  SampleQuality assess(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit) const;

 private:
  ConfidenceOptions options_;
  double gravity_norm_mps2_ = 0.0;
  double field_norm_ = 0.0;
  double dip_reference_deg_ = 0.0;
};

// One-shot form of ConfidenceAssessor::assess.
SampleQuality assessSample(const Vec3& acc_sensor_mps2, const Vec3& field_sensor_unit,
                           const AttitudeReferences& references,
                           const ConfidenceOptions& options = {});

}  // namespace geste::attitude
