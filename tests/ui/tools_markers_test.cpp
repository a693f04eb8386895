// Event markers: the model (time order, stable ids, names never blank, replace from a project
// file), the controller's commands (add at a time or the view's middle, go to, next/previous),
// and the right panel's list and buttons.
#include <QListView>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include "ui/controllers/tools_controller.h"
#include "ui/models/markers.h"
#include "ui/models/time_window.h"
#include "ui/views/inspector_panel.h"

using namespace geste::app;

namespace {
std::vector<double> times(const MarkerModel& m) {
  std::vector<double> t;
  for (const Marker& k : m.markers()) t.push_back(k.time_s);
  return t;
}

QPushButton* button(QWidget* panel, const QString& text) {
  for (QPushButton* b : panel->findChildren<QPushButton*>()) {
    if (b->text() == text) return b;
  }
  return nullptr;
}

struct Tools {
  TimeWindow window;
  ToolsController tools{&window};
  Tools() { window.setFull({0.0, 100.0}, 0.01); }
};
}  // namespace

class ToolsMarkersTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void markersStayInTimeOrderWithStableIds();
  void emptyNamesGetANumberedName();
  void renameRejectsBlankNamesAndUnknownIds();
  void editingTheListRenames();
  void removeDeletesOnlyThatMarker();
  void setMarkersKeepsIdsAndContinuesAfterTheLargest();
  void addMarkerDefaultsToTheMiddleOfTheViewAndClamps();
  void goToCentresTheViewKeepingTheZoom();
  void nextAndPreviousWalkTheMarkers();
  void panelButtonsAddRenameDeleteGoTo();
};

void ToolsMarkersTest::markersStayInTimeOrderWithStableIds() {
  MarkerModel m;
  QSignalSpy changed(&m, &MarkerModel::markersChanged);
  const int late = m.add(5.0, QStringLiteral("Release"));
  const int early = m.add(1.0, QStringLiteral("Draw"));
  const int middle = m.add(3.0, QStringLiteral("Anchor"));
  QCOMPARE(times(m), (std::vector<double>{1.0, 3.0, 5.0}));
  QCOMPARE(m.rowOf(early), 0);
  QCOMPARE(m.rowOf(middle), 1);
  QCOMPARE(m.rowOf(late), 2);
  QVERIFY(late != early && early != middle && late != middle);
  QCOMPARE(changed.count(), 3);
  QVERIFY(m.moveTo(early, 9.0));  // moved: re-sorted, same id
  QCOMPARE(m.rowOf(early), 2);
  QCOMPARE(m.find(early)->name, QStringLiteral("Draw"));
  QCOMPARE(m.data(m.index(0), MarkerModel::kIdRole).toInt(), middle);
  QCOMPARE(m.data(m.index(0), MarkerModel::kTimeRole).toDouble(), 3.0);
  QCOMPARE(m.data(m.index(0), Qt::DisplayRole).toString(), QStringLiteral("3.000 s — Anchor"));
}

void ToolsMarkersTest::emptyNamesGetANumberedName() {
  MarkerModel m;
  const int a = m.add(1.0);
  const int b = m.add(2.0, QStringLiteral("   "));
  QCOMPARE(m.find(a)->name, QStringLiteral("Marker %1").arg(a));
  QCOMPARE(m.find(b)->name, QStringLiteral("Marker %1").arg(b));
  const int c = m.add(3.0, QStringLiteral("  Rep 3 start "));
  QCOMPARE(m.find(c)->name, QStringLiteral("Rep 3 start"));  // trimmed
}

void ToolsMarkersTest::renameRejectsBlankNamesAndUnknownIds() {
  MarkerModel m;
  const int id = m.add(1.0, QStringLiteral("Draw"));
  QSignalSpy changed(&m, &MarkerModel::markersChanged);
  QVERIFY(m.rename(id, QStringLiteral("Full draw")));
  QCOMPARE(m.find(id)->name, QStringLiteral("Full draw"));
  QVERIFY(!m.rename(id, QStringLiteral("  ")));
  QCOMPARE(m.find(id)->name, QStringLiteral("Full draw"));
  QVERIFY(!m.rename(id + 100, QStringLiteral("x")));
  QCOMPARE(changed.count(), 1);
}

void ToolsMarkersTest::editingTheListRenames() {
  MarkerModel m;
  const int id = m.add(2.0, QStringLiteral("Draw"));
  QVERIFY(m.flags(m.index(0)).testFlag(Qt::ItemIsEditable));
  QCOMPARE(m.data(m.index(0), Qt::EditRole).toString(), QStringLiteral("Draw"));
  QVERIFY(m.setData(m.index(0), QStringLiteral("Release"), Qt::EditRole));
  QCOMPARE(m.find(id)->name, QStringLiteral("Release"));
  QVERIFY(!m.setData(m.index(0), QString(), Qt::EditRole));
}

void ToolsMarkersTest::removeDeletesOnlyThatMarker() {
  MarkerModel m;
  const int a = m.add(1.0, QStringLiteral("a"));
  const int b = m.add(2.0, QStringLiteral("b"));
  const int c = m.add(3.0, QStringLiteral("c"));
  QVERIFY(m.remove(b));
  QCOMPARE(m.rowCount(), 2);
  QVERIFY(!m.find(b));
  QVERIFY(m.find(a) && m.find(c));
  QVERIFY(!m.remove(b));
  // Ids are never reused.
  const int d = m.add(2.0);
  QVERIFY(d != a && d != b && d != c);
}

