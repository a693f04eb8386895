// The static mode's --lowpass and the unreliable samples (docs/pipeline.md, "The low-pass and
// unreliable samples"): each reliable stretch filtered on its own, the moving samples and
// those without an attitude left unfiltered and flagged, the stretches too short for the filter
// too. On the archery sample against its truth (data/archery-draw.truth.json: its phases,
// holds and true calibration; the per-sample truth from the simulator run the JSON names), a
// spike in a still stretch, stretches of pad and pad + 1 samples, and the two ways of getting
// one pass over every sample back: no unreliable sample, or across_unreliable.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/analysis/circular_stats.h"
#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/pipeline/series_ops.h"
#include "pipeline_test_support.h"

namespace geste::pipeline {
namespace {

using testing::genericOptions;
using testing::genericSession;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double wrapDiff(double a, double b) { return std::abs(attitude::wrapDeg180(a - b)); }

// The archery sample, its truth JSON, and the simulator's per-sample truth for the same run.
struct Archery {
  Session session;
  nlohmann::json truth;
  Calibration calibration;
  std::vector<sim::TruthSample> series;
};

const Archery& archery() {
  static const Archery a = [] {
    Archery x;
    const std::string data = GESTE_SOURCE_DATA_DIR;
    auto session = io::readSession(data + "/archery-draw.txt");
    EXPECT_TRUE(session.ok()) << session.error().toString();
    x.session = std::move(*session);
    x.truth = nlohmann::json::parse(readText(data + "/archery-draw.truth.json"));
    auto calibration = parseCalibrationJson(x.truth["calibration"].dump(), "truth");
    EXPECT_TRUE(calibration.ok()) << calibration.error().toString();
    x.calibration = *calibration;
    sim::ScenarioOptions o;
    o.scenario = sim::Scenario::kArchery;
    o.seed = x.truth["seed"].get<std::uint64_t>();
    o.device_seed = x.truth["device_seed"].get<std::uint64_t>();
    o.rate_hz = x.truth["rate_hz"].get<double>();
    auto simulated = sim::simulate(o);
    EXPECT_TRUE(simulated.ok());
    x.series = simulated->truth.series;
    EXPECT_EQ(x.series.size(), x.session.rows());
    return x;
  }();
  return a;
}

std::pair<double, double> phase(const nlohmann::json& truth, const std::string& label,
                                int occurrence = 0) {
  for (const auto& p : truth["phases"]) {
    if (p["label"] == label && occurrence-- == 0) {
      return {p["start_s"].get<double>(), p["end_s"].get<double>()};
    }
  }
  ADD_FAILURE() << "no phase " << label;
  return {0.0, 0.0};
}

Result<ProcessingResult> runArchery(double lowpass_hz, bool across = false) {
  ProcessingOptions o;
  o.calibration = archery().calibration;
  o.filter.lowpass_hz = lowpass_hz;
  o.filter.across_unreliable = across;
  return process(archery().session, o);
}

// The largest yaw error [deg] over the reliable samples with t in [begin, end).
double worstYaw(const ProcessingResult& r, double begin, double end, bool reliable_only = true) {
  double worst = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double t = r.time.at(i);
    if (t < begin || t >= end) continue;
    if (reliable_only && (r.flags[i] & kUnreliableFlags)) continue;
    worst = std::max(worst, wrapDiff(r.yaw_deg[i], archery().series[i].euler_deg.z()));
  }
  return worst;
}

// The figures, before and after, on the shipped sample: the 2 Hz low-pass across the
// release shock swings the yaw of the still anchor by up to ±150° in the half second before
// the shot; filtered stretch by stretch it stays within 0.15° of the truth there (0.09°).
TEST(StaticLowpass, ArcheryReleaseIsNotSmearedOverTheAnchor) {
  const nlohmann::json& truth = archery().truth;
  const auto [release_start, release_end] = phase(truth, "release");
  auto raw = runArchery(0.0);
  auto before = runArchery(2.0, true);
  auto after = runArchery(2.0);
  ASSERT_TRUE(raw.ok() && before.ok() && after.ok());

  // The release jolt is flagged moving, and nothing of the anchor before it.
  std::size_t moving_in_release = 0;
  for (std::size_t i = 0; i < after->size(); ++i) {
    const double t = after->time.at(i);
    if (t >= release_start && t < release_start + 0.02) {
      moving_in_release += (after->flags[i] & kFlagMoving) ? 1 : 0;
    }
    if (t >= release_start - 1.0 && t < release_start) {
      ASSERT_EQ(after->flags[i], 0) << t;
    }
  }
  EXPECT_GE(moving_in_release, 3u);

  // Before: the last half second of the anchor moves by tens of degrees.
  const double smeared = worstYaw(*before, release_start - 0.5, release_start);
  EXPECT_GT(smeared, 30.0);
  // After: within 0.15° of the truth over the last second, and still (the truth moves 0.07°).
  const double kept = worstYaw(*after, release_start - 1.0, release_start);
  EXPECT_LT(kept, 0.15);
  double lo = 180.0, hi = -180.0;
  for (std::size_t i = 0; i < after->size(); ++i) {
    const double t = after->time.at(i);
    if (t < release_start - 0.5 || t >= release_start) continue;
    lo = std::min(lo, after->yaw_deg[i]);
    hi = std::max(hi, after->yaw_deg[i]);
  }
  EXPECT_LT(hi - lo, 0.2);
  std::cout << "archery, 2 Hz: worst yaw error in the 0.5 s before the release " << smeared
            << " deg across the unreliable samples, " << worstYaw(*after, release_start - 0.5,
                                                                   release_start)
            << " deg stretch by stretch; yaw range there " << hi - lo << " deg\n";

  // The held phases, reliable samples, against the truth: the first rest (pitch −70°, where a
  // yaw is 3× noisier) within 1°, set, draw and anchor within 0.15°, the last rest within 0.3°.
  const auto [rest_start, rest_end] = phase(truth, "rest", 0);
  const auto [set_start, set_end] = phase(truth, "set");
  const auto [anchor_start, anchor_end] = phase(truth, "anchor");
  const auto [last_rest_start, last_rest_end] = phase(truth, "rest", 1);
  EXPECT_LT(worstYaw(*after, rest_start, rest_end), 1.0);
  EXPECT_LT(worstYaw(*after, set_start, anchor_end), 0.15);
  EXPECT_LT(worstYaw(*after, last_rest_start, last_rest_end), 0.3);
  // The moving phases, whose flags flicker into short stretches: the reliable samples stay
  // within the raw angles' own error (the stretches' gap ends are reflected about a fitted
  // line, not started from scipy's 18-sample pad, which left roll 6.7° and pitch 8.6° off).
  const auto [raise_start, raise_end] = phase(truth, "raise");
  const auto [follow_start, follow_end] = phase(truth, "follow-through");
  for (const auto& [begin, end] : {std::pair{raise_start, raise_end}, {follow_start, follow_end}}) {
    double worst = 0.0, worst_raw = 0.0;
    for (std::size_t i = 0; i < after->size(); ++i) {
      const double t = after->time.at(i);
      if (t < begin || t >= end || (after->flags[i] & kUnreliableFlags)) continue;
      const Vec3& want = archery().series[i].euler_deg;
      worst = std::max({worst, wrapDiff(after->roll_deg[i], want.x()),
                        std::abs(after->pitch_deg[i] - want.y()),
                        wrapDiff(after->yaw_deg[i], want.z())});
      worst_raw = std::max({worst_raw, wrapDiff(raw->roll_deg[i], want.x()),
                            std::abs(raw->pitch_deg[i] - want.y()),
                            wrapDiff(raw->yaw_deg[i], want.z())});
    }
    EXPECT_LE(worst, worst_raw + 1e-9) << begin;
    EXPECT_LT(worst, 6.5) << begin;  // the follow-through's pitch: 6.2° raw
  }
  // The truth JSON's holds: the mean yaw of the last rest is its 12°.
  ASSERT_EQ(truth["holds"].size(), 2u);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < after->size(); ++i) {
    const double t = after->time.at(i);
    if (t >= last_rest_start + 0.5 && t < last_rest_end - 0.5) sum += after->yaw_deg[i], ++count;
  }
  EXPECT_NEAR(sum / count, truth["holds"][1]["yaw_deg"].get<double>(), 0.3);

