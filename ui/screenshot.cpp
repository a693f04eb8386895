#include "ui/screenshot.h"

#include <QDir>
#include <QFileInfo>
#include <QPixmap>
#include <QTimer>
#include <QWidget>
#include <cstdio>

#include "ui/controllers/session_controller.h"

namespace geste::app {

namespace {
// Long enough for the charts' deferred layout passes (alignment, redraw at the true width).
constexpr int kSettleMs = 400;
}  // namespace

bool saveWidgetImage(QWidget* widget, const QString& png_path) {
  const QFileInfo info(png_path);
  if (!QDir().mkpath(info.absolutePath())) return false;
  return widget->grab().save(png_path, "PNG");
}

void captureAfterLoad(QWidget* window, SessionController* sessions, const QString& png_path,
                      std::function<void(int)> done) {
  auto* guard = new QObject(window);  // carries the connections; gone after the first event
  const auto capture = [window, sessions, png_path, done, guard] {
    QObject::disconnect(sessions, nullptr, guard, nullptr);
    guard->deleteLater();
    QTimer::singleShot(kSettleMs, window, [window, png_path, done] {
      const bool saved = saveWidgetImage(window, png_path);
      if (!saved) std::fprintf(stderr, "geste-workbench: cannot write %s\n", qPrintable(png_path));
      done(saved ? 0 : 1);
    });
  };
  QObject::connect(sessions, &SessionController::loaded, guard, capture);
  QObject::connect(sessions, &SessionController::cancelled, guard, capture);
  QObject::connect(sessions, &SessionController::failed, guard,
                   [sessions, done, guard](const Error& error) {
                     QObject::disconnect(sessions, nullptr, guard, nullptr);
                     guard->deleteLater();
                     std::fprintf(stderr, "geste-workbench: %s\n", error.toString().c_str());
                     done(1);
                   });
}

}  // namespace geste::app
