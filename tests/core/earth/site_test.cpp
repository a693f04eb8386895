#include "core/earth/site.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/earth/normal_gravity.h"

namespace geste::earth {
namespace {

const std::string kShippedCof = std::string(GESTE_SOURCE_DATA_DIR) + "/wmm/WMM2025.COF";

MagneticModel shippedModel() {
  auto model = MagneticModel::readCof(kShippedCof);
  EXPECT_TRUE(model.ok()) << model.error().toString();
  return model.ok() ? *model : MagneticModel{};
}

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

TEST(Site, SeedReferencesGiveTheReportsVectorsForBothPolarities) {
  const Site site = Site::fromReferences(EarthReferences{});
  const double i = 64.0 * kPi / 180.0;
  expectNear(site.gravityNWU(), Vec3(0, 0, 9.81), 1e-15);
  // docs/method.md §2: the medallion reports -B, Ht = (-cos 64°, 0, sin 64°).
  expectNear(site.referenceFieldNWU(SensorProfile::medallion()),
             Vec3(-std::cos(i), 0, std::sin(i)), 1e-15);
  // docs/cli.md, --profile generic: +B, Ht = (cos I, 0, -sin I).
  expectNear(site.referenceFieldNWU(SensorProfile::generic()), Vec3(std::cos(i), 0, -std::sin(i)),
             1e-15);
  EXPECT_FALSE(site.spec());
  EXPECT_FALSE(site.references().from_model);
}

TEST(Site, TrueNorthTurnsTheFieldByTheDeclination) {
  EarthReferences refs;
  refs.inclination_deg = 60.0;
  refs.declination_deg = 10.0;  // magnetic north 10° east of true north
  const double i = 60.0 * kPi / 180.0, d = 10.0 * kPi / 180.0;
  const Vec3 plus_b = fieldReferenceNWU(refs, SensorProfile::generic(), NorthReference::kTrue);
  // +B points north-east-down: its east component is -y in NWU.
  expectNear(plus_b, Vec3(std::cos(i) * std::cos(d), -std::cos(i) * std::sin(d), -std::sin(i)),
             1e-15);
  EXPECT_NEAR(std::atan2(-plus_b.y(), plus_b.x()), d, 1e-15);  // bearing of the field = D
  expectNear(fieldReferenceNWU(refs, SensorProfile::medallion(), NorthReference::kTrue), -plus_b,
             1e-15);
  // Magnetic north ignores the declination.
  expectNear(fieldReferenceNWU(refs, SensorProfile::generic(), NorthReference::kMagnetic),
             Vec3(std::cos(i), 0, -std::sin(i)), 1e-15);
  // For any D the field keeps unit norm and its dip.
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> deg(-180.0, 180.0), dip(-90.0, 90.0);
  for (int trial = 0; trial < 100; ++trial) {
    refs.declination_deg = deg(prng);
    refs.inclination_deg = dip(prng);
    const Vec3 h = fieldReferenceNWU(refs, SensorProfile::generic(), NorthReference::kTrue);
    EXPECT_NEAR(h.norm(), 1.0, 1e-15);
    EXPECT_NEAR(-std::asin(h.z()) * 180.0 / kPi, refs.inclination_deg, 1e-9);
    if (std::abs(refs.inclination_deg) < 89.0) {
      EXPECT_NEAR(std::atan2(-h.y(), h.x()) * 180.0 / kPi, refs.declination_deg, 1e-9);
    }
  }
}

TEST(Site, AtAPlaceUsesNormalGravityAndTheModel) {
  const MagneticModel model = shippedModel();
  SiteSpec paris{48.8566, 2.3522, 35.0, 2026.25};
  auto site = Site::at(paris, model);
  ASSERT_TRUE(site.ok()) << site.error().toString();
  auto field = model.evaluate(paris.point(), 2026.25);
  ASSERT_TRUE(field.ok());
  const EarthReferences& r = site->references();
  EXPECT_EQ(r.gravity_mps2, normalGravity_mps2(48.8566, 35.0));
  EXPECT_EQ(r.inclination_deg, field->field.inclination_deg);
  EXPECT_EQ(r.declination_deg, field->field.declination_deg);
  EXPECT_EQ(r.total_intensity_nT, field->field.total_nT);
  EXPECT_TRUE(r.from_model);
  // Paris: g ≈ 9.809 m/s², I ≈ 64-65°, D ≈ 1-3° east (sanity, not the oracle).
  EXPECT_NEAR(r.gravity_mps2, 9.809, 0.001);
  EXPECT_NEAR(r.inclination_deg, 64.5, 1.0);
  EXPECT_GT(r.declination_deg, 0.0);
  const double i = r.inclination_deg * kPi / 180.0;
  expectNear(site->referenceFieldNWU(SensorProfile::medallion()),
             Vec3(-std::cos(i), 0, std::sin(i)), 1e-15);
  // With true north the medallion's Ht is the NED field, normalised, negated, in NWU.
  const MagneticElements& e = field->field;
  expectNear(site->referenceFieldNWU(SensorProfile::medallion(), NorthReference::kTrue),
             -Vec3(e.north_nT, -e.east_nT, -e.down_nT) / e.total_nT, 1e-12);
  ASSERT_TRUE(site->spec() && site->spec()->decimal_year);
  EXPECT_EQ(*site->spec()->decimal_year, 2026.25);
  // Without a date, today (UTC) is used; outside 2025-2030 that date is refused.
  paris.decimal_year.reset();
  auto today = Site::at(paris, model);
  if (today.ok()) {
    ASSERT_TRUE(today->spec()->decimal_year);
    EXPECT_GE(*today->spec()->decimal_year, 2025.0);
  } else {
    EXPECT_NE(today.error().message.find("is outside it"), std::string::npos);
  }
  paris.decimal_year = 2031.0;
  EXPECT_FALSE(Site::at(paris, model).ok());
}

TEST(Site, ParsesSiteSpecs) {
  auto a = parseSiteSpec("48.8566,2.3522");
  ASSERT_TRUE(a.ok()) << a.error().toString();
  EXPECT_EQ(a->latitude_deg, 48.8566);
  EXPECT_EQ(a->longitude_deg, 2.3522);
  EXPECT_EQ(a->height_m, 0.0);
  EXPECT_FALSE(a->decimal_year);
  auto b = parseSiteSpec(" -33.9 , 18.4 , 35.5 , 2028-12-31 ");
  ASSERT_TRUE(b.ok()) << b.error().toString();
  EXPECT_EQ(b->latitude_deg, -33.9);
  EXPECT_EQ(b->height_m, 35.5);
  ASSERT_TRUE(b->decimal_year);
  EXPECT_EQ(*b->decimal_year, 2028.0 + 365.0 / 366.0);
  auto c = parseSiteSpec("0,240,+100,2027.5");
  ASSERT_TRUE(c.ok()) << c.error().toString();
  EXPECT_EQ(c->longitude_deg, 240.0);
  EXPECT_EQ(c->height_m, 100.0);
  EXPECT_EQ(*c->decimal_year, 2027.5);
}

TEST(Site, RefusesBadSiteSpecsNamingTheItem) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"48.8566", "{site}: expected LAT,LON[,ALT_M[,YYYY-MM-DD]] (e.g. "
                  "48.8566,2.3522,35,2026-03-15; decimal points, commas between items), found 1 "
                  "item in \"48.8566\""},
      {"1,2,3,2026-01-01,5", nullptr},
      {"abc,2", "{site}: item 1 (latitude): expected a number of degrees, found \"abc\""},
      {"95,2", "{site}: item 1 (latitude): expected degrees from -90 to 90, found \"95\""},
      {"48,400", "{site}: item 2 (longitude): expected degrees from -360 to 360, found \"400\""},
      {"48,,0", "{site}: item 2 (longitude): expected a number of degrees, found nothing"},
      {"48,2,x", "{site}: item 3 (height): expected a number of metres, found \"x\""},
      {"48,2,2e6", "{site}: item 3 (height): expected metres above the WGS 84 ellipsoid, from "
                   "-1000 to 850000 (the magnetic model's range), found \"2e6\""},
      {"48,2,0,2026-13-01", "{site}: item 4 (date): expected a calendar date that exists, "
                            "found \"2026-13-01\""},
      {"48,2,0,tomorrow", "{site}: item 4 (date): expected a date YYYY-MM-DD (e.g. 2026-03-15) "
                          "or a decimal year (e.g. 2027.5), found \"tomorrow\""},
      {"nan,2", "{site}: item 1 (latitude): expected a number of degrees, found \"nan\""},
      {"48,inf", "{site}: item 2 (longitude): expected a number of degrees, found \"inf\""},
      {"", nullptr},
  };
  for (const Case& c : cases) {
    auto r = parseSiteSpec(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    if (c.message) {
      EXPECT_EQ(r.error().message, c.message);
      EXPECT_EQ(r.error().options(), std::vector<Option>{Option::kSite});
    }
  }
}

