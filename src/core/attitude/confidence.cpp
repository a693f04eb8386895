#include "core/attitude/confidence.h"

#include <cmath>

namespace geste::attitude {

bool ConfidenceOptions::isValid(std::string* why) const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (positive(moving_threshold_mps2) && positive(field_norm_threshold) &&
      positive(dip_threshold_deg)) {
    return true;
  }
  if (why) {
    *why = "the moving (m/s²), field norm and dip (deg) thresholds must be finite and > 0";
  }
  return false;
}

ConfidenceAssessor::ConfidenceAssessor(const AttitudeReferences& references,
                                       const ConfidenceOptions& options)
    : options_(options),
      gravity_norm_mps2_(references.gravity_earth_mps2.norm()),
      field_norm_(references.field_earth_unit.norm()),
      dip_reference_deg_(references.dipAngleDeg()) {}

SampleQuality ConfidenceAssessor::assess(const Vec3& g, const Vec3& h) const {
  SampleQuality q;
  q.gravity_norm_error_mps2 = g.norm() - gravity_norm_mps2_;
  q.field_norm_error = h.norm() - field_norm_;
  // atan2(|G×H|, G·H) rather than acos of the normalised dot product: acos loses half the
  // digits near 0° and 180°, where the dip of a +B sensor at high inclination lives.
  q.dip_error_deg = std::atan2(g.cross(h).norm(), g.dot(h)) * kDegPerRad - dip_reference_deg_;
  // !(|x| <= limit) so that a NaN sample is flagged, never passed as trustworthy.
  q.moving = !(std::abs(q.gravity_norm_error_mps2) <= options_.moving_threshold_mps2);
  q.disturbed = !(std::abs(q.field_norm_error) <= options_.field_norm_threshold) ||
                !(std::abs(q.dip_error_deg) <= options_.dip_threshold_deg);
  return q;
}

SampleQuality assessSample(const Vec3& g, const Vec3& h, const AttitudeReferences& references,
                           const ConfidenceOptions& options) {
  return ConfidenceAssessor(references, options).assess(g, h);
}

}  // namespace geste::attitude
