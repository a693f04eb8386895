// PNG / SVG / PDF of the plots, offscreen: the window shows a processed sample session; each
// file is read back — the PNG with QImage (size, the curves' colours, a white title band),
// the SVG as XML (its title, the charts' axis titles with units, vector paths), the PDF by
// its header and trailer. An unknown suffix or no chart is refused.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include "ui/controllers/export_controller.h"
#include "ui/export/plot_image_export.h"
#include "ui/views/channel_chart_view.h"
#include "ui/plot/channel_groups.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"
#include "ui/views/time_plots_view.h"
#include "export_fixture.h"

using namespace geste;
using namespace geste::app;
using namespace geste::app::test;

namespace {

// The charts the window shows, top to bottom, as the plot export takes them.
std::vector<QWidget*> shownChartWidgets(const MainWindow& window) {
  const std::vector<ChannelChartView*> shown = window.views().plots->shownCharts();
  return std::vector<QWidget*>(shown.begin(), shown.end());
}

int pixelsNear(const QImage& image, const QColor& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) < 40 && std::abs(c.green() - colour.green()) < 40 &&
           std::abs(c.blue() - colour.blue()) < 40;
    }
  }
  return n;
}

}  // namespace

class ExportImagesTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void pngSvgPdfOfTheShownPlots();
  void refusedWithoutChartsOrWithAnUnknownSuffix();
};

void ExportImagesTest::pngSvgPdfOfTheShownPlots() {
  Workbench workbench;
  MainWindow window(&workbench);
  window.resize(1200, 900);
  window.show();
  QSignalSpy loaded(workbench.sessions(), &SessionController::loaded);
  workbench.sessions()->open(sampleFile("static-poses.txt"));
  QVERIFY(loaded.wait(kFixtureWaitMs));
  QTest::qWait(200);  // the plots lay out
  const std::vector<QWidget*> charts = shownChartWidgets(window);
  QVERIFY(charts.size() >= 2);
  for (std::size_t i = 1; i < charts.size(); ++i) {
    QVERIFY(charts[i - 1]->mapTo(window.views().plots, QPoint()).y() <
            charts[i]->mapTo(window.views().plots, QPoint()).y());
  }
  ExportController* exports = workbench.exports();
  QVERIFY(exports != nullptr);
  QVERIFY(exports->plotsTitle().startsWith(QStringLiteral("static-poses.txt — ")));
  QTemporaryDir dir;

  const QString png = dir.filePath(QStringLiteral("plots.png"));
  QVERIFY(exports->exportPlots(shownChartWidgets(window), png).ok());
  QImage image(png);
  QVERIFY(!image.isNull());
  QCOMPARE(image.width(), 2400);  // 1200 px at twice the size
  QVERIFY(image.height() > 800);
  QVERIFY(pixelsNear(image, channelColour("ax")) > 100);  // x red
  QVERIFY(pixelsNear(image, channelColour("az")) > 100);  // z blue
  QCOMPARE(image.pixelColor(image.width() - 4, 4), QColor(Qt::white));  // the title band

  const QString svg = dir.filePath(QStringLiteral("plots.svg"));
  QVERIFY(exports->exportPlots(shownChartWidgets(window), svg).ok());
  QFile svg_file(svg);
  QVERIFY(svg_file.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&svg_file);
  QString title, texts;
  int paths = 0;
  bool root_is_svg = false;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    if (xml.name() == QLatin1String("svg")) root_is_svg = true;
    if (xml.name() == QLatin1String("title")) title = xml.readElementText();
    if (xml.name() == QLatin1String("text")) texts += xml.readElementText() + QLatin1Char('|');
    if (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline")) ++paths;
  }
  QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
  QVERIFY(root_is_svg);
  QVERIFY(title.startsWith(QStringLiteral("static-poses.txt")));
  QVERIFY2(texts.contains(QStringLiteral("Time (s)")), qPrintable(texts.left(400)));  // units
  QVERIFY(texts.contains(QStringLiteral("static-poses.txt")));
  QVERIFY(paths > 10);  // vector curves, not one bitmap

  const QString pdf = dir.filePath(QStringLiteral("plots.pdf"));
  QVERIFY(exports->exportPlots(shownChartWidgets(window), pdf).ok());
  const QByteArray bytes = slurp(pdf);
  QVERIFY(bytes.startsWith("%PDF-1."));
  QVERIFY(bytes.trimmed().endsWith("%%EOF"));
  QVERIFY(bytes.size() > 5000);
}

void ExportImagesTest::refusedWithoutChartsOrWithAnUnknownSuffix() {
  QTemporaryDir dir;
  QVERIFY(!writePlotsImage({}, QStringLiteral("t"), dir.filePath(QStringLiteral("a.png"))).ok());
  QWidget w;
  w.resize(100, 100);
  auto bad = writePlotsImage({&w}, QStringLiteral("t"), dir.filePath(QStringLiteral("a.bmpx")));
  QVERIFY(!bad.ok());
  QCOMPARE(bad.error().kind, ErrorKind::kUsage);
  QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("a.bmpx"))));
  QCOMPARE(imageFormatFor(QStringLiteral("x.PDF")), std::optional<ImageFormat>(ImageFormat::kPdf));
  auto unwritable = writePlotsImage({&w}, QStringLiteral("t"), QStringLiteral("/nonexistent/a.png"));
  QVERIFY(!unwritable.ok());
  QCOMPARE(unwritable.error().kind, ErrorKind::kIo);
}

QTEST_MAIN(ExportImagesTest)
#include "export_images_test.moc"
