// The Protocol panel in the window, on the bundled samples: choosing the protocol and its
// parameters in the widgets reaches the controller (and only the parameters of that protocol
// are shown), Run fills the table with the truth's reps or shots (data/*.truth.json), units
// in the headers and numbers in the user's locale; clicking row k puts cursors A and B on
// that rep's start and end and the plots around it; a panel re-made over the same workbench
// shows the same table; the outputs need a table first.
#include "ui/views/protocol_panel.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ui/controllers/protocol_controller.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"
#include "ui/views/main_window.h"
#include "ui/workbench.h"

using namespace geste;
using namespace geste::app;

namespace {
constexpr int kWaitMs = 30000;

QString sample(const char* name) {
  return QDir(QStringLiteral(GESTE_SOURCE_DATA_DIR)).filePath(QString::fromLatin1(name));
}

nlohmann::json truth(const char* stem) {
  std::ifstream in(sample(stem).toStdString() + ".truth.json");
  return nlohmann::json::parse(in);
}

struct Window {
  Workbench workbench;
  MainWindow window{&workbench};
  ProtocolPanel* panel() const { return window.views().protocol_panel; }
  bool open(const char* name) {
    bool loaded = false;
    auto c = QObject::connect(workbench.sessions(), &SessionController::loaded,
                              [&] { loaded = true; });
    workbench.sessions()->open(sample(name));
    const bool ok = QTest::qWaitFor([&] { return loaded; }, kWaitMs);
    QObject::disconnect(c);
    return ok && workbench.processingState()->calibration().has_value();
  }
  bool run() {
    ProtocolController* p = workbench.protocols();
    bool ended = false;
    auto a = QObject::connect(p, &ProtocolController::finished, [&] { ended = true; });
    auto b = QObject::connect(p, &ProtocolController::failed, [&] { ended = true; });
    panel()->runButton()->click();
    const bool ok = QTest::qWaitFor([&] { return ended; }, kWaitMs);
    QObject::disconnect(a);
    QObject::disconnect(b);
    return ok && p->outcome() != nullptr;
  }
  void choose(protocols::Protocol protocol) {
    QComboBox* box = panel()->protocolBox();
    box->setCurrentIndex(box->findData(static_cast<int>(protocol)));
  }
};

int column(const QTableWidget* table, const QString& key) {
  for (int c = 0; c < table->columnCount(); ++c) {
    if (table->horizontalHeaderItem(c)->text().section(QLatin1Char('\n'), 0, 0) == key) return c;
  }
  return -1;
}
}  // namespace

class ProtocolPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void cleanup() { QLocale::setDefault(QLocale::c()); }
  void liftingTableAndRowClicks();
  void archeryTableInFrench();
  void parametersFollowTheProtocol();
  void aPanelRemadeShowsTheSameTable();
};

void ProtocolPanelTest::liftingTableAndRowClicks() {
  Window w;
  w.window.show();
  QVERIFY(w.open("guided-lift.txt"));
  const nlohmann::json t = truth("guided-lift");
  ProtocolPanel* panel = w.panel();
  QVERIFY(!panel->exportButton()->isEnabled());
  QVERIFY(!panel->reportButton()->isEnabled());
  w.choose(protocols::Protocol::kLifting);
  panel->massBox()->setValue(t["mass_kg"].get<double>());
  QCOMPARE(*w.workbench.protocols()->options().lifting.mass_kg, t["mass_kg"].get<double>());
  QVERIFY(w.run());
  QTableWidget* table = panel->table();
  QCOMPARE(table->rowCount(), static_cast<int>(t["reps"].size()));
  QVERIFY(panel->exportButton()->isEnabled());
  QVERIFY(panel->reportButton()->isEnabled());
  // Units in the headers.
  const int peak = column(table, QStringLiteral("peak_velocity_mps"));
  QVERIFY(peak >= 0);
  QCOMPARE(table->horizontalHeaderItem(peak)->text(), QStringLiteral("peak_velocity_mps\n[m/s]"));
  const int power = column(table, QStringLiteral("mean_power_w"));
  QVERIFY(power >= 0);
  QVERIFY(table->horizontalHeaderItem(power)->text().endsWith(QStringLiteral("[W]")));
  for (int k = 0; k < table->rowCount(); ++k) {
    const double shown = table->item(k, peak)->text().toDouble();
    const double true_peak = t["reps"][k]["peak_up_velocity_mps"].get<double>();
    QVERIFY(std::abs(shown - true_peak) < 0.05 * true_peak);
  }
  QVERIFY(panel->summaryLabel()->text().contains(QStringLiteral("velocity_loss_pct")));

  // Row k: cursors on the rep's start and end (the truth's, within 50 ms), plots around it.
  for (int k = 0; k < table->rowCount(); ++k) {
    table->selectRow(k);
    const CursorModel* cursors = w.workbench.tools()->cursors();
    QVERIFY(cursors->cursorAS() && cursors->cursorBS());
    const double a = *cursors->cursorAS(), b = *cursors->cursorBS();
    QVERIFY2(std::abs(a - t["reps"][k]["up_start_s"].get<double>()) < 0.05, qPrintable(QString::number(a)));
    QVERIFY2(std::abs(b - t["reps"][k]["down_end_s"].get<double>()) < 0.05, qPrintable(QString::number(b)));
    const TimeRange visible = w.workbench.timeWindow()->visible();
    QVERIFY(visible.begin_s <= a && visible.end_s >= b);
    QVERIFY(visible.spanS() < 0.5 * w.workbench.timeWindow()->full().spanS());
  }
}

