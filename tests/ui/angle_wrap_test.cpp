// breakAtWraps: a wrapped angle's line is cut where it crosses ±180°, never drawn across the
// chart. Checked on the still sensor upside down (no vertical comb), on seeded random walks
// (the runs, shifted back by their turns, give the original curve, point for point, and the
// wrapped and unwrapped inputs agree), on a spin against the analytic crossing times, on a
// pixel column that holds more than a turn, and on the edge cases (a step of exactly 180°,
// a crossing at a point, a NaN gap).
#include <QtTest>
#include <cmath>
#include <random>
#include <vector>

#include "ui/plot/angle_wrap.h"

using namespace geste::app;

namespace {

double wrap(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

// Every step inside every run is short (no line across the chart) and every y is on the chart.
bool noStepAcross(const PolylineRuns& runs, double largest_step) {
  for (std::size_t k = 0; k < runs.runCount(); ++k) {
    const auto run = runs.run(k);
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (run[i].y < -180.0 || run[i].y > 180.0) return false;
      if (i > 0 && std::abs(run[i].y - run[i - 1].y) > largest_step) return false;
      if (i > 0 && run[i].x < run[i - 1].x) return false;
    }
  }
  return true;
}

}  // namespace

class AngleWrapTest : public QObject {
  Q_OBJECT

 private slots:
  void upsideDownStillSensorDrawsNoComb();
  void runsGiveBackTheCurveOnRandomWalks();
  void aSpinCrossesWhereTheAngleReaches180();
  void aColumnHoldingMoreThanATurnDrawsTheWholeHeight();
  void edgeCases();
};

void AngleWrapTest::upsideDownStillSensorDrawsNoComb() {
  // Decimated points of a roll at 180° ± 0.02°: min and max per column, on both sides of the
  // seam in most columns.
  std::mt19937 prng(42);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<PlotPoint> points;
  for (int column = 0; column < 800; ++column) {
    points.push_back({column * 0.01, wrap(180.0 - std::abs(noise(prng)))});
    points.push_back({column * 0.01, wrap(180.0 + std::abs(noise(prng)))});
  }
  const PolylineRuns runs = breakAtWraps(points, AngleSamples::kWrapped);
  QVERIFY(runs.runCount() > 100);  // it does cross, often
  QVERIFY(noStepAcross(runs, 0.2));
  for (const PlotPoint& p : runs.points) QVERIFY(std::abs(p.y) > 179.8);
  // Drawn as given, the steps would span the chart.
  double largest = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    largest = std::max(largest, std::abs(points[i].y - points[i - 1].y));
  }
  QVERIFY(largest > 359.0);
}

void AngleWrapTest::runsGiveBackTheCurveOnRandomWalks() {
  std::mt19937 prng(42);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_real_distribution<double> scale(0.5, 60.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double s = scale(prng);
    std::vector<PlotPoint> unwrapped, wrapped;
    double u = 360.0 * (trial % 7) - 900.0 + 10.0 * step(prng);
    for (int i = 0; i < 2000; ++i) {
      double d = s * step(prng);
      while (std::abs(d) >= 180.0) d = s * step(prng);  // the wrapped form is then unambiguous
      u += d;
      unwrapped.push_back({i * 0.005, u});
      wrapped.push_back({i * 0.005, wrap(u)});
    }
    const PolylineRuns a = breakAtWraps(unwrapped, AngleSamples::kUnwrapped);
    const PolylineRuns b = breakAtWraps(wrapped, AngleSamples::kWrapped);
    QVERIFY(noStepAcross(a, 180.0));
    // The same runs from either input (rounding of the lifted values aside).
    QCOMPARE(a.runCount(), b.runCount());
    QCOMPARE(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      QVERIFY(std::abs(a.points[i].x - b.points[i].x) < 1e-9);
      QVERIFY(std::abs(a.points[i].y - b.points[i].y) < 1e-9);
    }
    // Run k lies in one turn: every original point is in some run, in order, at its wrapped
    // value, and lifting the runs turn by turn gives the unwrapped curve back.
    std::size_t next = 0;
    std::size_t crossings = 0;
    for (std::size_t k = 0; k < a.runCount(); ++k) {
      const auto run = a.run(k);
      if (k > 0) {
        const PlotPoint& end = a.run(k - 1).back();
        QCOMPARE(std::abs(end.y), 180.0);    // a run ends on an edge ...
        QCOMPARE(run.front().x, end.x);      // ... where the next starts,
        QCOMPARE(run.front().y, -end.y);     // on the other edge
        ++crossings;
      }
      for (const PlotPoint& p : run) {
        if (next < unwrapped.size() && p.x == unwrapped[next].x) {
          QVERIFY(std::abs(p.y - wrap(unwrapped[next].y)) < 1e-9 ||
                  std::abs(std::abs(p.y) - 180.0) < 1e-9);
          ++next;
        }
      }
    }
    QCOMPARE(next, unwrapped.size());
    // As many crossings as the curve has boundaries between consecutive points.
    std::size_t want = 0;
    for (std::size_t i = 1; i < unwrapped.size(); ++i) {
      const double lo = std::min(unwrapped[i - 1].y, unwrapped[i].y);
      const double hi = std::max(unwrapped[i - 1].y, unwrapped[i].y);
      for (double bnd = 180.0 + 360.0 * std::floor((lo - 180.0) / 360.0); bnd <= hi; bnd += 360.0) {
        if (lo < bnd && bnd < hi) ++want;
      }
    }
    QCOMPARE(crossings, want);
  }
}

