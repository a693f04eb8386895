#include "core/earth/magnetic_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace geste::earth {
namespace {

const std::string kShippedCof = std::string(GESTE_SOURCE_DATA_DIR) + "/wmm/WMM2025.COF";
const std::string kTestValues = std::string(GESTE_TEST_DATA_DIR) + "/wmm/test_values.txt";

// One row of NOAA's WMM2025 test values (tests/data/wmm/test_values.txt, columns as its header
// describes them).
struct NoaaPoint {
  double year, height_km, lat_deg, lon_deg;
  double x, y, z, h, f, incl, decl;  // nT, deg
  double x_dot, y_dot, z_dot, h_dot, f_dot, incl_dot, decl_dot;  // nT/yr, deg/yr
};

std::vector<NoaaPoint> readNoaaPoints() {
  std::vector<NoaaPoint> points;
  std::ifstream in(kTestValues);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    NoaaPoint p{};
    std::string grid_variation;  // "NaN" near the equator: not used
    fields >> p.year >> p.height_km >> p.lat_deg >> p.lon_deg >> p.x >> p.y >> p.z >> p.h >>
        p.f >> p.incl >> p.decl >> grid_variation >> p.x_dot >> p.y_dot >> p.z_dot >> p.h_dot >>
        p.f_dot >> p.incl_dot >> p.decl_dot;
    if (fields.fail()) {
      ADD_FAILURE() << "unreadable test value line: " << line;
      continue;
    }
    points.push_back(p);
  }
  return points;
}

MagneticModel shippedModel() {
  auto model = MagneticModel::readCof(kShippedCof);
  EXPECT_TRUE(model.ok()) << model.error().toString();
  return model.ok() ? *model : MagneticModel{};
}

TEST(MagneticModel, ReadsTheShippedWmm2025) {
  const MagneticModel model = shippedModel();
  EXPECT_EQ(model.name(), "WMM2025");
  EXPECT_EQ(model.epochYear(), 2025.0);
  EXPECT_EQ(model.validUntilYear(), 2030.0);
  EXPECT_EQ(model.degree(), 12);
}

// NOAA's requirement for an implementation: 0.1 nT and 0.01° on every element. The file's
// values are rounded to those digits, so the tolerance is the rounding (half a unit) plus the
// requirement's margin; stated as 0.1 nT and 0.01°.
TEST(MagneticModel, ReproducesAllTwelveNoaaTestValues) {
  const MagneticModel model = shippedModel();
  const std::vector<NoaaPoint> points = readNoaaPoints();
  ASSERT_EQ(points.size(), 12u);
  for (const NoaaPoint& p : points) {
    SCOPED_TRACE(testing::Message() << p.year << " h=" << p.height_km << " km lat=" << p.lat_deg
                                    << " lon=" << p.lon_deg);
    auto r = model.evaluate({p.lat_deg, p.lon_deg, p.height_km * 1000.0}, p.year);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    const MagneticElements& e = r->field;
    EXPECT_NEAR(e.north_nT, p.x, 0.1);
    EXPECT_NEAR(e.east_nT, p.y, 0.1);
    EXPECT_NEAR(e.down_nT, p.z, 0.1);
    EXPECT_NEAR(e.horizontal_nT, p.h, 0.1);
    EXPECT_NEAR(e.total_nT, p.f, 0.1);
    EXPECT_NEAR(e.inclination_deg, p.incl, 0.01);
    EXPECT_NEAR(e.declination_deg, p.decl, 0.01);
  }
}

TEST(MagneticModel, ReproducesTheNoaaSecularVariation) {
  const MagneticModel model = shippedModel();
  for (const NoaaPoint& p : readNoaaPoints()) {
    SCOPED_TRACE(testing::Message() << p.year << " h=" << p.height_km << " km lat=" << p.lat_deg
                                    << " lon=" << p.lon_deg);
    auto r = model.evaluate({p.lat_deg, p.lon_deg, p.height_km * 1000.0}, p.year);
    ASSERT_TRUE(r.ok()) << r.error().toString();
    const MagneticElementRates& v = r->rates;
    EXPECT_NEAR(v.north_nT_per_year, p.x_dot, 0.1);
    EXPECT_NEAR(v.east_nT_per_year, p.y_dot, 0.1);
    EXPECT_NEAR(v.down_nT_per_year, p.z_dot, 0.1);
    EXPECT_NEAR(v.horizontal_nT_per_year, p.h_dot, 0.1);
    EXPECT_NEAR(v.total_nT_per_year, p.f_dot, 0.1);
    EXPECT_NEAR(v.inclination_deg_per_year, p.incl_dot, 0.01);
    EXPECT_NEAR(v.declination_deg_per_year, p.decl_dot, 0.01);
  }
}

TEST(MagneticModel, RefusesDatesOutsideItsValidity) {
  const MagneticModel model = shippedModel();
  const GeodeticPoint paris{48.8566, 2.3522, 35.0};
  EXPECT_TRUE(model.evaluate(paris, 2025.0).ok());
  EXPECT_TRUE(model.evaluate(paris, 2030.0).ok());
  for (double year : {2024.999, 2030.001, 2019.0, 2100.0, std::nan("")}) {
    auto r = model.evaluate(paris, year);
    ASSERT_FALSE(r.ok()) << year;
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  }
  EXPECT_EQ(model.evaluate(paris, 2031.25).error().message,
            "WMM2025 is valid from 2025 to 2030; the date 2031.25 is outside it (a newer model "
            "is needed, not an extrapolation)");
}

