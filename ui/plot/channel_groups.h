#pragma once
// Which channels share a chart and how they look: the medallion's accelerometer (ax ay az),
// magnetometer (hx hy hz) and supply (vcc), and an IMU's gyroscope (gx gy gz) each get one
// chart, any other channel its own.
// Colours follow docs/workbench.md everywhere: x red, y green, z blue, scalars and norms dark grey.

#include <QColor>
#include <QString>
#include <cstddef>
#include <vector>

#include "core/model/session.h"

namespace geste::app {

inline const QColor kAxisXColour{0xd6, 0x27, 0x28};   // red
inline const QColor kAxisYColour{0x2c, 0xa0, 0x2c};   // green
inline const QColor kAxisZColour{0x1f, 0x77, 0xb4};   // blue
inline const QColor kScalarColour{0x40, 0x40, 0x40};  // dark grey: norms, supply, others

struct PlotChannel {
  std::size_t index = 0;  // into session.channels
  QString label;          // legend text
  QColor colour;
  // An angle wrapped to (−180°, 180°] (roll, yaw): drawn broken at the seam instead of with a
  // vertical line across the chart, and its range statistics circular.
  bool wrapped_deg = false;
};

struct ChannelGroup {
  QString title;             // "Accelerometer", or the channel's name
  QString value_axis_title;  // with the unit: "Voltage (V)"
  std::vector<PlotChannel> channels;
};

// The charts for a session, top to bottom, covering every channel exactly once.
std::vector<ChannelGroup> groupChannels(const Session& session);

// The colour of a channel from its name: an x/y/z component ("ax", "hz", "gyro_y") gets its
// axis colour, anything else dark grey.
QColor channelColour(const std::string& name);

// "Voltage (V)", "Acceleration (m/s²)", "Angular rate (rad/s)", "Magnetic field (µT)",
// "Value (unit)", "Value".
QString valueAxisTitle(const QString& unit);

}  // namespace geste::app
