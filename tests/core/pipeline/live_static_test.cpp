// LiveStatic, the static mode run block by block, against process() with the causal filter on
// the same samples: recorded sessions (data/: the archery draw, the calibration tumble, read by
// io::readSession) and simulated ones, cut into blocks of random sizes (seeded), with and
// without the low-pass and the prefilter, TRIAD and Wahba. Every per-sample curve must equal
// the batch's to 1e-9 (they run the same code, so in practice bit for bit); the still
// verdicts must give the batch's still periods when the edges are not refined.

#include "core/pipeline/live_static.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/attitude/rotation.h"
#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/pipeline/process.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::simulateScenario;
using testing::trueCalibration;

// The session's channels interleaved scan by scan, as an acquisition block holds them.
std::vector<double> interleave(const Session& s, std::vector<std::string>& names,
                               std::vector<std::string>& units) {
  names.clear();
  units.clear();
  for (const Channel& c : s.channels) {
    names.push_back(c.name);
    units.push_back(c.unit);
  }
  const std::size_t n = s.rows(), k = s.channels.size();
  std::vector<double> v(n * k);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < k; ++c) v[i * k + c] = s.channels[c].values[i];
  }
  return v;
}

// Runs LiveStatic over the session in blocks of 1..max_block samples (random, seeded).
LiveOutputs runLive(const Session& s, const ProcessingOptions& o, std::uint32_t seed,
                    std::size_t max_block) {
  std::vector<std::string> names, units;
  const std::vector<double> values = interleave(s, names, units);
  auto live = LiveStatic::create(o, names, units, *s.time.rateHz());
  EXPECT_TRUE(live.ok()) << live.error().toString();
  LiveOutputs all, out;
  std::mt19937 prng(seed);
  const std::size_t k = names.size();
  for (std::size_t i = 0; i < s.rows();) {
    const std::size_t m = std::min<std::size_t>(s.rows() - i, 1 + prng() % max_block);
    out.clear();
    live->process(std::span<const double>(values).subspan(i * k, m * k), k, i, out);
    all.samples.insert(all.samples.end(), out.samples.begin(), out.samples.end());
    all.still.insert(all.still.end(), out.still.begin(), out.still.end());
    i += m;
  }
  out.clear();
  live->finish(out);
  all.still.insert(all.still.end(), out.still.begin(), out.still.end());
  return all;
}

double angleDiff(double a, double b) { return std::abs(attitude::wrapDeg180(a - b)); }

void expectEqualsBatch(const Session& s, const ProcessingOptions& o, const LiveOutputs& live,
                       const std::string& what) {
  auto batch = process(s, o);
  ASSERT_TRUE(batch.ok()) << what << ": " << batch.error().toString();
  const ProcessingResult& r = *batch;
  ASSERT_EQ(live.samples.size(), r.size()) << what;
  constexpr double kTol = 1e-9;
  double worst = 0.0;
  std::size_t exact = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const LiveSample& x = live.samples[i];
    ASSERT_EQ(x.index, i);
    ASSERT_EQ(x.time_s, r.time.at(i)) << what << " i=" << i;
    const double d[] = {
        angleDiff(x.roll_deg, r.roll_deg[i]), std::abs(x.pitch_deg - r.pitch_deg[i]),
        angleDiff(x.yaw_deg, r.yaw_deg[i]),   std::abs(x.q_w - r.q_w[i]),
        std::abs(x.q_x - r.q_x[i]),           std::abs(x.q_y - r.q_y[i]),
        std::abs(x.q_z - r.q_z[i]),           std::abs(x.acc_mps2.x() - r.acc_x_mps2[i]),
        std::abs(x.acc_mps2.y() - r.acc_y_mps2[i]), std::abs(x.acc_mps2.z() - r.acc_z_mps2[i]),
        std::abs(x.acc_norm_mps2 - r.acc_norm_mps2[i]), std::abs(x.field.x() - r.field_x[i]),
        std::abs(x.field.y() - r.field_y[i]), std::abs(x.field.z() - r.field_z[i]),
        std::abs(x.field_norm - r.field_norm[i]),
        std::abs(x.gravity_norm_error_mps2 - r.gravity_norm_error_mps2[i]),
        std::abs(x.field_norm_error - r.field_norm_error[i]),
        std::abs(x.dip_error_deg - r.dip_error_deg[i])};
    double m = 0.0;
    for (double v : d) m = std::max(m, v);
    ASSERT_LE(m, kTol) << what << " sample " << i;
    worst = std::max(worst, m);
    exact += m == 0.0 ? 1 : 0;
    ASSERT_EQ(x.flags, r.flags[i]) << what << " sample " << i;
  }
  // Not required, but expected: the same code gives the same bits.
  EXPECT_EQ(exact, r.size()) << what << ": worst difference " << worst;
}

