#pragma once
// The reading tools' colours, the same on the charts and in the right panel: none of them is
// an axis colour (x red, y green, z blue are the curves', docs/workbench.md), so a cursor is never taken
// for a curve.

#include <QColor>

namespace geste::app {

inline const QColor kCursorAColour{0xe0, 0x7b, 0x00};    // orange
inline const QColor kCursorBColour{0x7b, 0x3f, 0xa0};    // purple
inline const QColor kMarkerColour{0x00, 0x69, 0x5c};     // dark teal, dashed
inline const QColor kCrosshairColour{0x70, 0x70, 0x70};  // grey, dotted
inline const QColor kRangeFill{0xf2, 0xc0, 0x1e, 0x40};  // translucent amber

}  // namespace geste::app