  // Every unreliable sample keeps its unfiltered angles, bit for bit, and is flagged.
  std::size_t unreliable = 0;
  for (std::size_t i = 0; i < after->size(); ++i) {
    if (!(after->flags[i] & kUnreliableFlags)) continue;
    ++unreliable;
    ASSERT_TRUE(after->flags[i] & kFlagUnfiltered) << i;
    ASSERT_EQ(after->roll_deg[i], raw->roll_deg[i]) << i;
    ASSERT_EQ(after->pitch_deg[i], raw->pitch_deg[i]) << i;
    ASSERT_EQ(after->yaw_deg[i], raw->yaw_deg[i]) << i;
  }
  EXPECT_EQ(after->summary.unreliable, unreliable);
  EXPECT_EQ(after->summary.moving, unreliable);  // no sample lacks an attitude here
  EXPECT_GT(after->summary.unfiltered, unreliable);  // the short stretches of the raise
  EXPECT_GT(after->summary.short_stretches, 0u);
  EXPECT_GT(after->summary.lowpass_stretches, 1u);
  ASSERT_FALSE(after->warnings.empty());
  EXPECT_NE(after->warnings.back().find("too short for the filter"), std::string::npos);
  // Across: nothing is flagged unfiltered.
  for (const std::uint8_t f : before->flags) ASSERT_FALSE(f & kFlagUnfiltered);
}

