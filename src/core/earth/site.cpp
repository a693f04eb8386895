#include "core/earth/site.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/earth/decimal_year.h"
#include "core/earth/model_files.h"
#include "core/earth/normal_gravity.h"

namespace geste::earth {
namespace {

constexpr std::string_view kSiteForm =
    "LAT,LON[,ALT_M[,YYYY-MM-DD]] (e.g. 48.8566,2.3522,35,2026-03-15; decimal points, "
    "commas between items)";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool parseFinite(std::string_view text, double* out) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, *out);
  return ec == std::errc() && end == last && std::isfinite(*out);
}

std::string formatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

// The range checks shared by SiteSpec::isValid and parseSiteSpec; "" when fine.
std::string latitudeProblem(double v) {
  return std::isfinite(v) && v >= -90.0 && v <= 90.0 ? "" : "expected degrees from -90 to 90";
}
std::string longitudeProblem(double v) {
  return std::isfinite(v) && v >= -360.0 && v <= 360.0 ? "" : "expected degrees from -360 to 360";
}
std::string heightProblem(double v) {
  return std::isfinite(v) && v >= MagneticModel::kMinHeight_m && v <= MagneticModel::kMaxHeight_m
             ? ""
             : "expected metres above the WGS 84 ellipsoid, from -1000 to 850000 (the "
               "magnetic model's range)";
}

Result<EarthReferences> resolve(const EarthReferenceOptions& options, const MagneticModel* model) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  EarthReferences references;  // the report's constants
  if (options.site) {
    auto site = Site::at(*options.site, *model);
    if (!site) return site.error();
    references = site->references();
  }
  if (options.gravity_mps2) references.gravity_mps2 = *options.gravity_mps2;
  if (options.inclination_deg) references.inclination_deg = *options.inclination_deg;
  return references;
}

}  // namespace

bool SiteSpec::isValid(std::string* why) const {
  std::string problem;
  if (!(problem = latitudeProblem(latitude_deg)).empty()) {
    problem = "latitude: " + problem + ", found " + formatNumber(latitude_deg);
  } else if (!(problem = longitudeProblem(longitude_deg)).empty()) {
    problem = "longitude: " + problem + ", found " + formatNumber(longitude_deg);
  } else if (!(problem = heightProblem(height_m)).empty()) {
    problem = "height: " + problem + ", found " + formatNumber(height_m);
  } else if (decimal_year && !std::isfinite(*decimal_year)) {
    problem = "date: expected a finite decimal year";
  }
  if (!problem.empty() && why) *why = problem;
  return problem.empty();
}

Result<SiteSpec> parseSiteSpec(std::string_view text) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(trim(text.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (items.size() < 2 || items.size() > 4) {
    return Error::usage("{site}: expected " + std::string(kSiteForm) + ", found " +
                        std::to_string(items.size()) + (items.size() == 1 ? " item" : " items") +
                        " in " + quoteFound(text));
  }
  static constexpr const char* kNames[] = {"latitude", "longitude", "height", "date"};
  auto itemError = [&](std::size_t i, const std::string& expected) {
    return Error::usage("{site}: item " + std::to_string(i + 1) + " (" + kNames[i] +
                        "): " + expected + ", found " + quoteFound(items[i]));
  };
  SiteSpec spec;
  double* numbers[] = {&spec.latitude_deg, &spec.longitude_deg, &spec.height_m};
  std::string (*checks[])(double) = {latitudeProblem, longitudeProblem, heightProblem};
  for (std::size_t i = 0; i < std::min<std::size_t>(items.size(), 3); ++i) {
    if (!parseFinite(items[i], numbers[i])) {
      return itemError(i, i == 2 ? "expected a number of metres" : "expected a number of degrees");
    }
    if (const std::string problem = checks[i](*numbers[i]); !problem.empty()) {
      return itemError(i, problem);
    }
  }
  if (items.size() == 4) {
    auto year = parseDecimalYear(items[3]);
    if (!year) {
      std::string message = year.error().message;
      // parseDecimalYear's message ends with its own "found ..."; keep the item prefix only.
      if (auto p = message.rfind(", found "); p != std::string::npos) message.resize(p);
      return itemError(3, message);
    }
    spec.decimal_year = *year;
  }
  return spec;
}

bool EarthReferenceOptions::isValid(std::string* why) const {
  std::string problem;
  if (site && !site->isValid(&problem)) {
    problem = "site: " + problem;
  } else if (gravity_mps2 && !(std::isfinite(*gravity_mps2) && *gravity_mps2 > 0.0)) {
    problem = "gravity: expected a positive number of m/s², found " + formatNumber(*gravity_mps2);
  } else if (inclination_deg &&
             !(std::isfinite(*inclination_deg) && std::abs(*inclination_deg) <= 90.0)) {
    problem = "inclination: expected degrees from -90 to 90, found " +
              formatNumber(*inclination_deg);
  }
  if (!problem.empty() && why) *why = problem;
  return problem.empty();
}

Result<EarthReferences> resolveEarthReferences(const EarthReferenceOptions& options,
                                               const MagneticModel& model) {
  return resolve(options, &model);
}

Result<EarthReferences> resolveEarthReferences(const EarthReferenceOptions& options) {
  if (!options.site) return resolve(options, nullptr);
  auto model = loadShippedMagneticModel();
  if (!model) return model.error();
  return resolve(options, &*model);
}

Vec3 gravityReferenceNWU(const EarthReferences& references) {
  return Vec3(0.0, 0.0, references.gravity_mps2);
}

Vec3 fieldReferenceNWU(const EarthReferences& references, const SensorProfile& profile,
                       NorthReference north) {
  const Vec3 magnetic = profile.referenceFieldNWU(references.inclination_deg);
  if (north == NorthReference::kMagnetic) return magnetic;
  // Magnetic north lies D east of true north; east is -y in NWU, so the horizontal field is
  // turned by -D about z (a rotation of the vector, not of the frame).
  const double d = references.declination_deg * kRadPerDeg;
  const double c = std::cos(d), s = std::sin(d);
  return Vec3(c * magnetic.x() + s * magnetic.y(), -s * magnetic.x() + c * magnetic.y(),
              magnetic.z());
}

Result<Site> Site::at(const SiteSpec& spec, const MagneticModel& model) {
  std::string why;
  if (!spec.isValid(&why)) return Error::usage("site: " + why);
  Site site;
  site.spec_ = spec;
  if (!site.spec_->decimal_year) site.spec_->decimal_year = todayDecimalYearUtc();
  auto field = model.evaluate(spec.point(), *site.spec_->decimal_year);
  if (!field) return field.error();
  site.field_ = *field;
  site.references_.gravity_mps2 = normalGravity_mps2(spec.latitude_deg, spec.height_m);
  site.references_.inclination_deg = field->field.inclination_deg;
  site.references_.declination_deg = field->field.declination_deg;
  site.references_.total_intensity_nT = field->field.total_nT;
  site.references_.from_model = true;
  return site;
}

Site Site::fromReferences(const EarthReferences& references) {
  Site site;
  site.references_ = references;
  return site;
}

}  // namespace geste::earth
