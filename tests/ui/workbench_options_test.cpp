// The command line of geste-workbench: FILE, --rate and --columns as for `geste`, the hidden
// --screenshot/--size, and a usage error (never a guess) for what cannot be understood.
#include "ui/workbench_options.h"

#include <QtTest>

using namespace geste;
using namespace geste::app;

namespace {
Result<WorkbenchOptions> parse(QStringList args) {
  args.prepend(QStringLiteral("geste-workbench"));
  return parseWorkbenchOptions(args);
}
}  // namespace

class WorkbenchOptionsTest : public QObject {
  Q_OBJECT

 private slots:
  void fileAndReadOptions();
  void noFileOpensTheStartPage();
  void screenshotOptions();
  void badValuesAreUsageErrors();
};

void WorkbenchOptionsTest::fileAndReadOptions() {
  const auto o =
      parse({QStringLiteral("--rate"), QStringLiteral("200"), QStringLiteral("--columns"),
             QStringLiteral("time,ax,ay,az,-,hx,hy,hz"), QStringLiteral("data/a.txt")});
  QVERIFY(o.ok());
  QCOMPARE(o->file, QStringLiteral("data/a.txt"));
  QCOMPARE(o->read.rate_hz.value_or(0.0), 200.0);
  QVERIFY(o->read.columns.has_value());
  QCOMPARE(o->read.columns->roles.size(), std::size_t{8});
  QCOMPARE(o->read.columns->roles[4], std::string("-"));
  QVERIFY(o->screenshot_path.isEmpty());
}

void WorkbenchOptionsTest::noFileOpensTheStartPage() {
  const auto o = parse({});
  QVERIFY(o.ok());
  QVERIFY(o->file.isEmpty());
  QVERIFY(!o->read.rate_hz);
  QVERIFY(!o->show_help);
  QVERIFY(parse({QStringLiteral("--help")})->show_help);
  QVERIFY(!parse({QStringLiteral("--help")})->help_text.contains(QStringLiteral("screenshot")));
}

void WorkbenchOptionsTest::screenshotOptions() {
  const auto o =
      parse({QStringLiteral("--screenshot"), QStringLiteral("out.png"), QStringLiteral("--size"),
             QStringLiteral("1200x800"), QStringLiteral("a.txt")});
  QVERIFY(o.ok());
  QCOMPARE(o->screenshot_path, QStringLiteral("out.png"));
  QCOMPARE(o->screenshot_size, QSize(1200, 800));
  QCOMPARE(parse({QStringLiteral("--screenshot=x.png")})->screenshot_size, QSize(1400, 900));
  char arg0[] = "geste-workbench";
  char arg1[] = "--screenshot=x.png";
  char* argv[] = {arg0, arg1};
  QVERIFY(wantsScreenshot(2, argv));
  QVERIFY(!wantsScreenshot(1, argv));
}

void WorkbenchOptionsTest::badValuesAreUsageErrors() {
  const QStringList bad[] = {
      {QStringLiteral("--rate"), QStringLiteral("fast")},
      {QStringLiteral("--rate"), QStringLiteral("-5")},
      {QStringLiteral("--columns"), QStringLiteral("time,ax,ax")},
      {QStringLiteral("--size"), QStringLiteral("big")},
      {QStringLiteral("--size"), QStringLiteral("10x10")},
      {QStringLiteral("--frobnicate")},
      {QStringLiteral("a.txt"), QStringLiteral("b.txt")},
  };
  for (const QStringList& args : bad) {
    const auto o = parse(args);
    QVERIFY2(!o.ok(), qPrintable(args.join(QLatin1Char(' '))));
    QCOMPARE(o.error().kind, ErrorKind::kUsage);
    QVERIFY(!o.error().message.empty());
  }
  QVERIFY(
      parse({QStringLiteral("--rate"), QStringLiteral("fast")}).error().message.find("--rate") !=
      std::string::npos);
}

QTEST_GUILESS_MAIN(WorkbenchOptionsTest)
#include "workbench_options_test.moc"
