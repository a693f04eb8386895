// Range statistics and sample lookup: RangeStatsIndex against a brute-force long-double scan on
// seeded random data (random ranges crossing block edges, tiny and whole), the precision on a
// 5 V level with 0.2 mV noise, and nearestSample / samplesIn against linear scans.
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

QTEST_MAIN(ToolsRangeStatsTest)
#include "tools_range_stats_test.moc"
