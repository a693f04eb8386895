// formatReading (ui/models/curve_readout.h): significant digits with the trailing zeros kept,
// so the Inspector's columns line up; the locale's decimal point; the exponent form only for
// very small or very large values; a seeded loop checks every text reads back to the value
// within half a unit of its last digit.
#include "ui/models/curve_readout.h"

#include <QLocale>
#include <QtTest>
#include <cmath>
#include <random>

using namespace geste::app;

class CurveReadoutTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void trailingZerosAreKept() {
    QCOMPARE(formatReading(-88.0, 4), QStringLiteral("-88.00"));
    QCOMPARE(formatReading(-88.02, 4), QStringLiteral("-88.02"));
    QCOMPARE(formatReading(0.018671, 4), QStringLiteral("0.01867"));
    QCOMPARE(formatReading(9.81, 4), QStringLiteral("9.810"));
    QCOMPARE(formatReading(1234.4, 4), QStringLiteral("1234"));
    QCOMPARE(formatReading(0.0, 4), QStringLiteral("0"));
    QVERIFY(formatReading(12345.0, 4).contains(QLatin1Char('e'), Qt::CaseInsensitive));
    QVERIFY(formatReading(1.5e-6, 4).contains(QLatin1Char('e'), Qt::CaseInsensitive));
  }
  void theLocalesDecimalPoint() {
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
    QCOMPARE(formatReading(-88.0, 4), QStringLiteral("-88,00"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  }
  void readsBackWithinHalfTheLastDigit() {
    std::mt19937 prng(42);
    std::uniform_real_distribution<double> exponent(-4.0, 3.9);
    std::uniform_real_distribution<double> mantissa(1.0, 10.0);
    for (int i = 0; i < 2000; ++i) {
      const double v = (i % 2 ? -1.0 : 1.0) * mantissa(prng) * std::pow(10.0, std::floor(exponent(prng)));
      for (int digits : {4, 6}) {
        bool ok = false;
        const double back = QLocale().toDouble(formatReading(v, digits), &ok);
        QVERIFY(ok);
        const double last = std::pow(10.0, std::floor(std::log10(std::abs(v))) - digits + 1);
        QVERIFY2(std::abs(back - v) <= 0.5 * last * (1.0 + 1e-9),
                 qPrintable(QStringLiteral("%1 -> %2").arg(v, 0, 'g', 17).arg(formatReading(v, digits))));
      }
    }
  }
};

QTEST_MAIN(CurveReadoutTest)
#include "curve_readout_test.moc"
