#pragma once
// The small 3-D view of the medallion (the right panel, docs/workbench.md): the 34 × 20 × 10 mm box in the
// attitude the pipeline computed at the focus time (cursor A, or the crosshair while over a
// chart), with its sensor axes x red, y green, z blue, over a faint ground disc that names
// north and west. QPainter only: an orthographic projection and the painter's algorithm over
// six faces. Qt3D was rejected (a scene graph, a GL context offscreen, a new dependency, for
// twelve lines).
//
// The camera (MedallionCamera) looks at the box from `elevation_deg` above the horizon, from
// the south rotated by `azimuth_deg` towards the east, so the default shows three faces.
// Earth frame NWU (x north, y west, z up), sensor -> earth by the attitude's quaternion.

#include <QWidget>
#include <optional>

#include "ui/models/attitude_source.h"
#include "core/common/math_types.h"

namespace geste::app {

struct MedallionCamera {
  double azimuth_deg = 35.0;   // 0: from the south, looking north; positive: from the south-east
  double elevation_deg = 25.0;  // 90: from straight above (north up, west left on screen)
};

// Where an earth-frame vector lands on screen, per unit length: x to the right, y DOWN (Qt's
// convention), and the depth towards the viewer (positive: nearer).
struct ScreenPoint {
  double x = 0.0;
  double y = 0.0;
  double depth = 0.0;
};
ScreenPoint projectEarth(const Vec3& earth, const MedallionCamera& camera = {});
// A sensor-frame vector in attitude q, projected.
ScreenPoint projectSensor(const Vec3& sensor, const Attitude& q,
                          const MedallionCamera& camera = {});
// v_earth = q · v_sensor · q* (q normalised first).
Vec3 rotateToEarth(const Attitude& q, const Vec3& sensor);

class MedallionView : public QWidget {
  Q_OBJECT

 public:
  // The medallion's outer size [mm] (docs/method.md §1): x the long side, z the thickness.
  static constexpr double kLengthXMm = 34.0;
  static constexpr double kWidthYMm = 20.0;
  static constexpr double kThicknessZMm = 10.0;

  explicit MedallionView(QWidget* parent = nullptr);

  const std::optional<Attitude>& attitude() const { return attitude_; }
  // nullopt: no attitude (unprocessed, or none at that time): the box is drawn flat and
  // dimmed, so nothing looks like a measurement that is not one.
  void setAttitude(std::optional<Attitude> attitude);
  const MedallionCamera& camera() const { return camera_; }
  void setCamera(MedallionCamera camera);

  // Widget pixels of a sensor-frame point [mm] as painted now (tests check the axes).
  QPointF pixelOfSensorPoint(const Vec3& sensor_mm) const;

  QSize sizeHint() const override { return {240, 150}; }
  QSize minimumSizeHint() const override { return {160, 130}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  double scale() const;  // pixels per mm
  QPointF centre() const;
  QPointF toPixel(const ScreenPoint& p) const;

  std::optional<Attitude> attitude_;
  MedallionCamera camera_;
};

}  // namespace geste::app
