// Range statistics and sample lookup: RangeStatsIndex against a brute-force long-double scan on
// seeded random data (random ranges crossing block edges, tiny and whole), the precision on a
// 5 V level with 0.2 mV noise, and nearestSample / samplesIn against linear scans. Angle curves:
// the circular variant against analysis::circularStats of each range (itself checked against a
// long-double computation in tests/core/analysis) on series that sit at the ±180° seam, wander
// across it, and turn round and round, and the still sensor upside down.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "ui/models/curve_readout.h"
#include "ui/models/range_stats.h"

using namespace geste;
using namespace geste::app;

namespace {

struct Exact {
  long double mean = 0, std = 0, min = 0, max = 0, rms = 0;
};
Exact exact(const std::vector<double>& v, std::size_t first, std::size_t last) {
  Exact e;
  long double sum = 0, sq = 0;
  e.min = std::numeric_limits<long double>::infinity();
  e.max = -e.min;
  for (std::size_t i = first; i < last; ++i) {
    sum += v[i];
    sq += static_cast<long double>(v[i]) * v[i];
    e.min = std::min<long double>(e.min, v[i]);
    e.max = std::max<long double>(e.max, v[i]);
  }
  const long double n = static_cast<long double>(last - first);
  e.mean = sum / n;
  long double m2 = 0;
  for (std::size_t i = first; i < last; ++i) m2 += (v[i] - e.mean) * (v[i] - e.mean);
  e.std = std::sqrt(m2 / n);
  e.rms = std::sqrt(sq / n);
  return e;
}

bool near(double got, long double want, double rel) {
  return std::abs(static_cast<long double>(got) - want) <=
         rel * std::max<long double>(1.0L, std::abs(want));
}

}  // namespace

class ToolsRangeStatsTest : public QObject {
  Q_OBJECT

 private slots:
  void indexMatchesABruteForceScanOnRandomRanges();
  void smallNoiseOnALargeLevelKeepsItsSigma();
  void emptyAndClampedRanges();
  void rmsSquaredIsMeanSquaredPlusVariance();
  void nearestSampleMatchesALinearScan();
  void samplesInIncludesBothEnds();
  void unitComesFromTheAxisTitle();
  void angleIndexMatchesTheCircularScanOnRandomRanges();
  void upsideDownStillSensorIsAt180NotAt0();
  void angleRangesWithoutAMeanSayUndefined();
  void aNonFiniteAngleSpoilsOnlyTheRangesHoldingIt();
  void wrappedAnglesAreRollAndYaw();
};

void ToolsRangeStatsTest::indexMatchesABruteForceScanOnRandomRanges() {
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::size_t n = 20 * RangeStatsIndex::kBlockSamples + 317;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 2.5 + std::sin(i * 1e-3) + 0.1 * noise(prng);
  const RangeStatsIndex index = RangeStatsIndex::build(v);
  std::uniform_int_distribution<std::size_t> pick(0, n);
  for (int trial = 0; trial < 300; ++trial) {
    std::size_t a = pick(prng), b = pick(prng);
    if (a > b) std::swap(a, b);
    if (a == b) continue;
    const RangeStats s = index.stats(a, b);
    const Exact e = exact(v, a, b);
    QCOMPARE(s.count, b - a);
    QVERIFY(near(s.mean, e.mean, 1e-13));
    QVERIFY2(near(s.std, e.std, 1e-10), qPrintable(QStringLiteral("[%1, %2)").arg(a).arg(b)));
    QCOMPARE(s.min, static_cast<double>(e.min));
    QCOMPARE(s.max, static_cast<double>(e.max));
    QVERIFY(near(s.rms, e.rms, 1e-13));
    // The one-pass reference gives the same.
    const RangeStats ref = computeRangeStats(std::span<const double>(v).subspan(a, b - a));
    QVERIFY(near(ref.std, e.std, 1e-10));
  }
  // The whole series and one block exactly.
  const Exact all = exact(v, 0, n);
  QVERIFY(near(index.stats(0, n).std, all.std, 1e-10));
  const Exact block = exact(v, RangeStatsIndex::kBlockSamples, 2 * RangeStatsIndex::kBlockSamples);
  QVERIFY(near(index.stats(RangeStatsIndex::kBlockSamples, 2 * RangeStatsIndex::kBlockSamples).std,
               block.std, 1e-10));
}

