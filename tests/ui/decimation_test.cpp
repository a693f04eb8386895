// decimate(): for any visible range and width, each pixel column shows exactly the min and
// max of the samples whose times fall in it (checked against a scan that follows the
// definition, not the implementation), in time order, with at most two points per column.
#include "ui/plot/decimation.h"

#include <QtTest>
#include <random>
#include <vector>

using geste::TimeBase;
using geste::app::columnBoundaries;
using geste::app::decimate;
using geste::app::firstSampleAt;
using geste::app::MinMaxPyramid;
using geste::app::TimeRange;

namespace {

struct Column {
  bool empty = true;
  std::size_t count = 0;
  std::size_t arg_min = 0;
  std::size_t arg_max = 0;
};

// The definition: sample i is in column j when begin + j·w <= t_i < begin + (j+1)·w (the
// last column also takes t_i == end).
std::vector<Column> scanColumns(const std::vector<double>& v, const TimeBase& time, TimeRange r,
                                int columns) {
  std::vector<Column> out(static_cast<std::size_t>(columns));
  const double w = r.spanS() / columns;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double t = time.at(i);
    if (t < r.begin_s || t > r.end_s) continue;
    int j = std::clamp(static_cast<int>((t - r.begin_s) / w), 0, columns - 1);  // a guess
    while (j > 0 && t < r.begin_s + w * j) --j;
    while (j + 1 < columns && t >= r.begin_s + w * (j + 1)) ++j;
    Column& c = out[static_cast<std::size_t>(j)];
    if (c.empty) {
      c = {false, 1, i, i};
    } else {
      ++c.count;
      if (v[i] < v[c.arg_min]) c.arg_min = i;
      if (v[i] > v[c.arg_max]) c.arg_max = i;
    }
  }
  return out;
}

std::vector<double> walk(std::mt19937& prng, std::size_t n) {
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<double> v(n);
  double x = 0.0;
  for (double& value : v) value = (x += step(prng));
  return v;
}

// Checks the bucket-mode output of one decimation against the scan.
void checkAgainstScan(const std::vector<double>& v, const TimeBase& time, TimeRange r,
                      int columns) {
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  QList<QPointF> points;
  decimate(pyramid, time, r, columns, &points);
  QVERIFY(points.size() <= 2 * columns + 2);
  for (qsizetype i = 1; i < points.size(); ++i) QVERIFY(points[i].x() >= points[i - 1].x());

  const std::vector<Column> want = scanColumns(v, time, r, columns);
  std::size_t in_range = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    in_range += time.at(i) >= r.begin_s && time.at(i) <= r.end_s;
  }
  if (in_range <= 2 * static_cast<std::size_t>(columns)) return;  // raw mode: checked elsewhere

  // Points strictly inside the range belong to columns, in order; the neighbours outside
  // are the samples just before and after.
  qsizetype p = 0;
  if (p < points.size() && points[p].x() < r.begin_s) ++p;
  const double w = r.spanS() / columns;
  for (int j = 0; j < columns; ++j) {
    const Column& c = want[static_cast<std::size_t>(j)];
    if (c.empty) continue;
    QVERIFY2(p < points.size(), "a column is missing");
    const double x = r.begin_s + w * (j + 0.5);
    QCOMPARE(points[p].x(), x);
    const bool min_first = c.arg_min <= c.arg_max;
    const double first = min_first ? v[c.arg_min] : v[c.arg_max];
    const double second = min_first ? v[c.arg_max] : v[c.arg_min];
    QCOMPARE(points[p].y(), first);
    ++p;
    if (c.count > 1) {  // one point for a column of one sample, two otherwise
      QVERIFY2(p < points.size(), "a column's second point is missing");
      QCOMPARE(points[p].x(), x);
      QCOMPARE(points[p].y(), second);
      ++p;
    }
  }
  if (p < points.size()) {
    QVERIFY(points[p].x() > r.end_s);
    ++p;
  }
  QCOMPARE(p, points.size());
}

}  // namespace

class DecimationTest : public QObject {
  Q_OBJECT

 private slots:
  void columnsMatchScanOnRandomRanges();
  void columnsMatchScanOnIrregularTimesWithGaps();
  void fullRangeIsTwoPointsPerColumn();
  void fewSamplesAreDrawnAsTheyAre();
  void degenerateInputsGiveNothingOrNeighbours();
  void firstSampleAtAgreesWithTheTimes();
  void columnBoundariesPartitionTheSamples();
};

void DecimationTest::columnsMatchScanOnRandomRanges() {
  std::mt19937 prng(42);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(50, 30000)(prng);
    const double rate = std::uniform_real_distribution<double>(1.0, 2000.0)(prng);
    const double start = std::uniform_real_distribution<double>(-5.0, 5.0)(prng);
    const TimeBase time = TimeBase::uniform(rate, start, n);
    const std::vector<double> v = walk(prng, n);
    // Ranges inside, across either edge, and wider than the data.
    const double duration = n / rate;
    std::uniform_real_distribution<double> at(start - 0.2 * duration, start + 1.2 * duration);
    double a = at(prng);
    double b = at(prng);
    if (a > b) std::swap(a, b);
    if (b - a < 1e-9) b = a + 1.0 / rate;
    const int columns = std::uniform_int_distribution<int>(1, 700)(prng);
    checkAgainstScan(v, time, {a, b}, columns);
    if (QTest::currentTestFailed()) {
      qWarning("trial %d: n=%zu rate=%g range=[%g, %g] columns=%d", trial, n, rate, a, b, columns);
      return;
    }
  }
}

