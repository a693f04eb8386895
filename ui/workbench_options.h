#pragma once
// The command line of geste-workbench:
//   geste-workbench [--rate HZ] [--columns SPEC] [FILE]
// --rate and --columns mean what they mean for `geste` (docs/cli.md, "Session input"). A hidden
// --screenshot OUT.png [--size WxH] renders the window offscreen once FILE is loaded and
// exits: how docs/screenshots/ are regenerated.

#include <QSize>
#include <QString>
#include <QStringList>

#include "core/common/result.h"
#include "core/io/session_reader.h"

namespace geste::app {

struct WorkbenchOptions {
  QString file;                      // "" opens on the start page
  io::ReadOptions read;              // --rate HZ, --columns SPEC
  QString screenshot_path;           // --screenshot OUT.png; "" = an ordinary window
  QSize screenshot_size{1400, 900};  // --size WxH [logical pixels]
  bool show_help = false;
  bool show_version = false;
  QString help_text;
};

// Parses arguments (arguments[0] is the program). An Error of kind kUsage for what cannot be
// understood, with the option named.
Result<WorkbenchOptions> parseWorkbenchOptions(const QStringList& arguments);

// True when `arguments` ask for a screenshot (checked before QApplication exists, to choose
// the offscreen platform).
bool wantsScreenshot(int argc, char** argv);

}  // namespace geste::app