void ToolsRangeStatsTest::smallNoiseOnALargeLevelKeepsItsSigma() {
  // A supply at 5 V with 0.2 mV of noise over a one-hour 1 kHz session's length: Σx² − n·mean²
  // would lose the σ; the block index must keep it to a part in a million.
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 2e-4);
  std::vector<double> v(3'600'000);
  for (double& x : v) x = 5.0 + noise(prng);
  const RangeStatsIndex index = RangeStatsIndex::build(v);
  const Exact e = exact(v, 1234, v.size() - 77);
  const RangeStats s = index.stats(1234, v.size() - 77);
  QVERIFY2(near(s.std, e.std, 1e-6 * 2e-4),
           qPrintable(QStringLiteral("%1 vs %2").arg(s.std, 0, 'g', 17).arg(double(e.std), 0, 'g',
                                                                            17)));
  QVERIFY(near(s.mean, e.mean, 1e-14));
}

void ToolsRangeStatsTest::emptyAndClampedRanges() {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  const RangeStatsIndex index = RangeStatsIndex::build(v);
  QCOMPARE(index.stats(2, 2).count, std::size_t{0});
  QCOMPARE(index.stats(3, 1).count, std::size_t{0});
  const RangeStats clamped = index.stats(2, 100);
  QCOMPARE(clamped.count, std::size_t{2});
  QCOMPARE(clamped.mean, 3.5);
  QCOMPARE(clamped.std, 0.5);
  QCOMPARE(clamped.min, 3.0);
  QCOMPARE(clamped.max, 4.0);
  QCOMPARE(computeRangeStats({}).count, std::size_t{0});
}

void ToolsRangeStatsTest::rmsSquaredIsMeanSquaredPlusVariance() {
  // σ with divisor n (numpy's default), so the three numbers shown agree.
  const std::vector<double> v{-1.0, 1.0, 3.0};
  const RangeStats s = computeRangeStats(v);
  QCOMPARE(s.mean, 1.0);
  QVERIFY(std::abs(s.std - std::sqrt(8.0 / 3.0)) < 1e-15);
  QVERIFY(std::abs(s.rms - std::sqrt(11.0 / 3.0)) < 1e-15);
  QVERIFY(std::abs(s.rms * s.rms - (s.mean * s.mean + s.std * s.std)) < 1e-14);
}

void ToolsRangeStatsTest::nearestSampleMatchesALinearScan() {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> step(0.001, 0.02);
  std::vector<double> t(500);
  double now = 3.0;
  for (double& x : t) x = (now += step(prng));
  const TimeBase irregular = TimeBase::explicitTimes(t);
  const TimeBase uniform = TimeBase::uniform(200.0, 1.0, 400);
  for (const TimeBase* time : {&irregular, &uniform}) {
    std::uniform_real_distribution<double> at(time->at(0), time->at(time->size() - 1));
    for (int trial = 0; trial < 500; ++trial) {
      const double q = at(prng);
      std::size_t best = 0;
      for (std::size_t i = 1; i < time->size(); ++i) {
        if (std::abs(time->at(i) - q) < std::abs(time->at(best) - q)) best = i;
      }
      QCOMPARE(*nearestSample(*time, q), best);
    }
    QVERIFY(!nearestSample(*time, time->at(0) - 1e-6));
    QVERIFY(!nearestSample(*time, time->at(time->size() - 1) + 1e-6));
    QCOMPARE(*nearestSample(*time, time->at(0)), std::size_t{0});
  }
  // A tie goes to the earlier sample.
  const TimeBase two = TimeBase::explicitTimes({0.0, 1.0});
  QCOMPARE(*nearestSample(two, 0.5), std::size_t{0});
  QVERIFY(!nearestSample(TimeBase::explicitTimes({}), 0.0));
}

void ToolsRangeStatsTest::samplesInIncludesBothEnds() {
  const TimeBase time = TimeBase::uniform(10.0, 0.0, 100);  // 0.0, 0.1, ... 9.9
  const auto [first, last] = samplesIn(time, {1.0, 2.0});
  QCOMPARE(first, std::size_t{10});
  QCOMPARE(last, std::size_t{21});  // 2.0 included
  const auto [f2, l2] = samplesIn(time, {1.05, 1.09});
  QCOMPARE(f2, l2);  // between two samples: none
  const auto [f3, l3] = samplesIn(time, {-5.0, 50.0});
  QCOMPARE(f3, std::size_t{0});
  QCOMPARE(l3, std::size_t{100});
}