ProcessingOptions causal(Calibration calibration, double lowpass_hz, double prefilter_hz,
                         attitude::StaticMethod method) {
  ProcessingOptions o;
  o.calibration = std::move(calibration);
  o.method = method;
  o.filter.zero_phase = false;
  o.filter.lowpass_hz = lowpass_hz;
  o.filter.prefilter_hz = prefilter_hz;
  // A live filter cannot wait for a reliable stretch to end: it runs one pass over every
  // sample, which is the batch's --lowpass-across-unreliable.
  o.filter.across_unreliable = true;
  o.threads = 1;
  return o;
}

TEST(LiveStatic, RecordedSessionsBlockByBlockEqualTheBatchWithTheCausalFilter) {
  auto calibration = readCalibrationFile(std::string(GESTE_SOURCE_DATA_DIR) +
                                         "/calibration-tumble.truth-calibration.json");
  ASSERT_TRUE(calibration.ok()) << calibration.error().toString();
  std::uint32_t seed = 42;
  for (const char* file : {"archery-draw.txt", "calibration-tumble.txt"}) {
    auto session = io::readSession(std::string(GESTE_SOURCE_DATA_DIR) + "/" + file);
    ASSERT_TRUE(session.ok()) << session.error().toString();
    for (double lowpass : {0.0, 2.0, 10.0}) {
      const ProcessingOptions o =
          causal(*calibration, lowpass, 0.0, attitude::StaticMethod::kTriad);
      const std::string what = std::string(file) + " lowpass " + std::to_string(lowpass);
      expectEqualsBatch(*session, o, runLive(*session, o, seed++, 64), what);
    }
  }
}

TEST(LiveStatic, SimulatedSessionsWithPrefilterAndWahbaEqualTheBatch) {
  std::mt19937 prng(42);
  const sim::Scenario scenarios[] = {sim::Scenario::kStatic, sim::Scenario::kLifting,
                                     sim::Scenario::kDisturbed};
  for (int trial = 0; trial < 6; ++trial) {
    const sim::Scenario scenario = scenarios[trial % 3];
    const std::uint64_t device = 1 + prng() % 5;
    const sim::SimulatedSession s = simulateScenario(scenario, 1 + trial, device, 200.0);
    const auto method = trial % 2 ? attitude::StaticMethod::kWahba : attitude::StaticMethod::kTriad;
    const double prefilter = trial % 3 == 1 ? 8.0 : 0.0;
    const double lowpass = trial % 2 ? 3.0 : 0.0;
    const ProcessingOptions o = causal(trueCalibration(device), lowpass, prefilter, method);
    const std::size_t max_block = trial % 2 ? 1 : 300;  // one sample at a time, and big blocks
    expectEqualsBatch(s.session, o, runLive(s.session, o, prng(), max_block),
                      "trial " + std::to_string(trial));
  }
}

TEST(LiveStatic, StillVerdictsGiveTheBatchsStillPeriodsWithoutEdgeRefinement) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 3, 2, 200.0);
  ProcessingOptions o = causal(trueCalibration(2), 0.0, 0.0, attitude::StaticMethod::kTriad);
  o.static_periods.refine_edges = false;
  o.static_periods.min_duration_s = 0.0;
  const LiveOutputs live = runLive(s.session, o, 7, 40);
  ASSERT_EQ(live.still.size(), s.session.rows());
  auto batch = process(s.session, o);
  ASSERT_TRUE(batch.ok());
  // Without edge refinement and minimum length the periods are the runs of still verdicts.
  std::vector<analysis::SampleRange> runs;
  for (std::size_t i = 0; i < live.still.size(); ++i) {
    ASSERT_EQ(live.still[i].index, i);
    if (!live.still[i].still) continue;
    if (!runs.empty() && runs.back().end == i) {
      ++runs.back().end;
    } else {
      runs.push_back({i, i + 1});
    }
  }
  ASSERT_EQ(runs.size(), batch->static_periods.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].begin, batch->static_periods[k].samples.begin);
    EXPECT_EQ(runs[k].end, batch->static_periods[k].samples.end);
  }
  EXPECT_GE(runs.size(), 8u);  // the eight holds at least
}

TEST(LiveStatic, StillVerdictsComeHalfAWindowLate) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 1, 1, 200.0);
  ProcessingOptions o = causal(trueCalibration(1), 0.0, 0.0, attitude::StaticMethod::kTriad);
  std::vector<std::string> names, units;
  const std::vector<double> values = interleave(s.session, names, units);
  auto live = LiveStatic::create(o, names, units, 200.0);
  ASSERT_TRUE(live.ok());
  EXPECT_EQ(live->stillDelay(), 25u);  // 0.25 s window at 200 Hz: 25 samples each side
  LiveOutputs out;
  live->process(std::span<const double>(values).first(30 * 7), 7, 0, out);
  EXPECT_EQ(out.samples.size(), 30u);
  EXPECT_EQ(out.still.size(), 5u);  // samples 0..4 are decided once sample 29 is in
}

