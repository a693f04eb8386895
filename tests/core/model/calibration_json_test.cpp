#include "core/model/calibration_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include "test_support/test_support.h"

namespace geste {
namespace {

namespace fs = std::filesystem;

// docs/cli.md's example, as printed there (including its literal "...": "..." key).
constexpr std::string_view kInterfacesExample = R"({
  "format": "geste-calibration", "version": 1,
  "vcc": 5.0,
  "accelerometer": {"O": [2.046, 2.005, 1.940], "S": [140.28, 139.40, 134.79],
                    "reference_norm": 9.81, "method": "ellipsoid", "...": "..."},
  "magnetometer":  {"O": [2.743, 1.652, 2.263], "S": [6.225, 6.213, 5.985],
                    "reference_norm": 1.0, "method": "ellipsoid"}
}
)";

std::string errorOf(std::string_view text) {
  auto r = parseCalibrationJson(text, "cal.json");
  if (r.ok()) return "(accepted)";
  return r.error().toString();
}

// A minimal valid file with `entry` as the accelerometer.
std::string withAccelerometer(std::string_view entry) {
  return R"({"format": "geste-calibration", "version": 1, "accelerometer": )" +
         std::string(entry) + "}";
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expectSameBits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(a[k], b[k])) << a[k] << " vs " << b[k];
}

void expectSameBits(const Mat3& a, const Mat3& b) {
  for (int r = 0; r < 3; ++r) {
    expectSameBits(Vec3(a.row(r).transpose()), Vec3(b.row(r).transpose()));
  }
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("geste-caljson-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path_), {}));
  }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

using test_support::slurp;

TEST(CalibrationJson, ParsesTheInterfacesExampleExactly) {
  auto cal = parseCalibrationJson(kInterfacesExample, "docs/cli.md");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  EXPECT_EQ(cal->vcc_V, 5.0);
  ASSERT_TRUE(cal->accelerometer && cal->magnetometer);
  const SensorCalibration& acc = *cal->accelerometer;
  ASSERT_TRUE(acc.eq3);
  // The doubles nearest the decimal text, as any correct reader (strtod) gives them.
  expectSameBits(acc.eq3->O, Vec3(2.046, 2.005, 1.940));
  expectSameBits(acc.eq3->S, Vec3(140.28, 139.40, 134.79));
  EXPECT_EQ(acc.reference_norm, 9.81);
  EXPECT_EQ(acc.method, CalibrationMethod::kEllipsoid);
  EXPECT_TRUE(acc.other_method.empty());
  ASSERT_EQ(acc.extra.size(), 1u);
  EXPECT_EQ(acc.extra[0].first, "...");
  EXPECT_EQ(acc.extra[0].second, "\"...\"");
  // The model used is Eq. 3's: K = diag(S), b = 1/O.
  expectSameBits(acc.model.K, Mat3(Vec3(140.28, 139.40, 134.79).asDiagonal()));
  expectSameBits(acc.model.b, Vec3(1 / 2.046, 1 / 2.005, 1 / 1.940));
  const SensorCalibration& mag = *cal->magnetometer;
  ASSERT_TRUE(mag.eq3);
  expectSameBits(mag.eq3->O, Vec3(2.743, 1.652, 2.263));
  expectSameBits(mag.eq3->S, Vec3(6.225, 6.213, 5.985));
  EXPECT_EQ(mag.reference_norm, 1.0);
  EXPECT_TRUE(mag.extra.empty());
  EXPECT_TRUE(cal->extra.empty());
}

TEST(CalibrationJson, WritesInTheInterfacesLayout) {
  auto cal = parseCalibrationJson(kInterfacesExample, "docs/cli.md");
  ASSERT_TRUE(cal.ok());
  const std::string text = calibrationToJson(*cal);
  EXPECT_EQ(text, R"({
  "format": "geste-calibration",
  "version": 1,
  "vcc": 5.0,
  "accelerometer": {
    "O": [2.046, 2.005, 1.94],
    "S": [140.28, 139.4, 134.79],
    "reference_norm": 9.81,
    "method": "ellipsoid",
    "...": "..."
  },
  "magnetometer": {
    "O": [2.743, 1.652, 2.263],
    "S": [6.225, 6.213, 5.985],
    "reference_norm": 1.0,
    "method": "ellipsoid"
  }
}
)");
}

