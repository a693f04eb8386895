#pragma once
// Help > About: Geste's version and the versions of the libraries it is built on (Qt at run
// time and at build time, Eigen, Ceres, GeographicLib, matio, fast_float, CLI11,
// nlohmann-json), for a bug report or a methods section.

#include <QString>
#include <utility>
#include <vector>

class QMessageBox;
class QWidget;

namespace geste::app {

// {library, version} in the order shown; Geste first.
std::vector<std::pair<QString, QString>> libraryVersions();

// The box (window-modal, open() not exec(), deleted on close).
QMessageBox* showAboutDialog(QWidget* parent);

}  // namespace geste::app