TEST(LiveStatic, ALiveFilterCannotLookAheadAndOnlyTheStaticModeRuns) {
  const std::vector<std::string> names = {"ax", "ay", "az", "hx", "hy", "hz", "vcc"};
  const std::vector<std::string> units(7, "V");
  ProcessingOptions o = causal(trueCalibration(1), 2.0, 0.0, attitude::StaticMethod::kTriad);
  o.filter.zero_phase = true;
  auto zero_phase = LiveStatic::create(o, names, units, 200.0);
  ASSERT_FALSE(zero_phase.ok());
  EXPECT_EQ(zero_phase.error().kind, ErrorKind::kUsage);
  EXPECT_NE(zero_phase.error().message.find("cannot look ahead"), std::string::npos);
  o.filter.zero_phase = false;
  o.mode = Mode::kDynamic;
  EXPECT_FALSE(LiveStatic::create(o, names, units, 200.0).ok());
  o.mode = Mode::kStatic;
  o.filter.lowpass_hz = 150.0;  // above Nyquist at 200 Hz: the batch's message
  auto nyquist = LiveStatic::create(o, names, units, 200.0);
  ASSERT_FALSE(nyquist.ok());
  EXPECT_EQ(nyquist.error().message.rfind("--lowpass: ", 0), 0u) << nyquist.error().message;
  o.filter.lowpass_hz = 0.0;
  auto missing = LiveStatic::create(o, {"ax", "ay", "az", "hx", "hy"}, units, 200.0);
  ASSERT_FALSE(missing.ok());  // applyCalibration's words
  EXPECT_NE(missing.error().message.find("hz"), std::string::npos) << missing.error().message;
}

TEST(LiveStatic, AnUnusableSupplyIsFlaggedAndTheAnglesAreHeld) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 1, 1, 200.0);
  ProcessingOptions o = causal(trueCalibration(1), 2.0, 0.0, attitude::StaticMethod::kTriad);
  std::vector<std::string> names, units;
  std::vector<double> values = interleave(s.session, names, units);
  for (std::size_t i = 100; i < 110; ++i) values[i * 7 + 6] = 0.0;  // vcc unplugged
  auto live = LiveStatic::create(o, names, units, 200.0);
  ASSERT_TRUE(live.ok());
  LiveOutputs out;
  live->process(std::span<const double>(values).first(200 * 7), 7, 0, out);
  ASSERT_EQ(out.samples.size(), 200u);
  for (std::size_t i = 100; i < 110; ++i) {
    EXPECT_TRUE(out.samples[i].flags & kFlagNoAttitude) << i;
    EXPECT_TRUE(std::isnan(out.samples[i].acc_mps2.x()));
    EXPECT_TRUE(std::isfinite(out.samples[i].roll_deg));  // held, filtered: never NaN
  }
  EXPECT_FALSE(out.samples[99].flags & kFlagNoAttitude);
  EXPECT_FALSE(out.samples[110].flags & kFlagNoAttitude);
  EXPECT_EQ(live->unusableSupplySamples(), 10u);
  ASSERT_TRUE(live->firstSupplyError().has_value());
  EXPECT_NE(live->firstSupplyError()->message.find("row 101"), std::string::npos)
      << live->firstSupplyError()->message;
  // The filter kept going: the angles after the hole are the held ones filtered, close to the
  // true pose (0, 0, 0) as before it.
  EXPECT_LT(std::abs(out.samples[199].roll_deg), 1.0);
}

TEST(LiveStatic, LostSamplesLeaveTheIndexJumpAndTheFiltersGoOn) {
  const sim::SimulatedSession s = simulateScenario(sim::Scenario::kStatic, 1, 1, 200.0);
  ProcessingOptions o = causal(trueCalibration(1), 0.0, 0.0, attitude::StaticMethod::kTriad);
  std::vector<std::string> names, units;
  const std::vector<double> values = interleave(s.session, names, units);
  auto live = LiveStatic::create(o, names, units, 200.0);
  ASSERT_TRUE(live.ok());
  LiveOutputs out;
  live->process(std::span<const double>(values).first(50 * 7), 7, 0, out);
  live->process(std::span<const double>(values).subspan(80 * 7, 50 * 7), 7, 80, out);
  ASSERT_EQ(out.samples.size(), 100u);
  EXPECT_EQ(out.samples[49].index, 49u);
  EXPECT_EQ(out.samples[50].index, 80u);
  EXPECT_DOUBLE_EQ(out.samples[50].time_s, 0.4);
  live->finish(out);
  // Verdicts name their samples, across the hole.
  ASSERT_EQ(out.still.size(), 100u);
  EXPECT_EQ(out.still[49].index, 49u);
  EXPECT_EQ(out.still[50].index, 80u);
  EXPECT_EQ(out.still.back().index, 129u);
}

}  // namespace
}  // namespace geste::pipeline
