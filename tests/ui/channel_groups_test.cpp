// Which channels share a chart, their colours and axis titles; the status-bar summary.
#include "ui/plot/channel_groups.h"

#include <QLocale>
#include <QtTest>
#include <random>

#include "ui/models/session_summary.h"
#include "test_support.h"

using namespace geste;
using namespace geste::app;

class ChannelGroupsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void medallionGetsThreeChartsInAxisColours();
  void otherChannelsGetOneChartEach();
  void gyroscopeGetsItsChartBetweenTheSensors();
  void everyChannelIsPlottedExactlyOnce();
  void axisTitlesCarryTheUnit();
  void summaryReadsLikeUx();
  void summaryFollowsTheLocale();
  void durationsAreWrittenForPeople();
};

void ChannelGroupsTest::medallionGetsThreeChartsInAxisColours() {
  const Session s = test::medallionSession(100, 1000.0);
  const std::vector<ChannelGroup> groups = groupChannels(s);
  QCOMPARE(groups.size(), std::size_t{3});
  QCOMPARE(groups[0].title, QStringLiteral("Accelerometer"));
  QCOMPARE(groups[1].title, QStringLiteral("Magnetometer"));
  QCOMPARE(groups[2].title, QStringLiteral("Supply"));
  for (int g = 0; g < 2; ++g) {
    QCOMPARE(groups[g].channels.size(), std::size_t{3});
    QCOMPARE(groups[g].channels[0].colour, kAxisXColour);
    QCOMPARE(groups[g].channels[1].colour, kAxisYColour);
    QCOMPARE(groups[g].channels[2].colour, kAxisZColour);
    QCOMPARE(groups[g].value_axis_title, QStringLiteral("Voltage (V)"));
  }
  QCOMPARE(groups[0].channels[2].label, QStringLiteral("az"));
  QCOMPARE(groups[2].channels[0].colour, kScalarColour);
  QVERIFY(kAxisXColour.red() > 180 && kAxisXColour.green() < 80);  // red
  QVERIFY(kAxisYColour.green() > 140 && kAxisYColour.red() < 80);  // green
  QVERIFY(kAxisZColour.blue() > 150 && kAxisZColour.red() < 80);   // blue
}

void ChannelGroupsTest::otherChannelsGetOneChartEach() {
  Session s = test::genericSession(10, 3, 100.0);
  s.channels[1].name = "gyro_y";
  s.channels[1].unit = "deg/s";
  const std::vector<ChannelGroup> groups = groupChannels(s);
  QCOMPARE(groups.size(), std::size_t{3});
  QCOMPARE(groups[0].title, QStringLiteral("ch1"));
  QCOMPARE(groups[0].value_axis_title, QStringLiteral("Value"));
  QCOMPARE(groups[1].channels[0].colour, kAxisYColour);
  QCOMPARE(groups[1].value_axis_title, QStringLiteral("Angular rate (deg/s)"));
}

void ChannelGroupsTest::gyroscopeGetsItsChartBetweenTheSensors() {
  // A 9-axis IMU in the order a logger writes it: gyro first, then acc and field.
  Session s = test::genericSession(10, 9, 100.0);
  const char* names[] = {"gx", "gy", "gz", "ax", "ay", "az", "hx", "hy", "hz"};
  const char* units[] = {"rad/s", "rad/s", "rad/s", "m/s^2", "m/s^2", "m/s^2", "uT", "uT", "uT"};
  for (int i = 0; i < 9; ++i) {
    s.channels[static_cast<std::size_t>(i)].name = names[i];
    s.channels[static_cast<std::size_t>(i)].unit = units[i];
  }
  const std::vector<ChannelGroup> groups = groupChannels(s);
  QCOMPARE(groups.size(), std::size_t{3});
  QCOMPARE(groups[0].title, QStringLiteral("Accelerometer"));
  QCOMPARE(groups[1].title, QStringLiteral("Gyroscope"));
  QCOMPARE(groups[2].title, QStringLiteral("Magnetometer"));
  QCOMPARE(groups[0].value_axis_title, QStringLiteral("Acceleration (m/s²)"));
  QCOMPARE(groups[1].value_axis_title, QStringLiteral("Angular rate (rad/s)"));
  QCOMPARE(groups[2].value_axis_title, QStringLiteral("Magnetic field (µT)"));
  QCOMPARE(groups[1].channels.size(), std::size_t{3});
  QCOMPARE(groups[1].channels[0].index, std::size_t{0});  // gx
  QCOMPARE(groups[1].channels[0].colour, kAxisXColour);
  QCOMPARE(groups[1].channels[1].colour, kAxisYColour);
  QCOMPARE(groups[1].channels[2].colour, kAxisZColour);
}