// Random doubles over the whole finite range (random bit patterns) and over the range of real
// calibrations: what is written must read back as the same bits, and writing again must give
// the same text.
TEST(CalibrationJson, EveryDoubleRoundTripsBitForBit) {
  std::mt19937_64 prng(42);
  std::uniform_real_distribution<double> realistic_o(1.5, 3.0), realistic_s(5.0, 150.0);
  auto any_finite = [&] {
    for (;;) {
      const double d = std::bit_cast<double>(prng());
      if (std::isfinite(d) && d != 0.0) return d;
    }
  };
  for (int trial = 0; trial < 500; ++trial) {
    const bool wild = trial % 2 == 1;
    Calibration cal;
    cal.vcc_V = wild ? std::abs(any_finite()) : 4.5 + 1e-3 * (trial % 997);
    SensorCalibration acc;
    DiagonalModel d;
    for (int k = 0; k < 3; ++k) {
      d.O[k] = wild ? any_finite() : realistic_o(prng);
      d.S[k] = wild ? any_finite() : realistic_s(prng);
    }
    acc.eq3 = d;
    acc.model = toLinear(d);
    acc.reference_norm = wild ? std::abs(any_finite()) : 9.80665;
    cal.accelerometer = acc;
    SensorCalibration mag;  // a full model, random K and b
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) mag.model.K(r, c) = (r == c ? 6.0 : 0.0) + realistic_o(prng) - 2;
      mag.model.b[r] = wild ? any_finite() : realistic_o(prng) / 5.0;
    }
    cal.magnetometer = mag;

    const std::string text = calibrationToJson(cal);
    auto back = parseCalibrationJson(text, "random.json");
    ASSERT_TRUE(back.ok()) << back.error().toString() << "\n" << text;
    EXPECT_TRUE(sameBits(back->vcc_V, cal.vcc_V));
    ASSERT_TRUE(back->accelerometer->eq3);
    expectSameBits(back->accelerometer->eq3->O, d.O);
    expectSameBits(back->accelerometer->eq3->S, d.S);
    expectSameBits(back->accelerometer->model.b, acc.model.b);
    EXPECT_TRUE(sameBits(back->accelerometer->reference_norm, acc.reference_norm));
    expectSameBits(back->magnetometer->model.K, mag.model.K);
    expectSameBits(back->magnetometer->model.b, mag.model.b);
    EXPECT_FALSE(back->magnetometer->eq3);
    EXPECT_EQ(calibrationToJson(*back), text);
    if (testing::Test::HasFailure()) break;
  }
}

TEST(CalibrationJson, ANonDiagonalModelIsWrittenAsKAndBOnly) {
  Calibration cal;
  SensorCalibration mag;
  mag.model.K << 6.2, 0.01, -0.02, 0.03, 6.1, 0.0, 0.0, -0.05, 5.9;
  mag.model.b = Vec3(0.36, 0.6, 0.44);
  mag.method = CalibrationMethod::kFull;
  cal.magnetometer = mag;
  const std::string text = calibrationToJson(cal);
  EXPECT_NE(text.find("    \"K\": [\n      [6.2, 0.01, -0.02],\n      [0.03, 6.1, 0.0],\n"
                      "      [0.0, -0.05, 5.9]\n    ],\n    \"b\": [0.36, 0.6, 0.44],"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("\"O\""), std::string::npos);
  EXPECT_EQ(text.find("\"accelerometer\""), std::string::npos);
  auto back = parseCalibrationJson(text, "full.json");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_FALSE(back->accelerometer);
  expectSameBits(back->magnetometer->model.K, mag.model.K);
  expectSameBits(back->magnetometer->model.b, mag.model.b);
}

// A diagonal model without its O/S form: written as O and S, plus K and b whenever 1/(1/b)
// would not give back b exactly, so the model read back is the same bits either way.
TEST(CalibrationJson, ADiagonalModelKeepsItsExactBWhenOCannotCarryIt) {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> u(0.3, 0.7);
  int with_kb = 0, without_kb = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Calibration cal;
    SensorCalibration acc;
    acc.model.K = Vec3(140.0 + u(prng), 139.0 + u(prng), 134.0 + u(prng)).asDiagonal();
    acc.model.b = Vec3(u(prng), u(prng), u(prng));
    cal.accelerometer = acc;
    const std::string text = calibrationToJson(cal);
    EXPECT_NE(text.find("\"O\""), std::string::npos);
    (text.find("\"K\"") != std::string::npos ? with_kb : without_kb)++;
    auto back = parseCalibrationJson(text, "diag.json");
    ASSERT_TRUE(back.ok()) << back.error().toString();
    expectSameBits(back->accelerometer->model.K, acc.model.K);
    expectSameBits(back->accelerometer->model.b, acc.model.b);
  }
  // Both branches are exercised (1/(1/b) == b for most but not all doubles).
  EXPECT_GT(with_kb, 0);
  EXPECT_GT(without_kb, 0);
}