void ProtocolPanelTest::archeryTableInFrench() {
  QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  Window w;
  QVERIFY(w.open("archery-draw.txt"));
  const nlohmann::json t = truth("archery-draw");
  w.choose(protocols::Protocol::kArchery);
  QVERIFY(w.run());
  QTableWidget* table = w.panel()->table();
  QCOMPARE(table->rowCount(), static_cast<int>(t["shots"].size()));
  const int release = column(table, QStringLiteral("release_s"));
  QVERIFY(release >= 0);
  QVERIFY(table->horizontalHeaderItem(release)->text().endsWith(QStringLiteral("[s]")));
  const QString text = table->item(0, release)->text();
  QVERIFY2(text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('.')), qPrintable(text));
  bool ok = false;
  const double release_s = QLocale().toDouble(text, &ok);
  QVERIFY(ok);
  QVERIFY(std::abs(release_s - t["shots"][0]["release_s"].get<double>()) < 0.01);
  const int smooth = column(table, QStringLiteral("smooth"));
  QVERIFY(smooth >= 0);
  QCOMPARE(table->item(0, smooth)->text(),
           t["shots"][0]["smooth_draw"].get<bool>() ? QStringLiteral("yes") : QStringLiteral("no"));
  table->selectRow(0);
  const CursorModel* cursors = w.workbench.tools()->cursors();
  QVERIFY(std::abs(*cursors->cursorAS() - t["shots"][0]["raise_start_s"].get<double>()) < 0.05);
  QVERIFY(std::abs(*cursors->cursorBS() - t["shots"][0]["follow_through_end_s"].get<double>()) < 0.05);
}

void ProtocolPanelTest::parametersFollowTheProtocol() {
  Window w;
  w.window.show();
  ProtocolPanel* panel = w.panel();
  w.choose(protocols::Protocol::kLifting);
  QVERIFY(panel->massBox()->isVisibleTo(panel));
  QVERIFY(!panel->maxJerkBox()->isVisibleTo(panel));
  w.choose(protocols::Protocol::kArchery);
  QCOMPARE(w.workbench.protocols()->options().protocol, protocols::Protocol::kArchery);
  QVERIFY(!panel->massBox()->isVisibleTo(panel));
  QVERIFY(panel->maxJerkBox()->isVisibleTo(panel));
  QVERIFY(panel->bowButton()->isVisibleTo(panel));
  panel->maxJerkBox()->setValue(30.0);
  QCOMPARE(w.workbench.protocols()->options().archery.max_smooth_jerk_rms_mps3, 30.0);
  w.choose(protocols::Protocol::kHolds);
  QVERIFY(panel->minHoldBox()->isVisibleTo(panel));
  panel->minHoldBox()->setValue(1.5);
  QCOMPARE(w.workbench.protocols()->options().holds.min_hold_s, 1.5);
  w.choose(protocols::Protocol::kCyclic);
  QVERIFY(panel->startMarkerBox()->isVisibleTo(panel));
  QVERIFY(!w.workbench.protocols()->options().cyclic.start_marker_s.has_value());  // "none"
  panel->startMarkerBox()->setValue(2.0);
  QCOMPARE(*w.workbench.protocols()->options().cyclic.start_marker_s, 2.0);
  // Without a session Run says why in the panel.
  panel->runButton()->click();
  QVERIFY(panel->errorLabel()->isVisibleTo(panel));
  QCOMPARE(panel->errorLabel()->text(), w.workbench.protocols()->blocker());
}

void ProtocolPanelTest::aPanelRemadeShowsTheSameTable() {
  Window w;
  QVERIFY(w.open("guided-lift.txt"));
  w.choose(protocols::Protocol::kLifting);
  w.panel()->massBox()->setValue(40.0);
  QVERIFY(w.run());
  ProtocolPanel again(w.workbench.protocols());
  QCOMPARE(again.protocolBox()->currentData().toInt(), static_cast<int>(protocols::Protocol::kLifting));
  QCOMPARE(again.massBox()->value(), 40.0);
  QCOMPARE(again.table()->rowCount(), w.panel()->table()->rowCount());
  QCOMPARE(again.table()->columnCount(), w.panel()->table()->columnCount());
  for (int c = 0; c < again.table()->columnCount(); ++c) {
    QCOMPARE(again.table()->item(0, c)->text(), w.panel()->table()->item(0, c)->text());
  }
  QCOMPARE(again.summaryLabel()->text(), w.panel()->summaryLabel()->text());
}

QTEST_MAIN(ProtocolPanelTest)
#include "protocol_panel_test.moc"
