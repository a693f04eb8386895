#pragma once
// PNG / SVG / PDF of the plots as they are shown: every visible chart of the plots area
// (result charts and channel charts, top to bottom, with their titles, axis titles with
// units, legends and the visible time range), stacked under a title line (the session and
// what was computed). SVG and PDF are vector (the charts' scenes are painted into
// QSvgGenerator / QPdfWriter); PNG is rendered at twice the on-screen size for print.

#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "core/common/result.h"

namespace geste::app {

enum class ImageFormat { kPng, kSvg, kPdf };

// From the file's suffix (case-insensitive); nullopt for anything else.
std::optional<ImageFormat> imageFormatFor(const QString& path);

// Writes `charts` stacked, `width_px` wide (each chart at its shown height scaled to that
// width), under `title`. Errors: no chart (kUsage), an unknown suffix (kUsage), the file
// (kIo). The file appears whole or not at all.
Status writePlotsImage(const std::vector<QWidget*>& charts, const QString& title,
                       const QString& path, int width_px = 1200);

}  // namespace geste::app
