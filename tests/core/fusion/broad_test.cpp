// The filters on four trials of the BROAD benchmark (tests/data/broad/), scored against the
// optical truth with the benchmark's method, compared with the published figures.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <tuple>
#include <nlohmann/json.hpp>
#include <string>

#include "core/fusion/evaluation.h"
#include "core/fusion/orientation_filter.h"
#include "core/io/hdf5/broad_reader.h"

namespace geste::fusion {
namespace {

const char* const kTrials[] = {"03_undisturbed_slow_rotation_C",
                               "09_undisturbed_fast_rotation_with_breaks_B",
                               "11_undisturbed_slow_translation_B", "24_disturbed_tapping_A"};

std::string trialPath(const std::string& name) {
  return std::string(GESTE_TEST_DATA_DIR) + "/broad/" + name + ".hdf5";
}

const nlohmann::json& published() {
  static const nlohmann::json j = [] {
    std::ifstream in(std::string(GESTE_TEST_DATA_DIR) + "/broad/published.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

const io::BroadTrial& trial(const std::string& name) {
  static std::map<std::string, io::BroadTrial> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto t = io::readBroadTrial(trialPath(name));
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().toString());
    it = cache.emplace(name, t.ok() ? std::move(*t) : io::BroadTrial{}).first;
  }
  return it->second;
}

OrientationErrors score(const std::string& name, const FusionOptions& options) {
  const io::BroadTrial& t = trial(name);
  auto series = estimateOrientation(t.imu, options);
  EXPECT_TRUE(series.ok());
  if (!series.ok()) return {};
  std::vector<Quaternion> enu(series->quaternion.size());
  for (std::size_t i = 0; i < enu.size(); ++i) enu[i] = nwuToEnu(series->quaternion[i]);
  auto e = scoreOrientation(enu, t.opt_quat_enu, t.movement);
  EXPECT_TRUE(e.ok());
  return e.ok() ? *e : OrientationErrors{};
}

TEST(Broad, ReaderReadsTheLayout) {
  const io::BroadTrial& t = trial(kTrials[0]);
  ASSERT_EQ(t.imu.size(), 58412u);
  EXPECT_NEAR(t.imu.sample_rate_hz, 285.714, 1e-3);
  EXPECT_EQ(t.imu.mag.size(), t.imu.size());
  EXPECT_EQ(t.opt_quat_enu.size(), t.imu.size());
  // The first sample as stored (h5dump of the file): rest, +9.79 m/s² on z.
  EXPECT_NEAR(t.imu.acc_mps2[0][2], 9.78567506, 1e-8);
  EXPECT_NEAR(t.imu.mag[0][1], 16.90391837, 1e-8);
  EXPECT_TRUE(std::isnan(t.opt_quat_enu[0][0]));  // markers not seen yet
  EXPECT_EQ(t.movement[0], 0);
  EXPECT_NE(t.info.find("myon aktos-t"), std::string::npos);
}

// The goal: Geste's VQF (default parameters, 9D) gives the reference implementation's figures
// on every trial to ±0.1° (measured: within 0.005°, the published figures' rounding), total,
// heading and inclination.
TEST(Broad, VqfReproducesTheReferenceImplementation) {
  FusionOptions options;
  for (const char* name : kTrials) {
    const OrientationErrors e = score(name, options);
    const auto& ref = published()["vqf"][name];
    EXPECT_NEAR(e.total_rmse_deg, ref["total"].get<double>(), 0.1) << name;
    EXPECT_NEAR(e.heading_rmse_deg, ref["heading"].get<double>(), 0.1) << name;
    EXPECT_NEAR(e.inclination_rmse_deg, ref["inclination"].get<double>(), 0.1) << name;
  }
}

// Madgwick (β 0.12) and Mahony (Kp 0.74, Ki 0.0012) as the benchmark published them. The
// benchmark ran them in single precision, Geste in double: Madgwick lands within 1e-3° of the
// published figures, Mahony (whose integral term sums tiny increments, where float rounding
// shows) within 0.06°.
TEST(Broad, MadgwickAndMahonyReproduceThePublishedFigures) {
  for (const auto& [kind, key, tolerance] :
       {std::tuple{FilterKind::kMadgwick, "madgwick", 0.002},
        std::tuple{FilterKind::kMahony, "mahony", 0.06}}) {
    FusionOptions options;
    options.filter = kind;
    for (const char* name : kTrials) {
      const OrientationErrors e = score(name, options);
      const auto& ref = published()[key][name];
      EXPECT_NEAR(e.total_rmse_deg, ref["total"].get<double>(), tolerance) << key << ' ' << name;
      EXPECT_NEAR(e.heading_rmse_deg, ref["heading"].get<double>(), tolerance)
          << key << ' ' << name;
      EXPECT_NEAR(e.inclination_rmse_deg, ref["inclination"].get<double>(), tolerance)
          << key << ' ' << name;
    }
  }
}

// The forward–backward variant beats the causal filter's mean (1.47°) on these trials.
TEST(Broad, OfflineVqfBeatsTheCausalMean) {
  FusionOptions causal;
  FusionOptions offline;
  offline.filter = FilterKind::kVqfOffline;
  double sum_causal = 0.0, sum_offline = 0.0;
  for (const char* name : kTrials) {
    sum_causal += score(name, causal).total_rmse_deg;
    sum_offline += score(name, offline).total_rmse_deg;
  }
  EXPECT_NEAR(sum_causal / 4.0, 1.4675, 0.05);
  EXPECT_LT(sum_offline / 4.0, sum_causal / 4.0 - 0.1);
}

// 6D: inclination only (the heading of the 6D frame is arbitrary), close to the 9D one.
TEST(Broad, SixDInclination) {
  FusionOptions options;
  options.use_magnetometer = false;
  for (const char* name : kTrials) {
    const OrientationErrors e = score(name, options);
    EXPECT_LT(e.inclination_rmse_deg, 1.5) << name;
    EXPECT_GT(e.inclination_rmse_deg, 0.1) << name;
  }
}

}  // namespace
}  // namespace geste::fusion