TEST(CalibrationJson, WithAllFourKeysKAndBAreUsedAndAllFourKept) {
  const std::string text = withAccelerometer(
      R"({"O": [2, 2, 2], "S": [100, 100, 100],
          "K": [[140, 1, 0], [0, 139, 0], [0, 0, 134]], "b": [0.49, 0.5, 0.51]})");
  auto cal = parseCalibrationJson(text, "four.json");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  const SensorCalibration& acc = *cal->accelerometer;
  EXPECT_EQ(acc.model.K(0, 0), 140.0);
  EXPECT_EQ(acc.model.K(0, 1), 1.0);
  EXPECT_EQ(acc.model.b, Vec3(0.49, 0.5, 0.51));
  ASSERT_TRUE(acc.eq3);
  EXPECT_EQ(acc.eq3->S, Vec3(100, 100, 100));
  auto again = parseCalibrationJson(calibrationToJson(*cal), "four.json");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->accelerometer->model.K, acc.model.K);
  EXPECT_EQ(again->accelerometer->model.b, acc.model.b);
  ASSERT_TRUE(again->accelerometer->eq3);
  EXPECT_EQ(again->accelerometer->eq3->S, acc.eq3->S);
}

TEST(CalibrationJson, ExtraKeysSurviveAReadModifyWrite) {
  const std::string text = R"({
    "format": "geste-calibration", "version": 1, "session": "archery-2007-04-24.txt",
    "vcc": 5.0,
    "accelerometer": {"sigma": {"O": [1e-3, 5e-4, 3e-4], "S": [0.57, 0.28, 0.23]},
                      "O": [2.046, 2.005, 1.940], "verdict": "good", "coverage": 0.93,
                      "S": [140.28, 139.40, 134.79], "residuals_mps2": [0.01, -0.02, null],
                      "flags": [], "empty": {}, "count": 12345678901234, "ok": true},
    "sensor_id": 42, "notes": {"z": 1, "a": [[1, 2], {"deep": "é"}]}
  })";
  auto cal = parseCalibrationJson(text, "extra.json");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  ASSERT_EQ(cal->extra.size(), 3u);
  EXPECT_EQ(cal->extra[0], (std::pair<std::string, std::string>("session",
                                                                "\"archery-2007-04-24.txt\"")));
  EXPECT_EQ(cal->extra[1].first, "sensor_id");
  EXPECT_EQ(cal->extra[2].first, "notes");
  const ExtraJson acc_extra = cal->accelerometer->extra;
  ASSERT_EQ(acc_extra.size(), 8u);
  EXPECT_EQ(acc_extra[0].first, "sigma");  // file order, not alphabetical
  EXPECT_EQ(acc_extra[1].first, "verdict");

  cal->vcc_V = 4.98;  // modify one thing
  const std::string written = calibrationToJson(*cal);
  auto back = parseCalibrationJson(written, "extra.json");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->vcc_V, 4.98);
  EXPECT_EQ(back->extra, cal->extra);
  EXPECT_EQ(back->accelerometer->extra, acc_extra);
  EXPECT_NE(written.find("\"notes\": {\n    \"z\": 1,\n    \"a\": [\n      [1, 2],\n"
                         "      {\n        \"deep\": \"é\"\n      }\n    ]\n  }"),
            std::string::npos)
      << written;
}

