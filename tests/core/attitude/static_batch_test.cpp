#include "core/attitude/static_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "attitude_test_support.h"

namespace geste::attitude {
namespace {

using testing::kSeedSigmaAcc_mps2;
using testing::kSeedSigmaField;
using testing::randomRotation;
using testing::sensedWithNoise;

const AttitudeReferences kRefs = AttitudeReferences::reportDefaults();

struct Recording {
  std::vector<Vec3> acc, field;
};

Recording noisyRecording(std::size_t n, unsigned seed) {
  std::mt19937 prng(seed);
  Recording r;
  for (std::size_t i = 0; i < n; ++i) {
    const auto s =
        sensedWithNoise(randomRotation(prng), kRefs, prng, kSeedSigmaAcc_mps2, kSeedSigmaField);
    r.acc.push_back(s.acc_mps2);
    r.field.push_back(s.field_unit);
  }
  return r;
}

TEST(StaticBatch, EqualsThePerSampleFunctionsExactly) {
  const Recording rec = noisyRecording(3000, 42);
  for (StaticMethod m : {StaticMethod::kTriad, StaticMethod::kWahba, StaticMethod::kRawReport}) {
    StaticBatchOptions options;
    options.method = m;
    auto series = computeStaticAttitude(rec.acc, rec.field, kRefs, options);
    ASSERT_TRUE(series.ok());
    EXPECT_EQ(series->summary.samples, rec.acc.size());
    EXPECT_EQ(series->summary.unusable, 0u);
    for (std::size_t i = 0; i < rec.acc.size(); ++i) {
      const Mat3 c = *staticAttitude(rec.acc[i], rec.field[i], kRefs, m);
      const EulerZyxDeg e = eulerFromMatrix(c);
      EXPECT_EQ(series->euler[i].roll_deg, e.roll_deg);
      EXPECT_EQ(series->euler[i].pitch_deg, e.pitch_deg);
      EXPECT_EQ(series->euler[i].yaw_deg, e.yaw_deg);
      EXPECT_EQ(series->sensor_to_earth[i].coeffs(), quaternionFromMatrix(c).coeffs());
      EXPECT_EQ(series->status[i], PairStatus::kOk);
      EXPECT_EQ(series->quality[i].dip_error_deg,
                assessSample(rec.acc[i], rec.field[i], kRefs).dip_error_deg);
    }
  }
}

TEST(StaticBatch, UnusableAndFlaggedSamplesAreMarkedAndCounted) {
  Recording rec = noisyRecording(10, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rec.acc[2] = Vec3::Zero();                     // free fall
  rec.field[4] = Vec3(nan, 0.0, 0.0);            // a NaN read
  rec.field[6] = 0.2 * rec.acc[6];               // parallel
  rec.field[8] = 1.5 * rec.field[8];             // metal close by
  rec.acc[9] = 1.1 * rec.acc[9];                 // moving
  auto series = computeStaticAttitude(rec.acc, rec.field, kRefs);
  ASSERT_TRUE(series.ok());
  EXPECT_EQ(series->status[2], PairStatus::kGravityUnusable);
  EXPECT_EQ(series->status[4], PairStatus::kFieldUnusable);
  EXPECT_EQ(series->status[6], PairStatus::kParallel);
  EXPECT_EQ(series->summary.unusable, 3u);
  for (std::size_t i : {2u, 4u, 6u}) {
    EXPECT_TRUE(std::isnan(series->euler[i].yaw_deg));
    EXPECT_TRUE(std::isnan(series->sensor_to_earth[i].w()));
  }
  EXPECT_EQ(series->status[8], PairStatus::kOk);  // usable, but not to be trusted
  EXPECT_TRUE(series->quality[8].disturbed);
  EXPECT_TRUE(series->quality[9].moving);
  EXPECT_EQ(series->summary.moving, 2u);      // 2 (free fall) and 9
  EXPECT_EQ(series->summary.disturbed, 4u);   // 2 (no dip), 4 (NaN), 6 (norm and dip), 8
}

TEST(StaticBatch, OnlyTheRequestedOutputsAreComputed) {
  const Recording rec = noisyRecording(100, 2);
  std::vector<EulerZyxDeg> euler(rec.acc.size());
  StaticBatchOutputs out;
  out.euler = euler;
  auto summary = computeStaticAttitudeInto(rec.acc, rec.field, kRefs, {}, out);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary->moving, 0u);  // quality not asked for: not counted
  auto full = computeStaticAttitude(rec.acc, rec.field, kRefs);
  ASSERT_TRUE(full.ok());
  for (std::size_t i = 0; i < euler.size(); ++i)
    EXPECT_EQ(euler[i].yaw_deg, full->euler[i].yaw_deg);
  // Quality only: no rotation is solved, the flags still come.
  std::vector<SampleQuality> quality(rec.acc.size());
  StaticBatchOutputs q_only;
  q_only.quality = quality;
  ASSERT_TRUE(computeStaticAttitudeInto(rec.acc, rec.field, kRefs, {}, q_only).ok());
  EXPECT_EQ(quality[7].field_norm_error, full->quality[7].field_norm_error);
}

TEST(StaticBatch, MismatchedLengthsAndBuffersAreErrors) {
  const Recording rec = noisyRecording(10, 3);
  auto r = computeStaticAttitude(rec.acc, std::span(rec.field).first(9), kRefs);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("9"), std::string::npos);
  std::vector<EulerZyxDeg> small(5);
  StaticBatchOutputs out;
  out.euler = small;
  EXPECT_FALSE(computeStaticAttitudeInto(rec.acc, rec.field, kRefs, {}, out).ok());
  StaticBatchOptions bad;
  bad.confidence.dip_threshold_deg = -1.0;
  auto b = computeStaticAttitude(rec.acc, rec.field, kRefs, bad);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().kind, ErrorKind::kInput);
  // An empty recording is fine and empty.
  auto empty = computeStaticAttitude({}, {}, kRefs);
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->summary.samples, 0u);
}

TEST(StaticBatch, ProgressIsMonotoneAndCancelStops) {
  const std::size_t n = 200000;  // a few progress blocks
  const Recording rec = noisyRecording(n, 4);
  std::vector<double> seen;
  auto ok = computeStaticAttitude(rec.acc, rec.field, kRefs, {}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_TRUE(ok.ok());
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  int calls = 0;
  auto cancelled = computeStaticAttitude(rec.acc, rec.field, kRefs, {}, [&](double) {
    return ++calls < 2;
  });
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().kind, ErrorKind::kCancelled);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace geste::attitude
