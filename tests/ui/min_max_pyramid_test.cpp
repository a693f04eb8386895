// MinMaxPyramid: every range query equals a left-to-right scan (min, max, and which comes
// first), and the pyramid stays small next to the channel it indexes.
#include "ui/plot/min_max_pyramid.h"

#include <QtTest>
#include <random>
#include <vector>

using geste::app::MinMax;
using geste::app::MinMaxPyramid;

namespace {

// The oracle: a plain scan, first occurrences winning ties.
MinMax scan(const std::vector<double>& v, std::size_t first, std::size_t last) {
  std::size_t arg_min = first;
  std::size_t arg_max = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    if (v[i] < v[arg_min]) arg_min = i;
    if (v[i] > v[arg_max]) arg_max = i;
  }
  return {v[arg_min], v[arg_max], arg_min <= arg_max};
}

// Smooth, noisy, or quantised to a few levels (many ties), by `kind`.
std::vector<double> signal(std::mt19937& prng, std::size_t n, int kind) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> level(0, 3);
  std::vector<double> v(n);
  double walk = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    walk += noise(prng);
    v[i] = kind == 0 ? walk : kind == 1 ? noise(prng) : static_cast<double>(level(prng));
  }
  return v;
}

}  // namespace

class MinMaxPyramidTest : public QObject {
  Q_OBJECT

 private slots:
  void rangeMatchesScanOnRandomRanges();
  void rangeMatchesScanAtEdges();
  void shortChannelsNeedNoLevels();
  void memoryIsHalfTheChannel();
  void buildCanBeCancelled();
};

void MinMaxPyramidTest::rangeMatchesScanOnRandomRanges() {
  std::mt19937 prng(42);
  const std::size_t sizes[] = {9, 63, 64, 65, 1000, 4096, 4097, 20011};
  for (const std::size_t n : sizes) {
    for (int kind = 0; kind < 3; ++kind) {
      const std::vector<double> v = signal(prng, n, kind);
      const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
      std::uniform_int_distribution<std::size_t> pick(0, n - 1);
      for (int trial = 0; trial < 400; ++trial) {
        std::size_t a = pick(prng);
        std::size_t b = pick(prng);
        if (a > b) std::swap(a, b);
        ++b;
        const MinMax got = pyramid.range(a, b);
        const MinMax want = scan(v, a, b);
        QCOMPARE(got.min, want.min);
        QCOMPARE(got.max, want.max);
        QVERIFY2(got.min_first == want.min_first,
                 qPrintable(QStringLiteral("order of [%1, %2) of %3 (kind %4)")
                                .arg(a)
                                .arg(b)
                                .arg(n)
                                .arg(kind)));
      }
    }
  }
}

void MinMaxPyramidTest::rangeMatchesScanAtEdges() {
  std::mt19937 prng(7);
  const std::vector<double> v = signal(prng, 1 << 12, 1);
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  const std::size_t n = v.size();
  // The whole channel, single samples, and ranges starting or ending at block boundaries.
  std::vector<std::pair<std::size_t, std::size_t>> ranges = {{0, n}, {0, 1}, {n - 1, n}};
  for (std::size_t k = 1; k < 12; ++k) {
    const std::size_t block = std::size_t{1} << k;
    ranges.push_back({0, block});
    ranges.push_back({block, n});
    ranges.push_back({block - 1, block + 1});
    ranges.push_back({n - block, n});
    ranges.push_back({block + 3, 2 * block + 5 <= n ? 2 * block + 5 : n});
  }
  for (const auto& [a, b] : ranges) {
    const MinMax got = pyramid.range(a, b);
    const MinMax want = scan(v, a, b);
    QCOMPARE(got.min, want.min);
    QCOMPARE(got.max, want.max);
    QCOMPARE(got.min_first, want.min_first);
  }
}

void MinMaxPyramidTest::shortChannelsNeedNoLevels() {
  const std::vector<double> v = {3.0, -1.0, 4.0, 1.0, -5.0};
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  QCOMPARE(pyramid.levelCount(), std::size_t{0});
  const MinMax all = pyramid.range(0, v.size());
  QCOMPARE(all.min, -5.0);
  QCOMPARE(all.max, 4.0);
  QVERIFY(!all.min_first);
  const MinMax one = pyramid.range(2, 3);
  QCOMPARE(one.min, 4.0);
  QCOMPARE(one.max, 4.0);
}

void MinMaxPyramidTest::memoryIsHalfTheChannel() {
  // One hour at 1 kHz: the pyramid must not double the session's memory (the goal: ≤ ~2×
  // of one channel); by construction (blocks of 8, 32, 128, ...) it is ≈ 0.35×.
  const std::size_t n = 3'600'000;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i % 1013) * 0.001;
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  const double channel_bytes = static_cast<double>(n * sizeof(double));
  const double ratio = static_cast<double>(pyramid.memoryBytes()) / channel_bytes;
  qInfo("pyramid / channel memory = %.3f", ratio);
  QVERIFY(ratio <= 0.6);
  QVERIFY(ratio >= 0.3);  // it really holds the levels
  QCOMPARE(pyramid.range(0, n).max, 1.012);
}

void MinMaxPyramidTest::buildCanBeCancelled() {
  std::vector<double> v(100'000, 1.0);
  int calls = 0;
  double last = -1.0;
  bool monotonic = true;
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v, [&](double f) {
    monotonic = monotonic && f >= last;
    last = f;
    return ++calls < 3;
  });
  QVERIFY(pyramid.isCancelled());
  QCOMPARE(calls, 3);
  QVERIFY(monotonic);
  QCOMPARE(pyramid.memoryBytes(), std::size_t{0});
}

QTEST_GUILESS_MAIN(MinMaxPyramidTest)
#include "min_max_pyramid_test.moc"