void AngleWrapTest::aSpinCrossesWhereTheAngleReaches180() {
  // u = 100 t [deg], t in [0, 20]: crossings at u = 180, 540, 900, ... i.e. t = 1.8 + 3.6 j.
  std::vector<PlotPoint> points;
  for (int i = 0; i <= 200; ++i) points.push_back({0.1 * i, 10.0 * i});
  const PolylineRuns runs = breakAtWraps(points, AngleSamples::kUnwrapped);
  QCOMPARE(runs.runCount(), std::size_t{7});  // 180, 540, 900, 1260, 1620, 1980
  for (std::size_t k = 1; k < runs.runCount(); ++k) {
    const PlotPoint& start = runs.run(k).front();
    QVERIFY(std::abs(start.x - (1.8 + 3.6 * static_cast<double>(k - 1))) < 1e-12);
    QCOMPARE(start.y, -180.0);
  }
  // The same from the wrapped points (10° steps).
  std::vector<PlotPoint> wrapped = points;
  for (PlotPoint& p : wrapped) p.y = wrap(p.y);
  QCOMPARE(breakAtWraps(wrapped, AngleSamples::kWrapped).runCount(), std::size_t{7});
  // Turning the other way: the runs end at −180° and start at +180°.
  for (PlotPoint& p : points) p.y = -p.y;
  const PolylineRuns back = breakAtWraps(points, AngleSamples::kUnwrapped);
  QCOMPARE(back.runCount(), std::size_t{7});
  QCOMPARE(back.run(0).back().y, -180.0);
  QCOMPARE(back.run(1).front().y, 180.0);
}

void AngleWrapTest::aColumnHoldingMoreThanATurnDrawsTheWholeHeight() {
  // One column's min and max of an unwrapped curve, 0° and 800°: the samples covered the circle
  // twice, so the column is drawn from 0° up through two whole heights to 80°.
  const std::vector<PlotPoint> points{{0.0, -20.0}, {1.0, 0.0}, {1.0, 800.0}, {2.0, 790.0}};
  const PolylineRuns runs = breakAtWraps(points, AngleSamples::kUnwrapped);
  QCOMPARE(runs.runCount(), std::size_t{3});
  const auto middle = runs.run(1);
  QCOMPARE(middle.size(), std::size_t{2});
  QCOMPARE(middle[0].y, -180.0);
  QCOMPARE(middle[1].y, 180.0);
  QCOMPARE(middle[0].x, 1.0);
  QCOMPARE(runs.run(2).back().y, 70.0);
  QVERIFY(std::abs(runs.run(2)[1].y - 80.0) < 1e-9);
}

void AngleWrapTest::edgeCases() {
  QCOMPARE(breakAtWraps({}, AngleSamples::kWrapped).runCount(), std::size_t{0});
  const std::vector<PlotPoint> one{{0.0, 180.0}};
  QCOMPARE(breakAtWraps(one, AngleSamples::kWrapped).points.size(), std::size_t{1});
  // A step of exactly 180° is a step (numpy keeps it), not a crossing.
  const std::vector<PlotPoint> half{{0.0, -90.0}, {1.0, 90.0}, {2.0, -90.0}};
  QCOMPARE(breakAtWraps(half, AngleSamples::kWrapped).runCount(), std::size_t{1});
  // 170° to −170° crosses at the middle; −180° is drawn as 180°.
  const std::vector<PlotPoint> cross{{0.0, 170.0}, {1.0, -170.0}};
  const PolylineRuns c = breakAtWraps(cross, AngleSamples::kWrapped);
  QCOMPARE(c.runCount(), std::size_t{2});
  QVERIFY(std::abs(c.run(0).back().x - 0.5) < 1e-12);
  const std::vector<PlotPoint> seam{{0.0, -180.0}};
  QCOMPARE(breakAtWraps(seam, AngleSamples::kWrapped).points[0].y, 180.0);
  // A crossing at a point itself: the line from 181° down to 180° crosses where it ends.
  const std::vector<PlotPoint> at{{0.0, 181.0}, {1.0, 180.0}, {2.0, 170.0}};
  const PolylineRuns a = breakAtWraps(at, AngleSamples::kUnwrapped);
  QCOMPARE(a.runCount(), std::size_t{2});
  QCOMPARE(a.run(0).back().y, -180.0);
  QCOMPARE(a.run(1).size(), std::size_t{2});  // 180° (the point, once) then 170°
  QCOMPARE(a.run(1)[0].y, 180.0);
  // A NaN is a gap: no line through it.
  const std::vector<PlotPoint> gap{{0.0, 1.0}, {1.0, 2.0}, {2.0, std::nan("")}, {3.0, 3.0}};
  const PolylineRuns g = breakAtWraps(gap, AngleSamples::kWrapped);
  QCOMPARE(g.runCount(), std::size_t{2});
  QCOMPARE(g.run(1).size(), std::size_t{1});
}

QTEST_MAIN(AngleWrapTest)
#include "angle_wrap_test.moc"