TEST(Site, ResolutionRulesOverridesAlwaysWinOverTheSite) {
  const MagneticModel model = shippedModel();
  // No site: the report's constants.
  auto seed = resolveEarthReferences(EarthReferenceOptions{}, model);
  ASSERT_TRUE(seed.ok());
  EXPECT_EQ(seed->gravity_mps2, 9.81);
  EXPECT_EQ(seed->inclination_deg, 64.0);
  EXPECT_EQ(seed->declination_deg, 0.0);
  EXPECT_FALSE(seed->from_model);
  // No site, overrides.
  EarthReferenceOptions o;
  o.gravity_mps2 = 9.8;
  o.inclination_deg = 60.0;
  auto plain = resolveEarthReferences(o, model);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->gravity_mps2, 9.8);
  EXPECT_EQ(plain->inclination_deg, 60.0);
  // A site alone: the site's values.
  const SiteSpec paris{48.8566, 2.3522, 35.0, 2026.0};
  auto site = Site::at(paris, model);
  ASSERT_TRUE(site.ok());
  EarthReferenceOptions with_site;
  with_site.site = paris;
  auto from_site = resolveEarthReferences(with_site, model);
  ASSERT_TRUE(from_site.ok());
  EXPECT_EQ(from_site->gravity_mps2, site->references().gravity_mps2);
  EXPECT_EQ(from_site->inclination_deg, site->references().inclination_deg);
  EXPECT_TRUE(from_site->from_model);
  // A site and --inclination: the inclination is the user's, the declination still the site's.
  with_site.inclination_deg = 63.0;
  auto mixed = resolveEarthReferences(with_site, model);
  ASSERT_TRUE(mixed.ok());
  EXPECT_EQ(mixed->inclination_deg, 63.0);
  EXPECT_EQ(mixed->gravity_mps2, site->references().gravity_mps2);
  EXPECT_EQ(mixed->declination_deg, site->references().declination_deg);
  EXPECT_EQ(mixed->total_intensity_nT, site->references().total_intensity_nT);
  // And --gravity.
  with_site.gravity_mps2 = 9.81;
  auto both = resolveEarthReferences(with_site, model);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->gravity_mps2, 9.81);
  EXPECT_EQ(both->inclination_deg, 63.0);
  // The overload that loads the shipped model gives the same answer.
  auto shipped = resolveEarthReferences(with_site);
  ASSERT_TRUE(shipped.ok()) << shipped.error().toString();
  EXPECT_EQ(shipped->declination_deg, both->declination_deg);
}

TEST(Site, ResolutionRefusesInvalidOptions) {
  const MagneticModel model = shippedModel();
  EarthReferenceOptions o;
  o.gravity_mps2 = -9.81;
  auto r = resolveEarthReferences(o, model);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(r.error().message, "gravity: expected a positive number of m/s², found -9.81");
  o = {};
  o.inclination_deg = 95.0;
  EXPECT_FALSE(resolveEarthReferences(o, model).ok());
  o = {};
  o.site = SiteSpec{100.0, 0.0, 0.0, 2026.0};
  auto bad_site = resolveEarthReferences(o, model);
  ASSERT_FALSE(bad_site.ok());
  EXPECT_EQ(bad_site.error().message,
            "site: latitude: expected degrees from -90 to 90, found 100");
  // A date the model does not cover is an input error (exit status 1), not a usage error.
  o.site = SiteSpec{48.0, 2.0, 0.0, 2024.5};
  auto old = resolveEarthReferences(o, model);
  ASSERT_FALSE(old.ok());
  EXPECT_EQ(old.error().kind, ErrorKind::kInput);
}

}  // namespace
}  // namespace geste::earth
