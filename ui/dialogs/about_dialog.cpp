#include "ui/dialogs/about_dialog.h"

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <GeographicLib/Config.h>
#include <QCoreApplication>
#include <QMessageBox>
#include <QtGlobal>
#include <ceres/version.h>
#include <nlohmann/json.hpp>

#include "ui/export/mat_export.h"
#include "core/common/version.h"

#ifndef GESTE_FAST_FLOAT_VERSION
#define GESTE_FAST_FLOAT_VERSION "unknown"
#endif

namespace geste::app {

std::vector<std::pair<QString, QString>> libraryVersions() {
  const auto s = [](const std::string& v) { return QString::fromStdString(v); };
  const QString qt_runtime = QString::fromLatin1(qVersion());
  const QString qt_built = QStringLiteral(QT_VERSION_STR);
  return {
      {QStringLiteral("Geste"), QString::fromLatin1(kVersion)},
      {QStringLiteral("Qt"),
       qt_runtime == qt_built
           ? qt_runtime
           : QCoreApplication::translate("geste::app::About", "%1 (built with %2)")
                 .arg(qt_runtime, qt_built)},
      {QStringLiteral("Eigen"), QStringLiteral("%1.%2.%3")
                                    .arg(EIGEN_WORLD_VERSION)
                                    .arg(EIGEN_MAJOR_VERSION)
                                    .arg(EIGEN_MINOR_VERSION)},
      {QStringLiteral("Ceres Solver"), QString::fromLatin1(CERES_VERSION_STRING)},
      {QStringLiteral("GeographicLib"), QString::fromLatin1(GEOGRAPHICLIB_VERSION_STRING)},
      {QStringLiteral("matio"), s(matioVersion())},
      {QStringLiteral("fast_float"), QString::fromLatin1(GESTE_FAST_FLOAT_VERSION)},
      {QStringLiteral("CLI11"), QString::fromLatin1(CLI11_VERSION)},
      {QStringLiteral("nlohmann-json"), QStringLiteral("%1.%2.%3")
                                            .arg(NLOHMANN_JSON_VERSION_MAJOR)
                                            .arg(NLOHMANN_JSON_VERSION_MINOR)
                                            .arg(NLOHMANN_JSON_VERSION_PATCH)},
  };
}

QMessageBox* showAboutDialog(QWidget* parent) {
  const auto tr = [](const char* text) {
    return QCoreApplication::translate("geste::app::About", text);
  };
  QString rows;
  for (const auto& [name, version] : libraryVersions()) {
    rows += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;%2</td></tr>")
                .arg(name.toHtmlEscaped(), version.toHtmlEscaped());
  }
  auto* box = new QMessageBox(parent);
  box->setObjectName(QStringLiteral("aboutBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->setIcon(QMessageBox::Information);
  box->setWindowTitle(tr("About Geste workbench"));
  box->setTextFormat(Qt::RichText);
  // One rich text (not text + informative text): the versions are what a bug report copies.
  box->setText(tr("<b>Geste workbench %1</b><br>Motion analysis for the accelerometer and "
                  "magnetometer medallion.")
                   .arg(QString::fromLatin1(kVersion)) +
               QStringLiteral("<br><br>") + tr("Built on:") + QStringLiteral("<table>") + rows +
               QStringLiteral("</table>"));
  box->open();
  return box;
}

}  // namespace geste::app
