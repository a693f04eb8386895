// Axis ticks: 5 to 10 round ticks (1, 2, 2.5, 5 × 10^k) across any span at any zoom, labels with
// just the decimals they need; time axes in seconds under ten minutes, then m:ss and h:mm:ss on
// clock steps. The 3-second view that showed only "10" and "12", and the 30-minute session
// written in seconds, are the cases.
#include <QtTest>
#include <cmath>
#include <random>
#include <set>

#include "ui/plot/axis_ticks.h"

using namespace geste::app;

namespace {

bool isRoundStep(double interval) {
  const double mantissa = interval / std::pow(10.0, std::floor(std::log10(interval) + 1e-9));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (std::abs(mantissa - m) < 1e-9) return true;
  }
  return false;
}

}  // namespace

class AxisTicksTest : public QObject {
  Q_OBJECT

 private slots:
  void fiveToTenRoundTicksAtAnyZoom();
  void labelsHaveTheDecimalsTheyNeed();
  void threeSecondsShowFiveTicksOrMore();
  void longSessionsReadAsAClock();
  void clockStepsKeepFiveToTenTicks();
};

void AxisTicksTest::fiveToTenRoundTicksAtAnyZoom() {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const double span = std::pow(10.0, exponent(prng));
    const double min = unit(prng) * 100.0 * span;
    const TickStep step = roundTickStep(min, min + span);
    QVERIFY2(isRoundStep(step.interval), qPrintable(QString::number(step.interval)));
    const auto ticks = numberTicks(min, min + span, step);
    QVERIFY2(ticks.size() >= 5 && ticks.size() <= 10,
             qPrintable(QStringLiteral("%1 ticks over %2").arg(ticks.size()).arg(span)));
    for (std::size_t i = 1; i < ticks.size(); ++i) {
      QVERIFY(std::abs(ticks[i].value - ticks[i - 1].value - step.interval) <
              1e-9 * std::max(1.0, step.interval));
    }
  }
}

void AxisTicksTest::labelsHaveTheDecimalsTheyNeed() {
  const auto ticks = numberTicks(0.0, 0.0125, roundTickStep(0.0, 0.0125));  // 0.0025 apart
  QCOMPARE(ticks.front().label, std::string("0.0000"));
  QCOMPARE(ticks[1].label, std::string("0.0025"));
  const auto whole = numberTicks(-50.0, 50.0, roundTickStep(-50.0, 50.0));
  std::set<std::string> labels;
  for (const AxisTick& t : whole) labels.insert(t.label);
  QVERIFY(labels.count("0") == 1);  // never "-0"
  QVERIFY(labels.count("-20") == 1);
  QCOMPARE(labels.size(), whole.size());
}

void AxisTicksTest::threeSecondsShowFiveTicksOrMore() {
  const auto ticks = timeTicks(10.3, 13.3);
  QVERIFY(ticks.size() >= 5);
  QCOMPARE(ticks.front().label, std::string("10.5"));
  QCOMPARE(timeLabelsFor(10.3, 13.3), TimeLabels::kSeconds);
}

void AxisTicksTest::longSessionsReadAsAClock() {
  const auto whole = timeTicks(0.0, 1800.0);  // a 30-minute session
  QCOMPARE(timeLabelsFor(0.0, 1800.0), TimeLabels::kMinutes);
  QCOMPARE(std::string(timeUnit(TimeLabels::kMinutes)), std::string("min:s"));
  QVERIFY(whole.size() >= 5 && whole.size() <= 10);
  QCOMPARE(whole[1].label, std::string("5:00"));
  const auto zoomed = timeTicks(725.25, 726.4);  // a second past 12 min
  QVERIFY(zoomed.size() >= 5 && zoomed.size() <= 10);
  QCOMPARE(zoomed.front().label, std::string("12:05.4"));
  const auto hours = timeTicks(3590.0, 3630.0);
  QCOMPARE(timeLabelsFor(3590.0, 3630.0), TimeLabels::kHours);
  QCOMPARE(hours.front().label, std::string("0:59:50"));
  QCOMPARE(hours.back().label, std::string("1:00:30"));
}

void AxisTicksTest::clockStepsKeepFiveToTenTicks() {
  std::mt19937 prng(7);
  std::uniform_real_distribution<double> exponent(0.0, 5.0);
  for (int k = 0; k < 2000; ++k) {
    const double span = std::pow(10.0, exponent(prng));
    const double min = 600.0 + std::uniform_real_distribution<double>(0.0, 20000.0)(prng);
    const auto ticks = timeTicks(min, min + span);
    QVERIFY2(ticks.size() >= 5 && ticks.size() <= 10,
             qPrintable(QStringLiteral("%1 ticks over %2 s").arg(ticks.size()).arg(span)));
    std::set<std::string> labels;
    for (const AxisTick& t : ticks) labels.insert(t.label);
    QCOMPARE(labels.size(), ticks.size());  // every label different
  }
}

QTEST_MAIN(AxisTicksTest)
#include "axis_ticks_test.moc"