// across_unreliable is one pass over every sample: unwrap, filter, wrap, clamp of the whole
// unfiltered series, bit for bit.
TEST(StaticLowpass, AcrossUnreliableIsOnePassOverEverySample) {
  auto raw = runArchery(0.0);
  auto across = runArchery(2.0, true);
  ASSERT_TRUE(raw.ok() && across.ok());
  std::vector<double> roll = raw->roll_deg, pitch = raw->pitch_deg, yaw = raw->yaw_deg;
  unwrapDeg(roll);
  unwrapDeg(yaw);
  const std::span<double> angles[] = {roll, pitch, yaw};
  ASSERT_TRUE(lowpassChannels(angles, raw->sample_rate_hz, 2.0, 5, true, "--lowpass").ok());
  wrapDeg(roll);
  wrapDeg(yaw);
  for (double& p : pitch) p = std::clamp(p, -90.0, 90.0);
  EXPECT_EQ(across->roll_deg, roll);
  EXPECT_EQ(across->pitch_deg, pitch);
  EXPECT_EQ(across->yaw_deg, yaw);
  EXPECT_EQ(across->summary.unfiltered, 0u);
}

// A session without unreliable samples: the rule changes no bit (one stretch = the session).
TEST(StaticLowpass, NoUnreliableSampleMeansOnePassBitForBit) {
  const sim::SimulatedSession s = testing::simulateScenario(sim::Scenario::kStatic, 12, 2007);
  for (const bool zero_phase : {true, false}) {
    ProcessingOptions o;
    o.calibration = sim::trueCalibration(s.truth.device, s.truth.gravity_mps2);
    o.filter.lowpass_hz = 2.0;
    o.filter.zero_phase = zero_phase;
    auto stretched = process(s.session, o);
    o.filter.across_unreliable = true;
    auto whole = process(s.session, o);
    ASSERT_TRUE(stretched.ok() && whole.ok());
    ASSERT_EQ(stretched->summary.unreliable, 0u);
    EXPECT_EQ(stretched->roll_deg, whole->roll_deg);
    EXPECT_EQ(stretched->pitch_deg, whole->pitch_deg);
    EXPECT_EQ(stretched->yaw_deg, whole->yaw_deg);
    EXPECT_EQ(stretched->q_w, whole->q_w);
    EXPECT_EQ(stretched->flags, whole->flags);
    EXPECT_EQ(stretched->warnings, whole->warnings);
    EXPECT_EQ(stretched->summary.unfiltered, 0u);
    EXPECT_EQ(stretched->summary.lowpass_stretches, 1u);
  }
}