void ToolsMarkersTest::setMarkersKeepsIdsAndContinuesAfterTheLargest() {
  MarkerModel m;
  m.add(50.0, QStringLiteral("old"));
  m.setMarkers({{7, QStringLiteral("Release"), 4.0}, {3, QStringLiteral("Draw"), 1.5},
                {5, QString(), 2.0}});
  QCOMPARE(m.rowCount(), 3);
  QCOMPARE(times(m), (std::vector<double>{1.5, 2.0, 4.0}));
  QCOMPARE(m.find(7)->name, QStringLiteral("Release"));
  QCOMPARE(m.find(5)->name, QStringLiteral("Marker 5"));
  QCOMPARE(m.add(9.0), 8);
}

void ToolsMarkersTest::addMarkerDefaultsToTheMiddleOfTheViewAndClamps() {
  Tools t;
  t.window.setVisible({20.0, 30.0});
  const int mid = t.tools.addMarker();
  QCOMPARE(t.tools.markers()->find(mid)->time_s, 25.0);
  const int clamped = t.tools.addMarker(250.0, QStringLiteral("late"));
  QCOMPARE(t.tools.markers()->find(clamped)->time_s, 100.0);
  // Under the crosshair when the pointer is over a chart.
  t.tools.cursors()->setHover(42.0);
  const int hovered = t.tools.addMarker();
  QCOMPARE(t.tools.markers()->find(hovered)->time_s, 42.0);
}

void ToolsMarkersTest::goToCentresTheViewKeepingTheZoom() {
  Tools t;
  t.window.setVisible({0.0, 10.0});
  const int id = t.tools.addMarker(60.0, QStringLiteral("Release"));
  t.tools.goToMarker(id);
  QCOMPARE(t.window.visible(), (TimeRange{55.0, 65.0}));
  QCOMPARE(*t.tools.cursors()->cursorAS(), 60.0);
  // Near the end the view is moved in, not cut.
  const int end = t.tools.addMarker(99.0);
  t.tools.goToMarker(end);
  QCOMPARE(t.window.visible(), (TimeRange{90.0, 100.0}));
  QCOMPARE(*t.tools.cursors()->cursorAS(), 99.0);
}

void ToolsMarkersTest::nextAndPreviousWalkTheMarkers() {
  Tools t;
  t.window.setVisible({0.0, 10.0});
  t.tools.addMarker(30.0);
  t.tools.addMarker(10.0);
  t.tools.addMarker(20.0);
  t.tools.goToNextMarker();  // no cursor A: the first after the view's start
  QCOMPARE(*t.tools.cursors()->cursorAS(), 10.0);
  t.tools.goToNextMarker();
  QCOMPARE(*t.tools.cursors()->cursorAS(), 20.0);
  t.tools.goToNextMarker();
  QCOMPARE(*t.tools.cursors()->cursorAS(), 30.0);
  t.tools.goToNextMarker();  // none after: stays
  QCOMPARE(*t.tools.cursors()->cursorAS(), 30.0);
  t.tools.goToPreviousMarker();
  QCOMPARE(*t.tools.cursors()->cursorAS(), 20.0);
  t.tools.goToPreviousMarker();
  t.tools.goToPreviousMarker();
  QCOMPARE(*t.tools.cursors()->cursorAS(), 10.0);
}

void ToolsMarkersTest::panelButtonsAddRenameDeleteGoTo() {
  Tools t;
  InspectorPanel panel(&t.tools);
  panel.show();
  t.window.setVisible({40.0, 50.0});
  QPushButton* add = button(&panel, QStringLiteral("Add"));
  QPushButton* remove = button(&panel, QStringLiteral("Delete"));
  QPushButton* go = button(&panel, QStringLiteral("Go to"));
  QVERIFY(add && remove && go);
  QVERIFY(!remove->isEnabled() && !go->isEnabled());  // nothing selected
  t.tools.placeCursorA(12.5);
  add->click();  // at cursor A
  t.window.setVisible({40.0, 50.0});
  t.tools.clearCursors();
  add->click();  // no cursor A: the middle of the view
  QCOMPARE(times(*t.tools.markers()), (std::vector<double>{12.5, 45.0}));

  QListView* list = panel.markerList();
  list->setCurrentIndex(t.tools.markers()->index(0));
  QVERIFY(remove->isEnabled() && go->isEnabled());
  QCOMPARE(panel.selectedMarkerId(), t.tools.markers()->markers()[0].id);
  go->click();
  QCOMPARE(*t.tools.cursors()->cursorAS(), 12.5);
  QCOMPARE(t.window.visible(), (TimeRange{7.5, 17.5}));

  // Rename in place, as a double-click does.
  QVERIFY(t.tools.markers()->setData(list->currentIndex(), QStringLiteral("Release")));
  QCOMPARE(t.tools.markers()->markers()[0].name, QStringLiteral("Release"));

  remove->click();
  QCOMPARE(times(*t.tools.markers()), (std::vector<double>{45.0}));
  // Whatever the list selects next is a marker that exists, and the buttons say so.
  const int selected = panel.selectedMarkerId();
  QCOMPARE(remove->isEnabled(), selected != 0);
  if (selected != 0) QVERIFY(t.tools.markers()->find(selected));
}

QTEST_MAIN(ToolsMarkersTest)
#include "tools_markers_test.moc"
