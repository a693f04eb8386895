// attitudeFromResult: the 3-D view's attitude at a time is the pipeline's quaternion at the
// nearest sample, consistent with the result's own roll/pitch/yaw (docs/cli.md's Z-Y-X
// convention, checked through attitudeFromEulerDeg on every 50th sample of a real run), and
// none outside the session, where the pipeline had no attitude, or without a quaternion.
#include "ui/models/attitude_source.h"

#include <QtTest>
#include <algorithm>
#include <cmath>

#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "core/pipeline/process.h"

using namespace geste;
using namespace geste::app;

namespace {
QString sample(const char* name) {
  return QStringLiteral(GESTE_SOURCE_DATA_DIR "/") + QLatin1String(name);
}

// The largest component difference of two unit quaternions, q and −q being one rotation (an
// angle through acos would lose precision near identity).
double distance(const Attitude& a, const Attitude& b) {
  const double s = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0 ? -1.0 : 1.0;
  return std::max({std::abs(a.w - s * b.w), std::abs(a.x - s * b.x), std::abs(a.y - s * b.y),
                   std::abs(a.z - s * b.z)});
}

std::shared_ptr<const pipeline::ProcessingResult> staticPoses() {
  auto session = io::readSession(sample("static-poses.txt").toStdString(), {});
  if (!session) qFatal("%s", session.error().toString().c_str());
  pipeline::ProcessingOptions options;
  auto c = readCalibrationFile(sample("calibration-tumble.truth-calibration.json").toStdString());
  if (!c) qFatal("%s", c.error().toString().c_str());
  options.calibration = std::move(*c);
  auto result = pipeline::process(*session, options);
  if (!result) qFatal("%s", result.error().toString().c_str());
  return std::make_shared<const pipeline::ProcessingResult>(std::move(*result));
}
}  // namespace

class ProcessingAttitudeTest : public QObject {
  Q_OBJECT

 private slots:
  void quaternionAgreesWithTheEulerAngles();
  void nearestSampleAndNothingOutside();
  void noAttitudeWhereThePipelineHadNone();
  void eulerConventionOnKnownPoses();
};

void ProcessingAttitudeTest::quaternionAgreesWithTheEulerAngles() {
  const auto result = staticPoses();
  const AttitudeAt at = attitudeFromResult(result);
  QVERIFY(static_cast<bool>(at));
  int checked = 0;
  for (std::size_t i = 0; i < result->size(); i += 50) {
    const auto q = at(result->time.at(i));
    if ((result->flags[i] & pipeline::kFlagNoAttitude) != 0) continue;
    QVERIFY(q.has_value());
    const Attitude euler =
        attitudeFromEulerDeg(result->roll_deg[i], result->pitch_deg[i], result->yaw_deg[i]);
    QVERIFY2(distance(*q, euler) < 1e-9, qPrintable(QString::number(i)));
    QVERIFY(q->w >= 0.0);
    ++checked;
  }
  QVERIFY(checked > 100);
}

void ProcessingAttitudeTest::nearestSampleAndNothingOutside() {
  auto r = std::make_shared<pipeline::ProcessingResult>();
  r->time = TimeBase::uniform(10.0, 0.0, 3);  // 0, 0.1, 0.2 s
  r->q_w = {1.0, 0.0, 0.0};
  r->q_x = {0.0, 1.0, 0.0};
  r->q_y = {0.0, 0.0, 1.0};
  r->q_z = {0.0, 0.0, 0.0};
  r->flags = {0, 0, 0};
  const AttitudeAt at = attitudeFromResult(r);
  QCOMPARE(at(0.04)->w, 1.0);
  QCOMPARE(at(0.06)->x, 1.0);
  QCOMPARE(at(0.2)->y, 1.0);
  QVERIFY(!at(-0.01).has_value());
  QVERIFY(!at(0.25).has_value());
  QVERIFY(!static_cast<bool>(attitudeFromResult(nullptr)));
  auto no_quaternion = std::make_shared<pipeline::ProcessingResult>(*r);
  no_quaternion->q_w.clear();
  QVERIFY(!static_cast<bool>(attitudeFromResult(no_quaternion)));
}

void ProcessingAttitudeTest::noAttitudeWhereThePipelineHadNone() {
  auto r = std::make_shared<pipeline::ProcessingResult>();
  r->time = TimeBase::uniform(10.0, 0.0, 2);
  r->q_w = {1.0, 1.0};
  r->q_x = {0.0, 0.0};
  r->q_y = {0.0, 0.0};
  r->q_z = {0.0, std::nan("")};
  r->flags = {pipeline::kFlagNoAttitude, 0};
  const AttitudeAt at = attitudeFromResult(r);
  QVERIFY(!at(0.0).has_value());  // flagged
  QVERIFY(!at(0.1).has_value());  // not finite
}

void ProcessingAttitudeTest::eulerConventionOnKnownPoses() {
  // Yaw 90° alone turns sensor x to the earth's y (NWU: west): q = (cos 45°, 0, 0, sin 45°).
  const Attitude yaw = attitudeFromEulerDeg(0.0, 0.0, 90.0);
  QVERIFY(std::abs(yaw.w - std::sqrt(0.5)) < 1e-12 && std::abs(yaw.z - std::sqrt(0.5)) < 1e-12);
  const Attitude roll = attitudeFromEulerDeg(30.0, 0.0, 0.0);
  QVERIFY(std::abs(roll.x - std::sin(15.0 / kDegPerRad)) < 1e-12 && roll.y == 0.0);
  // Upside down keeps w ≥ 0.
  QVERIFY(attitudeFromEulerDeg(180.0, 0.0, 0.0).w >= 0.0);
}

QTEST_MAIN(ProcessingAttitudeTest)
#include "processing_attitude_test.moc"
