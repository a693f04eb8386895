// geste-workbench: the Qt workbench. Everything lives in geste_app; this only reads the
// command line, builds the Workbench (the models and controllers) and shows the window.
#include <QApplication>
#include <QTimer>
#include <cstdio>

#include "ui/controllers/language_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/screenshot.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/workbench_options.h"
#include "core/common/version.h"

int main(int argc, char** argv) {
  // A screenshot needs no display: choose the offscreen platform unless told otherwise.
  if (geste::app::wantsScreenshot(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("geste-workbench"));
  QApplication::setApplicationDisplayName(QStringLiteral("Geste workbench"));
  QApplication::setApplicationVersion(QString::fromLatin1(geste::kVersion));
  QApplication::setOrganizationName(QStringLiteral("Geste"));
  // English or French (the saved choice, else the system locale's) before any label exists.
  geste::app::LanguageController::instance()->applySaved();

  auto options = geste::app::parseWorkbenchOptions(QApplication::arguments());
  if (!options) {
    std::fprintf(stderr, "geste-workbench: %s\n", options.error().toString().c_str());
    return 2;
  }
  if (options->show_help) {
    std::fputs(qPrintable(options->help_text), stdout);
    return 0;
  }
  if (options->show_version) {
    std::printf("geste-workbench %s\n", geste::kVersion);
    return 0;
  }

  geste::app::Workbench workbench;
  geste::app::SessionController* sessions = workbench.sessions();
  geste::app::MainWindow window(&workbench);
  if (!options->screenshot_path.isEmpty()) {
    window.resize(options->screenshot_size);
    window.show();
    const auto done = [](int status) { QCoreApplication::exit(status); };
    if (options->file.isEmpty()) {
      QTimer::singleShot(0, &window, [&window, &options, done] {
        done(geste::app::saveWidgetImage(&window, options->screenshot_path) ? 0 : 1);
      });
    } else {
      geste::app::captureAfterLoad(&window, sessions, options->screenshot_path, done);
      sessions->openWith(options->file, options->read);
    }
    return QApplication::exec();
  }
  window.restoreLayout();
  window.show();
  if (!options->file.isEmpty()) sessions->openWith(options->file, options->read);
  return QApplication::exec();
}