// A file written by another program may name a method Geste does not know: it is read (the
// contract refuses only incomplete pairs) and written back with the same word.
TEST(CalibrationJson, AMethodGesteDoesNotKnowIsReadAndWrittenBack) {
  const std::string text = R"({"format": "geste-calibration", "version": 1, "vcc": 5.0,
    "accelerometer": {"O": [2.046, 2.005, 1.940], "S": [140.28, 139.40, 134.79],
                      "method": "six-position"},
    "magnetometer": {"O": [2.7, 1.6, 2.3], "S": [6.2, 6.2, 5.9], "method": "extremum"}})";
  auto cal = parseCalibrationJson(text, "other.json");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  EXPECT_FALSE(cal->accelerometer->method.has_value());
  EXPECT_EQ(cal->accelerometer->other_method, "six-position");
  EXPECT_EQ(methodWord(*cal->accelerometer), "six-position");
  EXPECT_EQ(cal->magnetometer->method, CalibrationMethod::kExtremum);
  const std::string written = calibrationToJson(*cal);
  EXPECT_NE(written.find("\"method\": \"six-position\""), std::string::npos) << written;
  EXPECT_NE(written.find("\"method\": \"extremum\""), std::string::npos) << written;
  auto back = parseCalibrationJson(written, "other.json");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->accelerometer->other_method, "six-position");
  // No method at all is written as none.
  cal->accelerometer->other_method.clear();
  EXPECT_EQ(calibrationToJson(*cal).find("six-position"), std::string::npos);
  EXPECT_EQ(methodWord(*cal->accelerometer), "");
}

TEST(CalibrationMethodWords, EveryMethodRoundTrips) {
  for (CalibrationMethod m : {CalibrationMethod::kExtremum, CalibrationMethod::kEllipsoid,
                              CalibrationMethod::kFull, CalibrationMethod::kTruth}) {
    EXPECT_EQ(parseCalibrationMethod(toString(m)), m);
  }
  EXPECT_EQ(toString(CalibrationMethod::kTruth), "truth");
  EXPECT_EQ(parseCalibrationMethod("regression"), std::nullopt);
  EXPECT_EQ(toString(SensorKind::kAccelerometer), "accelerometer");
  EXPECT_EQ(toString(SensorKind::kMagnetometer), "magnetometer");
}

TEST(CalibrationJson, RefusesMalformedSensorValuesNamingTheKey) {
  struct Case {
    const char* entry;
    const char* message;
  };
  const Case cases[] = {
      {R"({"O": [2, 2, 2], "S": [140, 139]})",
       "cal.json: accelerometer.S: expected 3 finite numbers, found 2"},
      {R"({"O": [2, 2, 2, 2], "S": [1, 1, 1]})",
       "cal.json: accelerometer.O: expected 3 finite numbers, found 4"},
      {R"({"O": [2, "2", 2], "S": [1, 1, 1]})",
       "cal.json: accelerometer.O: expected 3 finite numbers, found the text \"2\" at index 1"},
      {R"({"O": 2, "S": [1, 1, 1]})",
       "cal.json: accelerometer.O: expected 3 finite numbers, found one number, 2"},
      {R"({"O": [2, 2, null], "S": [1, 1, 1]})",
       "cal.json: accelerometer.O: expected 3 finite numbers, found null at index 2"},
      {R"({"O": [2, 0, 2], "S": [1, 1, 1]})",
       "cal.json: accelerometer.O: expected non-zero numbers (Vcc/O is the zero-level voltage), "
       "found 0 at index 1"},
      {R"({"O": [2, 2, 2], "S": [1, 1, 0.0]})",
       "cal.json: accelerometer.S: the model is not invertible: S is 0 at index 2"},
      {R"({"K": [[1, 2, 3], [2, 4, 6], [0, 0, 1]], "b": [0, 0, 0]})",
       "cal.json: accelerometer.K: the matrix is not invertible"},
      {R"({"K": [[1, 0, 0], [0, 1, 0]], "b": [0, 0, 0]})",
       "cal.json: accelerometer.K: expected 3 rows of 3 finite numbers, found 2 rows"},
      {R"({"K": [[1, 0, 0], [0, 1], [0, 0, 1]], "b": [0, 0, 0]})",
       "cal.json: accelerometer.K[1]: expected 3 finite numbers, found 2"},
      {R"({"K": {"x": 1}, "b": [0, 0, 0]})",
       "cal.json: accelerometer.K: expected 3 rows of 3 finite numbers, found an object"},
      {R"({"K": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "b": [0, 0, true]})",
       "cal.json: accelerometer.b: expected 3 finite numbers, found true at index 2"},
      {R"({"O": [2, 2, 2]})",
       "cal.json: accelerometer: expected \"O\" and \"S\", or \"K\" and \"b\", found only \"O\""},
      {R"({"O": [2, 2, 2], "b": [0, 0, 0]})",
       "cal.json: accelerometer: expected \"O\" and \"S\", or \"K\" and \"b\", found only \"O\" "
       "and \"b\""},
      {R"({"method": "ellipsoid"})",
       "cal.json: accelerometer: expected \"O\" and \"S\", or \"K\" and \"b\", found none of "
       "them"},
      {R"([1, 2, 3])",
       "cal.json: accelerometer: expected an object with \"O\" and \"S\", or \"K\" and \"b\", "
       "found a list of 3 values"},
      {R"({"O": [2, 2, 2], "S": [1, 1, 1], "method": 3})",
       "cal.json: accelerometer.method: expected a text, found 3"},
      {R"({"O": [2, 2, 2], "S": [1, 1, 1], "reference_norm": -9.81})",
       "cal.json: accelerometer.reference_norm: expected a positive finite number, found -9.81"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(errorOf(withAccelerometer(c.entry)), c.message) << c.entry;
  }
}

TEST(CalibrationJson, RefusesAWrongFormatOrVersionSayingWhatWasExpected) {
  EXPECT_EQ(errorOf(R"({"version": 1, "accelerometer": {}})"),
            "cal.json: format: expected \"geste-calibration\", found no \"format\" key (not a "
            "calibration file?)");
  EXPECT_EQ(errorOf(R"({"format": "geste-session", "version": 1})"),
            "cal.json: format: expected \"geste-calibration\", found the text \"geste-session\"");
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration"})"),
            "cal.json: version: expected 1, found no \"version\" key");
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration", "version": 2})"),
            "cal.json: version: expected 1, found 2 (written by a newer version of Geste?)");
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration", "version": "1"})"),
            "cal.json: version: expected 1, found the text \"1\"");
  EXPECT_EQ(errorOf(R"([{"format": "geste-calibration"}])"),
            "cal.json: expected a JSON object (a geste-calibration file), found a list of 1 "
            "values");
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration", "version": 1, "vcc": 0})"),
            "cal.json: vcc: expected a positive finite number of volts, found 0");
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration", "version": 1, "vcc": 5})"),
            "cal.json: expected an \"accelerometer\" or a \"magnetometer\" entry, found neither");
  // version 1.0 is the number 1.
  EXPECT_EQ(errorOf(R"({"format": "geste-calibration", "version": 1.0,
                       "magnetometer": {"O": [2, 2, 2], "S": [6, 6, 6]}})"),
            "(accepted)");
}