void ToolsRangeStatsTest::unitComesFromTheAxisTitle() {
  QCOMPARE(unitOfAxisTitle(QStringLiteral("Voltage (V)")), QStringLiteral("V"));
  QCOMPARE(unitOfAxisTitle(QStringLiteral("Acceleration (m/s²)")), QStringLiteral("m/s²"));
  QCOMPARE(unitOfAxisTitle(QStringLiteral("Value")), QString());
  QCOMPARE(unitOfAxisTitle(QStringLiteral("Angle (deg) ")), QStringLiteral("deg"));
}

namespace {

double wrap(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

double angleBetween(double a, double b) { return wrap(a - b); }

// The index's answer for [a, b) against the one-pass circular statistics of the same samples.
void checkAngleRange(const RangeStatsIndex& index, const std::vector<double>& v, std::size_t a,
                     std::size_t b) {
  const RangeStats s = index.stats(a, b);
  const analysis::CircularStats want =
      analysis::circularStats(std::span<const double>(v).subspan(a, b - a));
  const QString where = QStringLiteral("[%1, %2)").arg(a).arg(b);
  QVERIFY2(s.circular.has_value(), qPrintable(where));
  const analysis::CircularStats& got = *s.circular;
  QCOMPARE(got.count, b - a);
  QCOMPARE(s.count, b - a);
  QVERIFY2(got.mean_defined == want.mean_defined, qPrintable(where));
  QVERIFY2(std::abs(got.resultant_length - want.resultant_length) < 1e-12, qPrintable(where));
  if (!want.mean_defined) {
    QVERIFY(std::isnan(s.mean) && std::isnan(s.std) && std::isnan(s.min) && std::isnan(s.max));
    return;
  }
  const double tol = 1e-9;
  QVERIFY2(std::abs(angleBetween(got.mean_deg, want.mean_deg)) < tol, qPrintable(where));
  QVERIFY2(std::abs(got.std_deg - want.std_deg) < tol,
           qPrintable(where + QStringLiteral(" σ %1 vs %2").arg(got.std_deg).arg(want.std_deg)));
  QVERIFY2(std::abs(got.offset_mean_deg - want.offset_mean_deg) < tol, qPrintable(where));
  QVERIFY2(std::abs(got.min_offset_deg - want.min_offset_deg) < tol, qPrintable(where));
  QVERIFY2(std::abs(got.max_offset_deg - want.max_offset_deg) < tol, qPrintable(where));
  QVERIFY(std::abs(angleBetween(got.min_deg, want.min_deg)) < tol);
  QVERIFY(std::abs(angleBetween(got.max_deg, want.max_deg)) < tol);
  // The fields the Inspector shows hold the circular numbers.
  QCOMPARE(s.mean, got.mean_deg);
  QCOMPARE(s.std, got.std_deg);
  QCOMPARE(s.min, got.mean_deg + got.min_offset_deg);
  QCOMPARE(s.max, got.mean_deg + got.max_offset_deg);
  QVERIFY(s.min <= s.mean && s.mean <= s.max);
}

}  // namespace

void ToolsRangeStatsTest::angleIndexMatchesTheCircularScanOnRandomRanges() {
  std::mt19937 prng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = 24 * RangeStatsIndex::kBlockSamples + 517;
  // Four series, each wrapped to (−180, 180]: noise at the seam; a random walk that wanders
  // across it and back; a spin of a few turns; a still 170° with bursts to its antipode.
  std::vector<std::vector<double>> series(4, std::vector<double>(n));
  double walk = 175.0;
  for (std::size_t i = 0; i < n; ++i) {
    series[0][i] = wrap(180.0 + 0.02 * normal(prng));
    walk += 0.4 * normal(prng);
    series[1][i] = wrap(walk);
    series[2][i] = wrap(-90.0 + 2000.0 * static_cast<double>(i) / n + 0.5 * normal(prng));
    const bool burst = (i / 700) % 9 == 4;
    series[3][i] = wrap((burst ? -10.0 : 170.0) + 0.3 * normal(prng));
  }
  std::uniform_int_distribution<std::size_t> pick(0, n);
  for (const std::vector<double>& v : series) {
    const RangeStatsIndex index = RangeStatsIndex::build(v, CurveScale::kWrappedAngleDeg);
    QCOMPARE(index.scale(), CurveScale::kWrappedAngleDeg);
    for (int trial = 0; trial < 150; ++trial) {
      std::size_t a = pick(prng), b = pick(prng);
      if (a > b) std::swap(a, b);
      if (a == b) continue;
      checkAngleRange(index, v, a, b);
      if (QTest::currentTestFailed()) return;
    }
    checkAngleRange(index, v, 0, n);
    checkAngleRange(index, v, RangeStatsIndex::kBlockSamples, 3 * RangeStatsIndex::kBlockSamples);
    checkAngleRange(index, v, 5, 6);
    // The linear numbers of an angle index are those of a linear index, but for the four the
    // circular ones replace.
    const RangeStats linear = RangeStatsIndex::build(v).stats(100, n - 100);
    const RangeStats angle = index.stats(100, n - 100);
    QCOMPARE(angle.rms, linear.rms);
    QVERIFY(!linear.circular.has_value());
  }
}

void ToolsRangeStatsTest::upsideDownStillSensorIsAt180NotAt0() {
  // The roll of a still sensor upside down through a 2 Hz low-pass: 180° ± 0.016°, every
  // other sample on the far side of the seam. Linear statistics report it at ≈ 0° ± 180°.
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.016);
  std::vector<double> roll(10 * RangeStatsIndex::kBlockSamples + 11);
  for (double& r : roll) r = wrap(180.0 + noise(prng));
  const RangeStats linear = RangeStatsIndex::build(roll).stats(3, roll.size() - 3);
  QVERIFY(linear.std > 170.0);
  const RangeStats s =
      RangeStatsIndex::build(roll, CurveScale::kWrappedAngleDeg).stats(3, roll.size() - 3);
  QVERIFY(s.circular && s.circular->mean_defined);
  QVERIFY(std::abs(angleBetween(s.mean, 180.0)) < 0.002);
  QVERIFY(std::abs(s.std - 0.016) < 0.001);
  QVERIFY(s.max - s.min < 0.2);
  QVERIFY(s.circular->min_deg > 179.9 && s.circular->max_deg < -179.9);  // the arc's ends
  QCOMPARE(computeRangeStats(roll, CurveScale::kWrappedAngleDeg).count, roll.size());
}

