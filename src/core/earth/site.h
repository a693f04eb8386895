#pragma once
// The Earth references of a measurement site: gravity Gt and the normalised field Ht in the
// earth frame (x north, y west, z up: NWU), as docs/method.md §2 uses them.
//
// The references come from a place and a date (WGS 84 normal gravity, the WMM2025 field) or
// are given explicitly (--gravity, --inclination; the report's 9.81 m/s² and 64° by default).
// Yaw is relative to magnetic north unless true north is asked for: then Ht is turned by the
// declination about z, so the same attitude code gives yaw from true north.

#include <optional>
#include <string>
#include <string_view>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/earth/magnetic_model.h"
#include "core/model/sensor_profile.h"

namespace geste::earth {

// A place and date, as `--site LAT,LON[,ALT_M[,YYYY-MM-DD]]` gives it.
struct SiteSpec {
  double latitude_deg = 0.0;   // geodetic, positive north, -90..90 [deg]
  double longitude_deg = 0.0;  // positive east, -360..360 [deg]
  double height_m = 0.0;       // above the WGS 84 ellipsoid (not sea level) [m]
  // Date of the field [decimal year, e.g. 2027.5]; nullopt = today (UTC) when resolved.
  std::optional<double> decimal_year;

  bool isValid(std::string* why) const;  // finite, in range
  GeodeticPoint point() const { return {latitude_deg, longitude_deg, height_m}; }
};

// Parses "LAT,LON[,ALT_M[,DATE]]": degrees, degrees, metres above the ellipsoid, and a date
// YYYY-MM-DD or a decimal year. Spaces around items are allowed. A usage Error names the
// item ("--site: item 2 (longitude): expected ...").
Result<SiteSpec> parseSiteSpec(std::string_view text);

enum class NorthReference {
  kMagnetic,  // x of the earth frame is magnetic north (the default; no model needed)
  kTrue,      // x is true (geographic) north: Ht is turned by the declination
};

struct EarthReferences {
  double gravity_mps2 = kSeedGravity_mps2;        // |Gt| [m/s²]
  double inclination_deg = kSeedInclination_deg;  // field dip below horizontal [deg]
  double declination_deg = 0.0;    // magnetic north east of true north [deg]; 0 without a site
  double total_intensity_nT = 0.0;  // |B| [nT]; 0 = unknown (no site given)
  bool from_model = false;          // declination and intensity come from the magnetic model
};

// What a command line (or the GUI's site panel) asks for.
struct EarthReferenceOptions {
  std::optional<SiteSpec> site;            // --site; nullopt = the report's constants
  std::optional<double> gravity_mps2;      // --gravity [m/s²]: always wins over the site
  std::optional<double> inclination_deg;   // --inclination [deg]: always wins over the site

  bool isValid(std::string* why) const;    // site valid, gravity > 0, |inclination| <= 90
};

// The rule of docs/cli.md: --inclination and --gravity always win over --site; without a
// site the defaults are the report's 9.81 m/s² and 64°. The site's declination and intensity
// are kept even when its inclination is overridden.
Result<EarthReferences> resolveEarthReferences(const EarthReferenceOptions& options,
                                               const MagneticModel& model);
// The same, loading the shipped model (model_files.h) only when a site is given.
Result<EarthReferences> resolveEarthReferences(const EarthReferenceOptions& options);

// Gt: the specific force an accelerometer at rest reads, (0, 0, g) in NWU.
Vec3 gravityReferenceNWU(const EarthReferences& references);
// Ht: the unit field as `profile`'s magnetometer reports it (polarity from the profile:
// the medallion gives (-cos I, 0, sin I) with magnetic north).
Vec3 fieldReferenceNWU(const EarthReferences& references, const SensorProfile& profile,
                       NorthReference north = NorthReference::kMagnetic);

// A site with its references resolved: what attitude and dynamic code take.
class Site {
 public:
  // Normal gravity and the model's field at the place and date (today, UTC, if none).
  static Result<Site> at(const SiteSpec& spec, const MagneticModel& model);
  // Explicit references, no place (declination 0 unless given).
  static Site fromReferences(const EarthReferences& references);

  const EarthReferences& references() const { return references_; }
  // The place and date used (nullopt for explicit references); its decimal_year is set.
  const std::optional<SiteSpec>& spec() const { return spec_; }
  // The model's full answer at the site (nullopt for explicit references).
  const std::optional<MagneticFieldAt>& magneticField() const { return field_; }

  Vec3 gravityNWU() const { return gravityReferenceNWU(references_); }
  Vec3 referenceFieldNWU(const SensorProfile& profile,
                         NorthReference north = NorthReference::kMagnetic) const {
    return fieldReferenceNWU(references_, profile, north);
  }

 private:
  EarthReferences references_;
  std::optional<SiteSpec> spec_;
  std::optional<MagneticFieldAt> field_;
};

}  // namespace geste::earth