TEST(CalibrationJson, SyntaxErrorsGiveLineAndColumn) {
  // Missing value after "S": on line 4; the '}' is the 8th character of that line.
  const std::string text =
      "{\n  \"format\": \"geste-calibration\", \"version\": 1,\n"
      "  \"accelerometer\": {\"O\": [2, 2, 2],\n  \"S\": }\n}\n";
  auto r = parseCalibrationJson(text, "cal.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  EXPECT_EQ(r.error().line, 4u);
  EXPECT_EQ(r.error().column, 8u);
  EXPECT_EQ(r.error().toString().rfind("cal.json:4:8: invalid JSON: syntax error", 0), 0u)
      << r.error().toString();
  // Columns count characters, not bytes: "é" is two bytes, one character.
  auto utf8 = parseCalibrationJson("{\"é\": [1,,]}", "cal.json");
  ASSERT_FALSE(utf8.ok());
  EXPECT_EQ(utf8.error().line, 1u);
  EXPECT_EQ(utf8.error().column, 10u);
  // A number too large for a double is a syntax error with its position too (the column of
  // the number's last character).
  auto huge = parseCalibrationJson("{\n\"vcc\": 1e999}", "cal.json");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().toString(),
            "cal.json:2:12: invalid JSON: number overflow parsing '1e999'");
  auto empty = parseCalibrationJson("", "cal.json");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().line, 1u);
  // Binary garbage is quoted printably, never copied raw into the message.
  auto garbage = parseCalibrationJson(std::string("{\"a\": \"\x01\xff\"}", 11), "cal.json");
  ASSERT_FALSE(garbage.ok());
  for (char ch : garbage.error().message) {
    EXPECT_TRUE(ch >= 0x20 && ch < 0x7F) << garbage.error().message;
  }
}

