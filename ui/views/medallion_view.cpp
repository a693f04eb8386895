#include "ui/views/medallion_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>

#include "ui/plot/channel_groups.h"

namespace geste::app {

namespace {

constexpr double kAxisBeyondMm = 11.0;     // how far each axis sticks out of the box
constexpr double kGroundRadiusMm = 26.0;   // the ground disc's radius
constexpr double kGroundBelowMm = 14.0;    // the disc sits this far below the box's centre
constexpr double kFitRadiusMm = 29.0;      // what must fit in the widget around the centre
const QColor kCaseColour{0xc9, 0xd3, 0xdc};  // the case; its top (+z) face a shade lighter
const QColor kTopColour{0xe6, 0xeb, 0xf0};
const QColor kGroundColour{0x90, 0x90, 0x90};

struct Basis {
  Vec3 right, up, toward_viewer;
};

Basis cameraBasis(const MedallionCamera& camera) {
  const double a = camera.azimuth_deg / kDegPerRad;
  const double e = camera.elevation_deg / kDegPerRad;
  // From the south (azimuth 0) looking north and down by e, then turned about the vertical by
  // the azimuth towards the east: right is east, up leans north as the camera rises.
  const Vec3 right(std::sin(a), -std::cos(a), 0.0);
  const Vec3 forward(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), -std::sin(e));
  const Vec3 up(std::sin(e) * std::cos(a), std::sin(e) * std::sin(a), std::cos(e));
  return {right, up, -forward};
}

}  // namespace

Vec3 rotateToEarth(const Attitude& q, const Vec3& sensor) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
  // The rotation matrix of a unit quaternion (Hamilton): v' = q v q*.
  Mat3 r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r * sensor;
}

ScreenPoint projectEarth(const Vec3& earth, const MedallionCamera& camera) {
  const Basis b = cameraBasis(camera);
  return {earth.dot(b.right), -earth.dot(b.up), earth.dot(b.toward_viewer)};
}

ScreenPoint projectSensor(const Vec3& sensor, const Attitude& q, const MedallionCamera& camera) {
  return projectEarth(rotateToEarth(q, sensor), camera);
}

MedallionView::MedallionView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("medallionView"));
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  setMinimumHeight(minimumSizeHint().height());
  setFixedHeight(sizeHint().height());
  setToolTip(tr("The medallion in the computed attitude: x red, y green, z blue; "
                "the grey disc is the ground, N north and W west"));
}

void MedallionView::setAttitude(std::optional<Attitude> attitude) {
  if (attitude == attitude_) return;
  attitude_ = attitude;
  update();
}

void MedallionView::setCamera(MedallionCamera camera) {
  camera_ = camera;
  update();
}

double MedallionView::scale() const {
  return std::max(0.5, 0.5 * std::min(width(), height()) - 6.0) / kFitRadiusMm;
}

QPointF MedallionView::centre() const { return QPointF(0.5 * width(), 0.5 * height()); }

QPointF MedallionView::toPixel(const ScreenPoint& p) const {
  return centre() + QPointF(p.x * scale(), p.y * scale());
}

QPointF MedallionView::pixelOfSensorPoint(const Vec3& sensor_mm) const {
  return toPixel(projectSensor(sensor_mm, attitude_.value_or(Attitude{}), camera_));
}

void MedallionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing, true);
  const bool known = attitude_.has_value();
  const Attitude q = attitude_.value_or(Attitude{});
  painter.setOpacity(known ? 1.0 : 0.35);

  // The ground: a disc in the horizontal plane below the box, north and west named.
  QPolygonF ground;
  for (int i = 0; i < 64; ++i) {
    const double phi = 2.0 * kPi * i / 64.0;
    ground << toPixel(projectEarth(Vec3(kGroundRadiusMm * std::cos(phi),
                                        kGroundRadiusMm * std::sin(phi), -kGroundBelowMm),
                                   camera_));
  }
  painter.setPen(QPen(kGroundColour, 1.0));
  painter.setBrush(QColor(0xf2, 0xf2, 0xf2));
  painter.drawPolygon(ground);
  QFont small = font();
  small.setPointSizeF(std::max(7.0, small.pointSizeF() - 1.0));
  painter.setFont(small);
  const auto groundLabel = [&](const Vec3& direction, const QString& text) {
    const QPointF at = toPixel(projectEarth(direction * (kGroundRadiusMm * 0.85) +
                                                Vec3(0.0, 0.0, -kGroundBelowMm),
                                            camera_));
    painter.setPen(kGroundColour);
    painter.drawText(QRectF(at - QPointF(8, 8), QSizeF(16, 16)), Qt::AlignCenter, text);
  };
  groundLabel(Vec3(1, 0, 0), tr("N"));
  groundLabel(Vec3(0, 1, 0), tr("W"));

  // The box: only the faces turned to the viewer (a convex box needs no depth sort).
  const Basis view = cameraBasis(camera_);
  const Vec3 half(0.5 * kLengthXMm, 0.5 * kWidthYMm, 0.5 * kThicknessZMm);
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      Vec3 normal = Vec3::Zero();
      normal[axis] = side;
      const double facing = rotateToEarth(q, normal).dot(view.toward_viewer);
      if (facing <= 1e-9) continue;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      QPolygonF face;
      for (const auto& [su, sv] : std::array<std::pair<double, double>, 4>{
               {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
        Vec3 corner = Vec3::Zero();
        corner[axis] = side * half[axis];
        corner[u] = su * half[u];
        corner[v] = sv * half[v];
        face << toPixel(projectSensor(corner, q, camera_));
      }
      QColor fill = (axis == 2 && side > 0) ? kTopColour : kCaseColour;
      fill = fill.darker(static_cast<int>(100 + 45 * (1.0 - facing)));
      fill.setAlpha(215);
      painter.setPen(QPen(QColor(0x50, 0x58, 0x60), 1.0));
      painter.setBrush(fill);
      painter.drawPolygon(face);
    }
  }

  // The sensor axes from the centre, each past its face, labelled at the tip.
  const std::array<std::pair<QColor, QString>, 3> axes{
      {{kAxisXColour, tr("x")}, {kAxisYColour, tr("y")}, {kAxisZColour, tr("z")}}};
  QFont bold = small;
  bold.setBold(true);
  painter.setFont(bold);
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 tip = Vec3::Zero();
    tip[axis] = half[axis] + kAxisBeyondMm;
    const QPointF from = centre();
    const QPointF to = pixelOfSensorPoint(tip);
    painter.setPen(QPen(axes[static_cast<std::size_t>(axis)].first, 2.0, Qt::SolidLine,
                        Qt::RoundCap));
    painter.drawLine(from, to);
    const QPointF dir = to - from;
    const double len = std::hypot(dir.x(), dir.y());
    const QPointF label = len > 1.0 ? to + dir / len * 8.0 : to + QPointF(6.0, -6.0);
    painter.drawText(QRectF(label - QPointF(7, 7), QSizeF(14, 14)), Qt::AlignCenter,
                     axes[static_cast<std::size_t>(axis)].second);
  }
  if (!known) {
    painter.setOpacity(1.0);
    painter.setPen(palette().color(QPalette::WindowText));
    painter.setFont(small);
    painter.drawText(rect().adjusted(4, 4, -4, -4), Qt::AlignTop | Qt::AlignHCenter,
                     tr("no attitude"));
  }
}

}  // namespace geste::app