TEST(MagneticModel, RefusesHeightsAndLatitudesOutsideItsRange) {
  const MagneticModel model = shippedModel();
  EXPECT_FALSE(model.evaluate({0, 0, -1500.0}, 2026.0).ok());
  EXPECT_FALSE(model.evaluate({0, 0, 900e3}, 2026.0).ok());
  EXPECT_TRUE(model.evaluate({0, 0, 850e3}, 2026.0).ok());
  EXPECT_FALSE(model.evaluate({90.5, 0, 0}, 2026.0).ok());
  EXPECT_FALSE(model.evaluate({0, std::nan(""), 0}, 2026.0).ok());
}

TEST(MagneticModel, LongitudesWrapAndThePolesStayFinite) {
  const MagneticModel model = shippedModel();
  auto a = model.evaluate({-80.0, 240.0, 0.0}, 2026.0);
  auto b = model.evaluate({-80.0, -120.0, 0.0}, 2026.0);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->field.north_nT, b->field.north_nT, 1e-6);
  EXPECT_NEAR(a->field.east_nT, b->field.east_nT, 1e-6);
  for (double lat : {90.0, -90.0}) {
    auto pole = model.evaluate({lat, 30.0, 0.0}, 2026.0);
    auto near = model.evaluate({lat - std::copysign(1e-7, lat), 30.0, 0.0}, 2026.0);
    ASSERT_TRUE(pole.ok() && near.ok());
    EXPECT_TRUE(std::isfinite(pole->field.east_nT) && std::isfinite(pole->field.declination_deg));
    // The field is continuous there: 1e-7° is ~1 cm.
    EXPECT_NEAR(pole->field.north_nT, near->field.north_nT, 0.01);
    EXPECT_NEAR(pole->field.east_nT, near->field.east_nT, 0.01);
    EXPECT_NEAR(pole->field.down_nT, near->field.down_nT, 0.01);
  }
}

TEST(MagneticModel, ParsesCofTextWhateverItsSpacing) {
  // A degree-1 model with a tab-separated, differently spaced header and CRLF lines.
  const std::string cof =
      "2025.0\tWMM-TEST  01/01/2025\r\n"
      "1 0 -30000.0 0.0 10.0 0.0\r\n"
      "  1   1  -1500.0   4500.0   9.0   -20.0\r\n"
      "9999999999999999999999999999\r\n"
      "9999999999999999999999999999\r\n";
  auto model = MagneticModel::parseCof(cof, "test.cof");
  ASSERT_TRUE(model.ok()) << model.error().toString();
  EXPECT_EQ(model->name(), "WMMTEST");
  EXPECT_EQ(model->degree(), 1);
  // By hand, on the equator at lon 0 (geocentric = geodetic, r = 6378137 m, P10 = 0,
  // dP10 = 1, P11 = 1, dP11 = 0): X = -g10 (a/r)^3, Y = -h11 (a/r)^3, Z = -2 g11 (a/r)^3.
  auto r = model->evaluate({0.0, 0.0, 0.0}, 2025.0);
  ASSERT_TRUE(r.ok());
  const double ratio3 = std::pow(6371200.0 / 6378137.0, 3);
  EXPECT_NEAR(r->field.north_nT, 30000.0 * ratio3, 1e-6);
  EXPECT_NEAR(r->field.east_nT, -4500.0 * ratio3, 1e-6);
  EXPECT_NEAR(r->field.down_nT, 3000.0 * ratio3, 1e-6);
}

TEST(MagneticModel, RefusesMalformedCofFilesWithTheirPosition) {
  const std::string header = "2025.0 WMM-2025 11/13/2024\n";
  const std::string end = "999999999999\n999999999999\n";
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", "test.cof: expected a COF header line \"EPOCH NAME DATE\", found an empty file"},
      {"WMM 2025\n", "test.cof:1:1: expected a COF header line \"EPOCH NAME DATE\" (e.g. 2025.0 "
                     "WMM-2025), found \"WMM 2025\""},
      {header + "1 0 -29351.8 0.0 12.0\n" + end,
       "test.cof:2:1: expected 6 fields \"n m g h gdot hdot\", found 5 fields: \"1 0 -29351.8 "
       "0.0 12.0\""},
      {header + "1 0 -29351.8 0.0 x 0.0\n" + end,
       "test.cof:2:18: expected a finite number [nT], found \"x\""},
      {header + "13 0 1 0 0 0\n" + end,
       "test.cof:2:1: expected a degree n from 1 to 12, found \"13\""},
      {header + "1 2 1 0 0 0\n" + end,
       "test.cof:2:3: expected an order m from 0 to 1, found \"2\""},
      {header + "1 0 1 0 0 0\n1 0 1 0 0 0\n" + end,
       "test.cof:3:1: expected each (n, m) once, found a second row for n = 1, m = 0"},
      {header + "1 0 1 0 0 0\n" + end,
       "test.cof: expected every coefficient up to degree 1, found none for n = 1, m = 1"},
      {header + "1 0 1 0 0 0\n1 1 1 1 0 0\n",
       "test.cof:4:1: expected a line of 9s ending the coefficients, found the end of the file "
       "(truncated?)"},
      {header + end, "test.cof: expected coefficient rows \"n m g h gdot hdot\", found none"},
  };
  for (const Case& c : cases) {
    auto r = MagneticModel::parseCof(c.text, "test.cof");
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().toString(), c.message);
  }
  auto missing = MagneticModel::readCof("/nonexistent/WMM2025.COF");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::kIo);
}

}  // namespace
}  // namespace geste::earth