// Readings of a sensor at rest at `pose` (generic profile, +B, the seed's references), with a
// sideways acceleration added to samples [spike_begin, spike_end) and seeded noise.
Session stillWithSpikes(const attitude::EulerZyxDeg& pose, std::size_t n,
                        const std::vector<std::pair<std::size_t, std::size_t>>& spikes,
                        double noise_mps2, std::uint32_t seed = 42) {
  const Vec3 g(0, 0, kSeedGravity_mps2);
  const Vec3 h = earth::fieldReferenceNWU(earth::EarthReferences{}, SensorProfile::generic());
  const Mat3 c = attitude::matrixFromEuler(pose);
  std::mt19937 prng(seed);
  std::normal_distribution<double> noise(0.0, noise_mps2);
  std::vector<Vec3> acc(n, c.transpose() * g), field(n, c.transpose() * h);
  for (std::size_t i = 0; i < n; ++i) {
    acc[i] += Vec3(noise(prng), noise(prng), noise(prng));
    field[i] += Vec3(noise(prng), noise(prng), noise(prng)) * 0.01;
  }
  for (const auto& [begin, end] : spikes) {
    for (std::size_t i = begin; i < end; ++i) acc[i] += Vec3(6.0, -3.0, 2.0);  // 7 m/s² jolt
  }
  return genericSession(acc, field, 100.0);
}

// A still stretch with a 60 ms jolt in its middle, the sensor near the yaw seam: across, the
// jolt's angles ring through the neighbours for half a second each way; stretch by stretch the
// neighbours are the still pose, to the filter's rounding, and the jolt keeps its raw angles.
TEST(StaticLowpass, ASpikeInAStillStretchStaysWhereItIs) {
  const attitude::EulerZyxDeg pose{20.0, -15.0, 179.9};
  const std::size_t n = 1000, spike = 500;
  const Session s = stillWithSpikes(pose, n, {{spike, spike + 6}}, 0.0);
  ProcessingOptions o = genericOptions();
  auto raw = process(s, o);
  o.filter.lowpass_hz = 2.0;
  auto stretched = process(s, o);
  o.filter.across_unreliable = true;
  auto across = process(s, o);
  ASSERT_TRUE(raw.ok() && stretched.ok() && across.ok());
  for (std::size_t i = 0; i < n; ++i) {
    const bool in_spike = i >= spike && i < spike + 6;
    ASSERT_EQ(static_cast<bool>(stretched->flags[i] & kFlagMoving), in_spike) << i;
    ASSERT_EQ(static_cast<bool>(stretched->flags[i] & kFlagUnfiltered), in_spike) << i;
    if (in_spike) {
      EXPECT_EQ(stretched->yaw_deg[i], raw->yaw_deg[i]);
      // The jolt's angles are wrong: gravity is not what TRIAD takes it for.
      EXPECT_GT(std::max(wrapDiff(raw->roll_deg[i], pose.roll_deg),
                         std::abs(raw->pitch_deg[i] - pose.pitch_deg)),
                5.0);
      continue;
    }
    ASSERT_LT(wrapDiff(stretched->roll_deg[i], pose.roll_deg), 1e-9) << i;
    ASSERT_LT(std::abs(stretched->pitch_deg[i] - pose.pitch_deg), 1e-9) << i;
    ASSERT_LT(wrapDiff(stretched->yaw_deg[i], pose.yaw_deg), 1e-9) << i;
    ASSERT_GT(stretched->yaw_deg[i], -180.0);
    ASSERT_LE(stretched->yaw_deg[i], 180.0);
  }
  // Across, 0.2 s before the jolt the roll is still off by more than 0.05°.
  EXPECT_GT(wrapDiff(across->roll_deg[spike - 20], pose.roll_deg), 0.05);
  EXPECT_EQ(stretched->summary.lowpass_stretches, 2u);
  EXPECT_EQ(stretched->summary.short_stretches, 0u);
  EXPECT_TRUE(stretched->warnings.empty());
}

