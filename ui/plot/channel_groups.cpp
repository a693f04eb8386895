#include "ui/plot/channel_groups.h"

#include <QCoreApplication>
#include <QStringList>
#include <array>
#include <string_view>

namespace geste::app {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ChannelGroups", text); }

struct MedallionGroup {
  const char* title;
  std::array<std::string_view, 3> names;
};

// The medallion's sensors, and the gyroscope of a 9-axis IMU (or of a medallion with one).
constexpr std::array<MedallionGroup, 4> kMedallionGroups = {{
    {QT_TRANSLATE_NOOP("ChannelGroups", "Accelerometer"), {"ax", "ay", "az"}},
    {QT_TRANSLATE_NOOP("ChannelGroups", "Gyroscope"), {"gx", "gy", "gz"}},
    {QT_TRANSLATE_NOOP("ChannelGroups", "Magnetometer"), {"hx", "hy", "hz"}},
    {QT_TRANSLATE_NOOP("ChannelGroups", "Supply"), {"vcc", "", ""}},
}};

bool isMedallionName(std::string_view name) {
  for (const std::string_view m : kMedallionChannels) {
    if (m == name) return true;
  }
  return false;
}

// The unit a channel is plotted in. The medallion's channels are ratiometric voltages under
// the default profile (docs/cli.md, "--profile medallion|generic"), so a file that does not state a
// unit for them still plots volts; any other channel without a unit plots a plain "Value".
QString plotUnit(const Channel& channel) {
  if (!channel.unit.empty()) return QString::fromStdString(channel.unit);
  return isMedallionName(channel.name) ? QStringLiteral("V") : QString();
}

QString groupAxisTitle(const Session& session, const std::vector<PlotChannel>& channels) {
  QStringList units;
  for (const PlotChannel& c : channels) {
    const QString unit = plotUnit(session.channels[c.index]);
    if (!units.contains(unit)) units.append(unit);
  }
  units.removeAll(QString());
  return valueAxisTitle(units.join(QStringLiteral(", ")));
}

}  // namespace

QColor channelColour(const std::string& name) {
  // "ax".."hz", "gx".."gz" and names ending in a separated component ("gyro_x", "Acc X").
  char axis = 0;
  if (name.size() == 2 && (isMedallionName(name) || name[0] == 'g')) {
    axis = name[1];
  } else if (name.size() >= 2) {
    const char sep = name[name.size() - 2];
    if (sep == '_' || sep == ' ' || sep == '-' || sep == '.') axis = name.back();
  }
  switch (axis) {
    case 'x':
    case 'X':
      return kAxisXColour;
    case 'y':
    case 'Y':
      return kAxisYColour;
    case 'z':
    case 'Z':
      return kAxisZColour;
    default:
      return kScalarColour;
  }
}

QString valueAxisTitle(const QString& unit) {
  if (unit.isEmpty()) return tr("Value");
  QString shown = unit;
  shown.replace(QStringLiteral("^2"), QStringLiteral("²"));
  shown.replace(QStringLiteral("uT"), QStringLiteral("µT"));
  QString quantity = tr("Value");
  if (unit == QLatin1String("V") || unit == QLatin1String("mV")) {
    quantity = tr("Voltage");
  } else if (unit == QLatin1String("m/s^2") || unit == QLatin1String("m/s²") ||
             unit == QLatin1String("g")) {
    quantity = tr("Acceleration");
  } else if (unit == QLatin1String("gauss") || unit == QLatin1String("G") ||
             unit == QLatin1String("uT") || unit == QLatin1String("µT") ||
             unit == QLatin1String("nT")) {
    quantity = tr("Magnetic field");
  } else if (unit == QLatin1String("deg") || unit == QLatin1String("°")) {
    quantity = tr("Angle");
  } else if (unit == QLatin1String("rad/s") || unit == QLatin1String("deg/s") ||
             unit == QLatin1String("°/s") || unit == QLatin1String("dps") ||
             unit == QLatin1String("rps")) {
    quantity = tr("Angular rate");
  }
  return QStringLiteral("%1 (%2)").arg(quantity, shown);
}

std::vector<ChannelGroup> groupChannels(const Session& session) {
  std::vector<ChannelGroup> groups;
  std::vector<bool> placed(session.channels.size(), false);
  const auto channelFor = [&](std::size_t i) {
    const Channel& c = session.channels[i];
    return PlotChannel{i, QString::fromStdString(c.name), channelColour(c.name)};
  };

  for (const MedallionGroup& medallion : kMedallionGroups) {
    ChannelGroup group;
    group.title = tr(medallion.title);
    for (const std::string_view name : medallion.names) {
      if (name.empty()) continue;
      for (std::size_t i = 0; i < session.channels.size(); ++i) {
        if (!placed[i] && session.channels[i].name == name) {
          group.channels.push_back(channelFor(i));
          placed[i] = true;
          break;
        }
      }
    }
    if (group.channels.empty()) continue;
    group.value_axis_title = groupAxisTitle(session, group.channels);
    groups.push_back(std::move(group));
  }

  for (std::size_t i = 0; i < session.channels.size(); ++i) {
    if (placed[i]) continue;
    ChannelGroup group;
    group.title = QString::fromStdString(session.channels[i].name);
    group.channels.push_back(channelFor(i));
    group.value_axis_title = groupAxisTitle(session, group.channels);
    groups.push_back(std::move(group));
  }
  return groups;
}

}  // namespace geste::app