void ChannelGroupsTest::everyChannelIsPlottedExactlyOnce() {
  std::mt19937 prng(42);
  const std::vector<std::string> names = {"ax", "ay",  "az",   "hx",  "hy",
                                          "hz", "vcc", "temp", "ch9", "gyro_x"};
  for (int trial = 0; trial < 200; ++trial) {
    Session s;
    s.time = TimeBase::uniform(10.0, 0.0, 4);
    const int count = std::uniform_int_distribution<int>(0, 8)(prng);
    for (int k = 0; k < count; ++k) {
      Channel c;
      c.name = names[std::uniform_int_distribution<std::size_t>(0, names.size() - 1)(prng)];
      c.values.assign(4, 0.0);
      s.channels.push_back(c);
    }
    std::vector<int> seen(s.channels.size(), 0);
    for (const ChannelGroup& g : groupChannels(s)) {
      QVERIFY(!g.channels.empty());
      for (const PlotChannel& c : g.channels) ++seen[c.index];
    }
    for (const int n : seen) QCOMPARE(n, 1);
  }
}

void ChannelGroupsTest::axisTitlesCarryTheUnit() {
  QCOMPARE(valueAxisTitle(QStringLiteral("V")), QStringLiteral("Voltage (V)"));
  QCOMPARE(valueAxisTitle(QStringLiteral("m/s^2")), QStringLiteral("Acceleration (m/s²)"));
  QCOMPARE(valueAxisTitle(QStringLiteral("uT")), QStringLiteral("Magnetic field (µT)"));
  QCOMPARE(valueAxisTitle(QStringLiteral("counts")), QStringLiteral("Value (counts)"));
  QCOMPARE(valueAxisTitle(QString()), QStringLiteral("Value"));
}

void ChannelGroupsTest::summaryReadsLikeUx() {
  Session s = test::medallionSession(10, 1000.0);
  s.time = TimeBase::uniform(1000.0, 0.0, 3'720'000);  // the summary reads only the time base
  s.format = "ni-text";
  QCOMPARE(sessionSummary(s), QStringLiteral("NI text · 1000 Hz · 1 h 02 min · 7 channels"));
  s.warnings = {"channel names not recognised"};
  s.channels.resize(1);
  QCOMPARE(sessionSummary(s),
           QStringLiteral("NI text · 1000 Hz · 1 h 02 min · 1 channel · 1 warning"));
  s.time = TimeBase::explicitTimes({0.0, 0.1, 0.3});
  s.format = "lvm";
  QVERIFY(sessionSummary(s).startsWith(QStringLiteral("LabVIEW LVM · irregular rate · ")));
  s.source_path = "/tmp/data/archery-draw.txt";
  QCOMPARE(windowTitleFor(s), QStringLiteral("archery-draw.txt — Geste workbench"));
}

void ChannelGroupsTest::summaryFollowsTheLocale() {
  QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  QCOMPARE(rateText(12.5), QStringLiteral("12,5 Hz"));
  QCOMPARE(rateText(1000.0), QStringLiteral("1000 Hz"));  // no thousands separator
  QCOMPARE(durationText(12.34), QStringLiteral("12,3 s"));
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  QCOMPARE(rateText(12.5), QStringLiteral("12.5 Hz"));
}

void ChannelGroupsTest::durationsAreWrittenForPeople() {
  QCOMPARE(durationText(0.85), QStringLiteral("850 ms"));
  QCOMPARE(durationText(59.94), QStringLiteral("59.9 s"));
  QCOMPARE(durationText(125.0), QStringLiteral("2 min 05 s"));
  QCOMPARE(durationText(3600.0), QStringLiteral("1 h 00 min"));
  QCOMPARE(durationText(3720.0), QStringLiteral("1 h 02 min"));
  QCOMPARE(rateText(std::nullopt), QStringLiteral("irregular rate"));
}

QTEST_GUILESS_MAIN(ChannelGroupsTest)
#include "channel_groups_test.moc"