void DecimationTest::columnsMatchScanOnIrregularTimesWithGaps() {
  std::mt19937 prng(3);
  std::exponential_distribution<double> step(1000.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> times(8000);
    double t = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      t += step(prng) + (i % 1500 == 0 ? 0.5 : 0.0);  // a gap now and then: empty columns
      times[i] = t;
    }
    const TimeBase time = TimeBase::explicitTimes(times);
    const std::vector<double> v = walk(prng, times.size());
    const double a = std::uniform_real_distribution<double>(0.0, 0.5 * t)(prng);
    const double b = std::uniform_real_distribution<double>(a + 0.1, t)(prng);
    checkAgainstScan(v, time, {a, b}, std::uniform_int_distribution<int>(50, 900)(prng));
    if (QTest::currentTestFailed()) return;
  }
}

void DecimationTest::fullRangeIsTwoPointsPerColumn() {
  std::mt19937 prng(11);
  const std::size_t n = 1'000'000;
  const TimeBase time = TimeBase::uniform(1000.0, 0.0, n);
  const std::vector<double> v = walk(prng, n);
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  QList<QPointF> points;
  decimate(pyramid, time, {0.0, time.at(n - 1)}, 1600, &points);
  QCOMPARE(points.size(), qsizetype{2 * 1600});  // no neighbours outside: the range is all
  checkAgainstScan(v, time, {0.0, time.at(n - 1)}, 1600);
}

void DecimationTest::fewSamplesAreDrawnAsTheyAre() {
  const TimeBase time = TimeBase::uniform(100.0, 0.0, 1000);
  std::vector<double> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i * i % 17);
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  QList<QPointF> points;
  // 0.995 s .. 1.505 s holds samples 100..150 (51 samples) on 400 columns.
  decimate(pyramid, time, {0.995, 1.505}, 400, &points);
  QCOMPARE(points.size(), qsizetype{53});  // plus the neighbours 99 and 151
  for (qsizetype k = 0; k < points.size(); ++k) {
    const std::size_t i = 99 + static_cast<std::size_t>(k);
    QCOMPARE(points[k].x(), time.at(i));
    QCOMPARE(points[k].y(), v[i]);
  }
}

void DecimationTest::degenerateInputsGiveNothingOrNeighbours() {
  const TimeBase time = TimeBase::uniform(10.0, 0.0, 100);
  const std::vector<double> v(100, 2.0);
  const MinMaxPyramid pyramid = MinMaxPyramid::build(v);
  QList<QPointF> points{{1.0, 1.0}};
  decimate(pyramid, time, {0.0, 9.9}, 0, &points);
  QVERIFY(points.isEmpty());
  decimate(pyramid, time, {5.0, 5.0}, 100, &points);
  QVERIFY(points.isEmpty());
  decimate(pyramid, time, {20.0, 30.0}, 100, &points);  // after the data: the last sample
  QCOMPARE(points.size(), qsizetype{1});
  QCOMPARE(points[0].x(), time.at(99));
  decimate(pyramid, time, {-30.0, -20.0}, 100, &points);  // before it: the first
  QCOMPARE(points.size(), qsizetype{1});
  QCOMPARE(points[0].x(), 0.0);
  const MinMaxPyramid empty = MinMaxPyramid::build({});
  decimate(empty, TimeBase::uniform(10.0, 0.0, 0), {0.0, 1.0}, 100, &points);
  QVERIFY(points.isEmpty());
}

void DecimationTest::firstSampleAtAgreesWithTheTimes() {
  std::mt19937 prng(5);
  for (const double rate : {3.0, 200.0, 1000.0, 1.0 / 3.0, 44100.0}) {
    const TimeBase time = TimeBase::uniform(rate, 0.1, 5000);
    std::uniform_int_distribution<std::size_t> pick(0, 4999);
    for (int k = 0; k < 300; ++k) {
      // Exactly at a sample time, and between samples.
      const std::size_t i = pick(prng);
      const double ts[] = {time.at(i), time.at(i) + 0.37 / rate, time.at(0) - 1.0,
                           time.at(4999) + 1.0};
      for (const double t : ts) {
        std::size_t want = 0;
        while (want < time.size() && time.at(want) < t) ++want;
        std::size_t want_after = 0;
        while (want_after < time.size() && time.at(want_after) <= t) ++want_after;
        QCOMPARE(firstSampleAt(time, t), want);
        QCOMPARE(firstSampleAt(time, t, true), want_after);
      }
    }
  }
}

void DecimationTest::columnBoundariesPartitionTheSamples() {
  const TimeBase time = TimeBase::uniform(1000.0, 0.0, 10000);
  const std::vector<std::size_t> b = columnBoundaries(time, {1.0, 2.0}, 7);
  QCOMPARE(b.size(), std::size_t{8});
  QCOMPARE(b.front(), std::size_t{1000});
  QCOMPARE(b.back(), std::size_t{2001});  // t = 2.000 s is in the last column
  for (std::size_t j = 1; j < b.size(); ++j) QVERIFY(b[j] >= b[j - 1]);
}

QTEST_GUILESS_MAIN(DecimationTest)
#include "decimation_test.moc"