TEST(CalibrationJson, ALoneHalfOfAPairIsKeptButNotUsed) {
  const char* lone_k =
      R"({"O": [2, 2, 2], "S": [100, 100, 100], "K": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]})";
  auto cal = parseCalibrationJson(withAccelerometer(lone_k), "c");
  ASSERT_TRUE(cal.ok()) << cal.error().toString();
  // "K" without "b": the Eq. 3 pair is used, K is preserved as it was written.
  EXPECT_EQ(cal->accelerometer->model.K, Mat3(Vec3(100, 100, 100).asDiagonal()));
  ASSERT_EQ(cal->accelerometer->extra.size(), 1u);
  EXPECT_EQ(cal->accelerometer->extra[0].first, "K");
  EXPECT_EQ(cal->accelerometer->extra[0].second, "[[1,0,0],[0,1,0],[0,0,1]]");
  // Even unused, a known key must be well formed: a typo there is more likely than intent.
  EXPECT_EQ(errorOf(withAccelerometer(R"({"O": [2, 2, 2], "S": [1, 1, 1], "K": [[1, 0, 0]]})")),
            "cal.json: accelerometer.K: expected 3 rows of 3 finite numbers, found 1 row");
}

TEST(CalibrationJson, WritesAtomicallyAndReadsBack) {
  TempDir dir;
  const fs::path file = dir.path() / "cal.json";
  auto cal = parseCalibrationJson(kInterfacesExample, "docs/cli.md");
  ASSERT_TRUE(cal.ok());
  {
    std::ofstream old(file);
    old << "old content";
  }
  ASSERT_TRUE(writeCalibrationFile(file.string(), *cal).ok());
  EXPECT_EQ(dir.entries(), 1u);  // no temporary left behind
  EXPECT_EQ(slurp(file), calibrationToJson(*cal));
  auto back = readCalibrationFile(file.string());
  ASSERT_TRUE(back.ok()) << back.error().toString();
  expectSameBits(back->accelerometer->eq3->S, cal->accelerometer->eq3->S);

  // An invalid calibration is refused before anything is touched.
  Calibration bad = *cal;
  bad.magnetometer->model.K(1, 1) = std::numeric_limits<double>::quiet_NaN();
  auto refused = writeCalibrationFile(file.string(), bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().toString(),
            file.string() + ": magnetometer.K: expected finite numbers");
  EXPECT_EQ(slurp(file), calibrationToJson(*cal));
  bad = *cal;
  bad.vcc_V = 0.0;
  EXPECT_FALSE(writeCalibrationFile(file.string(), bad).ok());
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(CalibrationJson, AFailedWriteLeavesNothingBehind) {
  TempDir dir;
  auto cal = parseCalibrationJson(kInterfacesExample, "docs/cli.md");
  ASSERT_TRUE(cal.ok());
  // The folder does not exist: nothing can be created.
  const fs::path missing = dir.path() / "no-such-folder" / "cal.json";
  auto r = writeCalibrationFile(missing.string(), *cal);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kIo);
  EXPECT_EQ(r.error().file, missing.string());
  EXPECT_FALSE(fs::exists(missing));
  // The target is a non-empty folder: the rename fails and the temporary is removed.
  const fs::path folder = dir.path() / "taken";
  fs::create_directories(folder / "inside");
  auto r2 = writeCalibrationFile(folder.string(), *cal);
  ASSERT_FALSE(r2.ok());
  EXPECT_EQ(r2.error().kind, ErrorKind::kIo);
  EXPECT_TRUE(fs::is_directory(folder / "inside"));
  EXPECT_EQ(dir.entries(), 1u);  // only "taken"
}

TEST(CalibrationJson, ReadingAMissingFileNamesIt) {
  auto r = readCalibrationFile("/nonexistent/geste/cal.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kIo);
  EXPECT_EQ(r.error().toString().rfind("/nonexistent/geste/cal.json: cannot open", 0), 0u)
      << r.error().toString();
}

TEST(CalibrationJson, ExtraTextThatIsNotJsonIsWrittenAsAString) {
  Calibration cal;
  SensorCalibration mag;
  mag.model = toLinear(DiagonalModel{});
  mag.eq3 = DiagonalModel{};
  mag.extra.emplace_back("note", "not json {");
  mag.extra.emplace_back("O", "[9, 9, 9]");  // would contradict the struct: not written
  cal.magnetometer = mag;
  cal.extra.emplace_back("format", "\"other\"");  // neither
  auto back = parseCalibrationJson(calibrationToJson(cal), "c");
  ASSERT_TRUE(back.ok()) << back.error().toString();
  ASSERT_EQ(back->magnetometer->extra.size(), 1u);
  EXPECT_EQ(back->magnetometer->extra[0].second, "\"not json {\"");
  EXPECT_EQ(back->magnetometer->eq3->O, Vec3::Constant(2.0));
  EXPECT_TRUE(back->extra.empty());
}

}  // namespace
}  // namespace geste