// Stretches of 18 samples (the order-5 pad) are left unfiltered and flagged, with a warning;
// one of 19 is filtered. A causal filter has no pad: every stretch is filtered.
TEST(StaticLowpass, StretchesTooShortForTheFilterAreLeftUnfilteredAndSaidSo) {
  const attitude::EulerZyxDeg pose{-30.0, 40.0, 60.0};
  // Jolts of 3 samples leave reliable stretches [203, 221) of 18 and [224, 243) of 19.
  const Session s = stillWithSpikes(pose, 600, {{200, 203}, {221, 224}, {243, 246}}, 0.02);
  ProcessingOptions o = genericOptions();
  auto raw = process(s, o);
  o.filter.lowpass_hz = 2.0;
  auto r = process(s, o);
  ASSERT_TRUE(raw.ok() && r.ok()) << r.error().toString();
  for (std::size_t i = 203; i < 221; ++i) {
    ASSERT_TRUE(r->flags[i] & kFlagUnfiltered) << i;
    ASSERT_FALSE(r->flags[i] & kUnreliableFlags) << i;
    ASSERT_EQ(r->roll_deg[i], raw->roll_deg[i]) << i;
  }
  std::size_t changed = 0;
  for (std::size_t i = 224; i < 243; ++i) {
    ASSERT_FALSE(r->flags[i] & kFlagUnfiltered) << i;
    changed += r->roll_deg[i] != raw->roll_deg[i] ? 1 : 0;
  }
  EXPECT_GT(changed, 15u);  // filtered (noise removed)
  EXPECT_EQ(r->summary.short_stretches, 1u);
  EXPECT_EQ(r->summary.lowpass_stretches, 3u);
  EXPECT_EQ(r->summary.unfiltered, 9u + 18u);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("18 reliable samples are not filtered"), std::string::npos)
      << r->warnings[0];
  EXPECT_NE(r->warnings[0].find("t = 2.03 s"), std::string::npos) << r->warnings[0];

  o.filter.zero_phase = false;
  auto causal = process(s, o);
  ASSERT_TRUE(causal.ok());
  EXPECT_EQ(causal->summary.short_stretches, 0u);
  EXPECT_EQ(causal->summary.lowpass_stretches, 4u);
  EXPECT_EQ(causal->summary.unfiltered, 9u);
}

// Every sample unreliable: nothing is filtered, nothing fails; a session too short for the pad
// fails as it does without unreliable samples, in plain words with the order that would fit.
TEST(StaticLowpass, NothingReliableAndTooShortASession) {
  const attitude::EulerZyxDeg pose{0.0, 0.0, 0.0};
  const Session jolted = stillWithSpikes(pose, 100, {{0, 100}}, 0.0);
  ProcessingOptions o = genericOptions();
  o.filter.lowpass_hz = 2.0;
  auto all = process(jolted, o);
  ASSERT_TRUE(all.ok()) << all.error().toString();
  EXPECT_EQ(all->summary.unfiltered, 100u);
  EXPECT_EQ(all->summary.lowpass_stretches, 0u);

  for (const bool with_jolt : {false, true}) {
    const Session short_session =
        with_jolt ? stillWithSpikes(pose, 16, {{8, 9}}, 0.0) : stillWithSpikes(pose, 16, {}, 0.0);
    auto r = process(short_session, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::kInput);
    EXPECT_EQ(r.error().message,
              "{lowpass_hz}: the session has 16 samples (0.15 s at 100 Hz): a zero-phase low-pass "
              "of order 5 needs more than 18, the samples it adds at each end before filtering; "
              "record for longer, or lower the order to 4 (it needs more than 15)");
  }
  // A cut-off at or above Nyquist fails whatever the stretches.
  o.filter.lowpass_hz = 60.0;
  auto nyquist = process(jolted, o);
  ASSERT_FALSE(nyquist.ok());
  EXPECT_NE(nyquist.error().message.find("{lowpass_hz}: the cut-off 60 Hz must be below"),
            std::string::npos)
      << nyquist.error().message;
}

