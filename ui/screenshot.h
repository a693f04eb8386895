#pragma once
// Offscreen rendering of the window, for docs/screenshots/ (geste-workbench --screenshot)
// and for tests: once the session is shown and laid out, grab the window into a PNG.

#include <QString>
#include <functional>

class QWidget;

namespace geste::app {

class SessionController;

// Saves `widget` as it looks now (QWidget::grab) to `png_path`; false if it cannot be written.
bool saveWidgetImage(QWidget* widget, const QString& png_path);

// When `sessions` next finishes (loaded, failed or cancelled), lets the window settle, saves
// it to `png_path`, and calls done(exit status): 0 saved, 1 load failed or not written.
void captureAfterLoad(QWidget* window, SessionController* sessions, const QString& png_path,
                      std::function<void(int)> done);

}  // namespace geste::app