void ToolsRangeStatsTest::angleRangesWithoutAMeanSayUndefined() {
  // Four quarter turns repeated: every range of a multiple of four samples cancels out.
  std::vector<double> v(3 * RangeStatsIndex::kBlockSamples);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = wrap(-90.0 + 90.0 * static_cast<double>(i % 4));
  const RangeStatsIndex index = RangeStatsIndex::build(v, CurveScale::kWrappedAngleDeg);
  for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{0, v.size()}, {4, 2052}, {1, 9}}) {
    const RangeStats s = index.stats(a, b);
    QCOMPARE(s.count, b - a);
    QVERIFY(s.circular && !s.circular->mean_defined);
    QVERIFY(std::isnan(s.mean) && std::isnan(s.std) && std::isnan(s.min) && std::isnan(s.max));
  }
  const RangeStats some = index.stats(0, 2051);  // three left over: a mean exists
  QVERIFY(some.circular && some.circular->mean_defined);
  QCOMPARE(index.stats(7, 7).count, std::size_t{0});
}

void ToolsRangeStatsTest::aNonFiniteAngleSpoilsOnlyTheRangesHoldingIt() {
  std::vector<double> v(6 * RangeStatsIndex::kBlockSamples, 10.0);
  const std::size_t bad = 3 * RangeStatsIndex::kBlockSamples + 5;
  v[bad] = std::nan("");
  const RangeStatsIndex index = RangeStatsIndex::build(v, CurveScale::kWrappedAngleDeg);
  QVERIFY(!index.stats(0, v.size()).circular->mean_defined);
  QVERIFY(!index.stats(bad, bad + 1).circular->mean_defined);
  const RangeStats before = index.stats(0, bad);
  QVERIFY(before.circular->mean_defined);
  QVERIFY(std::abs(before.mean - 10.0) < 1e-12);
  const RangeStats after = index.stats(bad + 1, v.size());
  QVERIFY(after.circular->mean_defined);
  QVERIFY(std::abs(after.mean - 10.0) < 1e-12);
}

void ToolsRangeStatsTest::wrappedAnglesAreRollAndYaw() {
  QCOMPARE(curveScaleOfColumn("roll_deg"), CurveScale::kWrappedAngleDeg);
  QCOMPARE(curveScaleOfColumn("yaw_deg"), CurveScale::kWrappedAngleDeg);
  for (const char* linear : {"pitch_deg", "theta_deg", "dip_error_deg", "ax (V)", "q_w", ""}) {
    QCOMPARE(curveScaleOfColumn(linear), CurveScale::kLinear);
  }
}

QTEST_MAIN(ToolsRangeStatsTest)
#include "tools_range_stats_test.moc"