// A session shorter than two settling times of the filter runs, with a warning that offers the
// lowest cut-off that fits (dsp::fitLowpass).
TEST(StaticLowpass, ASessionTooShortToSettleIsWarnedAbout) {
  const attitude::EulerZyxDeg pose{10.0, 5.0, -40.0};
  const Session s = stillWithSpikes(pose, 300, {}, 0.02);  // 2.99 s at 100 Hz
  ProcessingOptions o = genericOptions();
  o.filter.lowpass_hz = 0.5;  // order 5: one pass settles in 4.4 s
  auto r = process(s, o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0].rfind("{lowpass_hz}: the session (2.99 s) is too short for a 0.5 Hz "
                                 "low-pass of order 5",
                                 0),
            0u)
      << r->warnings[0];
  EXPECT_NE(r->warnings[0].find("the lowest cut-off that fits is"), std::string::npos);
  o.filter.lowpass_hz = 2.0;
  auto fine = process(s, o);
  ASSERT_TRUE(fine.ok());
  EXPECT_TRUE(fine->warnings.empty());
}

// The workbench's case, through the simulator and the pipeline: a still sensor upside down
// (roll 180°) low-passed at 2 Hz. Its roll alternates across the seam, so its linear mean is
// near 0° and σ near 180°; circularly it is 180° with the noise of the filtered angle.
TEST(StaticLowpass, UpsideDownStillSensorIsAt180Circularly) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::kStatic;
  so.seed = 21;
  so.device_seed = 2007;
  so.static_poses.poses = {{180.0, 0.0, 30.0}};
  so.static_poses.hold_s = 10.0;
  auto s = sim::simulate(so);
  ASSERT_TRUE(s.ok());
  ProcessingOptions o;
  o.calibration = sim::trueCalibration(s->truth.device, s->truth.gravity_mps2);
  o.filter.lowpass_hz = 2.0;
  auto r = process(s->session, o);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  // The middle 8 s (clear of the filter's ends).
  const std::span<const double> roll = std::span(r->roll_deg).subspan(200, r->size() - 400);
  std::size_t across = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < roll.size(); ++i) {
    sum += roll[i];
    across += (i > 0 && (roll[i] > 0) != (roll[i - 1] > 0)) ? 1 : 0;
  }
  EXPECT_GT(across, 10u);  // it does cross the seam
  EXPECT_LT(std::abs(sum / roll.size()), 150.0);  // the linear mean is nowhere near ±180°
  const analysis::CircularStats c = analysis::circularStats(roll);
  ASSERT_TRUE(c.mean_defined);
  EXPECT_LT(wrapDiff(c.mean_deg, 180.0), 0.05);
  EXPECT_GT(c.std_deg, 0.002);
  EXPECT_LT(c.std_deg, 0.05);  // the 2 Hz low-passed TRIAD roll's noise, not 180°
  std::cout << "upside down, 2 Hz: roll circular mean " << c.mean_deg << " deg, sigma "
            << c.std_deg << " deg, linear mean " << sum / roll.size() << " deg\n";
}

}  // namespace
}  // namespace geste::pipeline
