#include "ui/workbench_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cmath>
#include <cstring>

namespace geste::app {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("WorkbenchOptions", text); }
}  // namespace

bool wantsScreenshot(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--screenshot") == 0 ||
        std::strncmp(argv[i], "--screenshot=", 13) == 0) {
      return true;
    }
  }
  return false;
}

Result<WorkbenchOptions> parseWorkbenchOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(tr("Geste workbench: open a recorded session and look at it."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QCommandLineOption rate(QStringLiteral("rate"),
                                tr("Sample rate of a file without a time column [Hz]."), tr("HZ"));
  const QCommandLineOption columns(
      QStringLiteral("columns"),
      tr("One role per file column, e.g. time,ax,ay,az,hx,hy,hz,vcc ('-' skips a column)."),
      tr("SPEC"));
  QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                tr("Render the window to OUT.png once FILE is loaded, then exit."),
                                tr("OUT.png"));
  screenshot.setFlags(QCommandLineOption::HiddenFromHelp);
  QCommandLineOption size(QStringLiteral("size"), tr("Screenshot size."), tr("WxH"));
  size.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOptions({rate, columns, screenshot, size});
  parser.addPositionalArgument(QStringLiteral("FILE"), tr("The session to open."), tr("[FILE]"));

  if (!parser.parse(arguments)) return Error::usage(parser.errorText().toStdString());
  WorkbenchOptions out;
  out.show_help = parser.isSet(help);
  out.show_version = parser.isSet(version);
  out.help_text = parser.helpText();

  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1)
    return Error::usage("expected at most one FILE, found " + std::to_string(positional.size()));
  if (!positional.isEmpty()) out.file = positional.front();

  if (parser.isSet(rate)) {
    bool ok = false;
    const double hz = parser.value(rate).toDouble(&ok);
    if (!ok || !std::isfinite(hz) || hz <= 0.0) {
      return Error::usage("--rate: expected a positive number of hertz, found " +
                          quoteFound(parser.value(rate).toStdString()));
    }
    out.read.rate_hz = hz;
  }
  if (parser.isSet(columns)) {
    Result<ColumnSpec> spec = parseColumnSpec(parser.value(columns).toStdString());
    if (!spec) return Error::usage("--columns: " + spec.error().message);
    out.read.columns = std::move(spec).value();
  }
  out.screenshot_path = parser.value(screenshot);
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    bool ok_w = false;
    bool ok_h = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&ok_w) : 0;
    const int h = wh.size() == 2 ? wh[1].toInt(&ok_h) : 0;
    if (!ok_w || !ok_h || w < 200 || h < 150 || w > 8000 || h > 8000) {
      return Error::usage("--size: expected WIDTHxHEIGHT such as 1400x900, found " +
                          quoteFound(parser.value(size).toStdString()));
    }
    out.screenshot_size = QSize(w, h);
  }
  return out;
}

}  // namespace geste::app
