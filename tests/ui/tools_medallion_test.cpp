// The 3-D medallion: the quaternion rotation against Z-Y-X matrices built here
// (C = Rz(yaw)·Ry(pitch)·Rx(roll), docs/cli.md "Euler angles"), the projection of known poses (from above,
// north is up and west is left on screen; yaw 90° turns x to the west, so to the screen's
// left), the widget painting its axes where the projection says, and the attitude read from a
// pipeline result at the nearest sample, none where it is flagged.
#include <QImage>
#include <QtTest>
#include <cmath>
#include <random>

#include "ui/models/attitude_source.h"
#include "ui/plot/channel_groups.h"
#include "ui/views/medallion_view.h"

using namespace geste;
using namespace geste::app;

namespace {

Mat3 rx(double deg) {
  const double a = deg / kDegPerRad;
  Mat3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Mat3 ry(double deg) {
  const double a = deg / kDegPerRad;
  Mat3 m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Mat3 rz(double deg) {
  const double a = deg / kDegPerRad;
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

constexpr MedallionCamera kFromAbove{0.0, 90.0};
constexpr MedallionCamera kFromSouth{0.0, 0.0};

bool near(const ScreenPoint& p, double x, double y, double depth) {
  return std::abs(p.x - x) < 1e-12 && std::abs(p.y - y) < 1e-12 &&
         std::abs(p.depth - depth) < 1e-12;
}

}  // namespace

class ToolsMedallionTest : public QObject {
  Q_OBJECT

 private slots:
  void quaternionRotatesLikeTheZyxMatrices();
  void fromAboveNorthIsUpAndWestIsLeft();
  void yaw90TurnsXToTheScreensLeft();
  void pitchAndRollFromTheSouth();
  void defaultCameraShowsUpAsUpAndThreeFaces();
  void widgetPaintsTheXAxisWhereTheProjectionSays();
  void attitudeFromAResultReadsTheNearestSample();
};

void ToolsMedallionTest::quaternionRotatesLikeTheZyxMatrices() {
  std::mt19937 prng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::uniform_real_distribution<double> pitch(-89.0, 89.0);
  std::uniform_real_distribution<double> comp(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = angle(prng), p = pitch(prng), y = angle(prng);
    const Attitude q = attitudeFromEulerDeg(r, p, y);
    QVERIFY(q.w >= 0.0);
    QVERIFY(std::abs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) < 1e-12);
    const Mat3 c = rz(y) * ry(p) * rx(r);
    const Vec3 v(comp(prng), comp(prng), comp(prng));
    QVERIFY((rotateToEarth(q, v) - c * v).norm() < 1e-12);
  }
}

void ToolsMedallionTest::fromAboveNorthIsUpAndWestIsLeft() {
  // Screen y grows downwards (Qt): north, up on screen, is y = −1.
  QVERIFY(near(projectEarth(Vec3(1, 0, 0), kFromAbove), 0.0, -1.0, 0.0));
  QVERIFY(near(projectEarth(Vec3(0, 1, 0), kFromAbove), -1.0, 0.0, 0.0));
  QVERIFY(near(projectEarth(Vec3(0, 0, 1), kFromAbove), 0.0, 0.0, 1.0));  // up: at the viewer
  // Lying flat, the box's x points north.
  QVERIFY(near(projectSensor(Vec3(1, 0, 0), Attitude{}, kFromAbove), 0.0, -1.0, 0.0));
}

void ToolsMedallionTest::yaw90TurnsXToTheScreensLeft() {
  const Attitude q = attitudeFromEulerDeg(0.0, 0.0, 90.0);
  QVERIFY(near(projectSensor(Vec3(1, 0, 0), q, kFromAbove), -1.0, 0.0, 0.0));  // x → west
  QVERIFY(near(projectSensor(Vec3(0, 1, 0), q, kFromAbove), 0.0, 1.0, 0.0));   // y → south
  QVERIFY(near(projectSensor(Vec3(0, 0, 1), q, kFromAbove), 0.0, 0.0, 1.0));   // z still up
}

void ToolsMedallionTest::pitchAndRollFromTheSouth() {
  // From the south at eye level: east right, up up, north away from the viewer.
  QVERIFY(near(projectEarth(Vec3(1, 0, 0), kFromSouth), 0.0, 0.0, -1.0));
  QVERIFY(near(projectEarth(Vec3(0, -1, 0), kFromSouth), 1.0, 0.0, 0.0));
  // Pitch +90°: Ry turns x to −z, so the box's x points down the screen.
  QVERIFY(near(projectSensor(Vec3(1, 0, 0), attitudeFromEulerDeg(0, 90, 0), kFromSouth), 0.0,
               1.0, 0.0));
  // Roll +90°: Rx turns y to +z, so the box's y points up the screen.
  QVERIFY(near(projectSensor(Vec3(0, 1, 0), attitudeFromEulerDeg(90, 0, 0), kFromSouth), 0.0,
               -1.0, 0.0));
}

void ToolsMedallionTest::defaultCameraShowsUpAsUpAndThreeFaces() {
  const MedallionCamera camera;
  const ScreenPoint up = projectEarth(Vec3(0, 0, 1), camera);
  QVERIFY(up.y < -0.8 && std::abs(up.x) < 1e-12);
  // Above, south and east of the box: its top, south and east faces turn to the viewer.
  QVERIFY(projectEarth(Vec3(0, 0, 1), camera).depth > 0.0);
  QVERIFY(projectEarth(Vec3(-1, 0, 0), camera).depth > 0.0);
  QVERIFY(projectEarth(Vec3(0, -1, 0), camera).depth > 0.0);
}

void ToolsMedallionTest::widgetPaintsTheXAxisWhereTheProjectionSays() {
  MedallionView view;
  view.resize(240, 190);
  view.setCamera(kFromAbove);
  view.setAttitude(attitudeFromEulerDeg(0.0, 0.0, 90.0));
  const QPointF centre(0.5 * view.width(), 0.5 * view.height());
  const QPointF tip = view.pixelOfSensorPoint(Vec3(MedallionView::kLengthXMm / 2, 0, 0));
  QVERIFY(tip.x() < centre.x() - 20.0);  // to the left
  QVERIFY(std::abs(tip.y() - centre.y()) < 1e-9);
  QImage image(view.size(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  view.render(&image);
  // The red x axis runs left of the box along the centre line, past its end.
  const QPointF beyond = view.pixelOfSensorPoint(Vec3(MedallionView::kLengthXMm / 2 + 5.0, 0, 0));
  const QColor seen = image.pixelColor(beyond.toPoint());
  QVERIFY2(seen.red() > 150 && seen.green() < 120 && seen.blue() < 120,
           qPrintable(seen.name()));
  // Without an attitude the view says so and dims the box.
  view.setAttitude(std::nullopt);
  QVERIFY(!view.attitude());
}

void ToolsMedallionTest::attitudeFromAResultReadsTheNearestSample() {
  auto result = std::make_shared<pipeline::ProcessingResult>();
  result->time = TimeBase::uniform(10.0, 0.0, 3);  // 0.0 0.1 0.2
  const Attitude a = attitudeFromEulerDeg(10, 0, 0);
  const Attitude b = attitudeFromEulerDeg(0, 20, 0);
  const Attitude c = attitudeFromEulerDeg(0, 0, 30);
  result->q_w = {a.w, b.w, c.w};
  result->q_x = {a.x, b.x, c.x};
  result->q_y = {a.y, b.y, c.y};
  result->q_z = {a.z, b.z, c.z};
  result->flags = {0, 0, pipeline::kFlagNoAttitude};
  const AttitudeAt at = attitudeFromResult(result);
  QVERIFY(at);
  QCOMPARE(*at(0.04), a);
  QCOMPARE(*at(0.06), b);
  QVERIFY(!at(0.19));   // nearest is flagged: no attitude
  QVERIFY(!at(5.0));    // outside the result
  QVERIFY(!attitudeFromResult(nullptr));
  auto empty = std::make_shared<pipeline::ProcessingResult>();
  empty->time = TimeBase::uniform(10.0, 0.0, 3);
  QVERIFY(!attitudeFromResult(empty));  // no quaternion
}

QTEST_MAIN(ToolsMedallionTest)
#include "tools_medallion_test.moc"
