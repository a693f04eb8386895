// ProcessingPanel and SiteEditor: every widget writes the ProcessingOptions field the CLI's
// flag writes (mode, method, free axis, --static-until, filter, mass, --gravity /
// --inclination, --site, --true-north), an unchanged value sends no signal, the widgets show
// options set from outside (a project reopened), and the message line says why nothing runs
// or what failed.
#include "ui/views/processing_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include "ui/controllers/processing_controller.h"
#include "ui/models/processing_state.h"
#include "ui/views/processing_panel_site.h"
#include "ui/models/option_words.h"
#include "core/earth/decimal_year.h"
#include "core/earth/model_files.h"
#include "core/earth/site.h"

using namespace geste;
using namespace geste::app;

class ProcessingPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void modeWidgetsWriteTheModeOptions();
  void filterWidgetsWriteTheFilter();
  void massIsForTheDynamicMode();
  void seedGravityIsNotGivenAsTheCliDoes();
  void placeAndDateGiveTheModelsReferences();
  void widgetsShowOptionsSetFromOutside();
  void messageLineSaysWhyAndWhatFailed();
};

void ProcessingPanelTest::modeWidgetsWriteTheModeOptions() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  QSignalSpy changed(&state, &ProcessingState::optionsChanged);
  QVERIFY(state.options().mode == pipeline::Mode::kStatic);
  panel.methodBox()->setCurrentIndex(1);
  QVERIFY(state.options().method == attitude::StaticMethod::kWahba);
  panel.modeBox()->setCurrentIndex(1);
  QVERIFY(state.options().mode == pipeline::Mode::kDynamic);
  QCOMPARE(changed.count(), 2);
  panel.axisBox()->setCurrentIndex(1);
  QVERIFY(state.options().dynamic.axis == attitude::FreeAxis::kY);
  QVERIFY(!state.options().dynamic.static_until_s.has_value());  // automatic
  panel.untilIntervalButton()->setChecked(true);
  QVERIFY(panel.untilBox()->isEnabled());
  panel.untilBox()->setValue(3.5);
  QCOMPARE(state.options().dynamic.static_until_s.value_or(-1.0), 3.5);
  panel.automaticIntervalButton()->setChecked(true);
  QVERIFY(!state.options().dynamic.static_until_s.has_value());
  QVERIFY(!panel.untilBox()->isEnabled());
  QVERIFY(panel.summary().startsWith(QStringLiteral("Dynamic about y")));
}

void ProcessingPanelTest::filterWidgetsWriteTheFilter() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  QCOMPARE(panel.lowpassBox()->text(), QStringLiteral("Off"));
  QVERIFY(!panel.orderBox()->isEnabled());  // no filter: no order to choose
  panel.lowpassBox()->setValue(2.0);
  panel.orderBox()->setValue(4);
  panel.zeroPhaseBox()->setChecked(false);
  panel.prefilterBox()->setValue(10.0);
  const pipeline::FilterOptions& f = state.options().filter;
  QCOMPARE(f.lowpass_hz, 2.0);
  QCOMPARE(f.prefilter_hz, 10.0);
  QCOMPARE(f.order, 4);
  QVERIFY(!f.zero_phase);
  QVERIFY(panel.orderBox()->isEnabled());
  std::string why;
  QVERIFY2(f.isValid(&why), why.c_str());
  QVERIFY(panel.summary().contains(QStringLiteral("low-pass 2 Hz, order 4")));
  QSignalSpy changed(&state, &ProcessingState::optionsChanged);
  panel.lowpassBox()->setValue(2.0);  // the same value: nothing to re-run
  QCOMPARE(changed.count(), 0);
}

void ProcessingPanelTest::massIsForTheDynamicMode() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  QVERIFY(!panel.massBox()->isEnabled());
  panel.modeBox()->setCurrentIndex(1);
  QVERIFY(panel.massBox()->isEnabled());
  panel.massBox()->setValue(40.0);
  QCOMPARE(state.options().mass_kg.value_or(-1.0), 40.0);
  QVERIFY(panel.summary().contains(QStringLiteral("40 kg")));
  panel.massBox()->setValue(0.0);
  QCOMPARE(panel.massBox()->text(), QStringLiteral("None"));
  QVERIFY(!state.options().mass_kg.has_value());
}

void ProcessingPanelTest::seedGravityIsNotGivenAsTheCliDoes() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  SiteEditor* site = panel.site();
  QVERIFY(site->explicitButton()->isChecked());
  QCOMPARE(site->gravityBox()->value(), kSeedGravity_mps2);
  site->gravityBox()->setValue(9.8055);
  site->inclinationBox()->setValue(61.5);
  QCOMPARE(state.options().earth.gravity_mps2.value_or(0.0), 9.8055);
  QCOMPARE(state.options().earth.inclination_deg.value_or(0.0), 61.5);
  QVERIFY(!state.options().earth.site.has_value());
  QVERIFY(site->derivedLabel()->text().contains(QStringLiteral("9.8055")));
  // Back to the report's values: "not given", as `geste attitude` without the flags.
  site->gravityBox()->setValue(kSeedGravity_mps2);
  site->inclinationBox()->setValue(kSeedInclination_deg);
  QVERIFY(!state.options().earth.gravity_mps2.has_value());
  QVERIFY(!state.options().earth.inclination_deg.has_value());
  QVERIFY(!site->northBox()->isEnabled());  // true north needs a place
}

void ProcessingPanelTest::placeAndDateGiveTheModelsReferences() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  SiteEditor* site = panel.site();
  site->placeButton()->setChecked(true);
  site->latitudeBox()->setValue(45.1885);
  site->longitudeBox()->setValue(5.7245);
  site->heightBox()->setValue(212.0);
  site->dateEdit()->setDate(QDate(2026, 6, 1));
  site->northBox()->setCurrentIndex(1);
  const earth::EarthReferenceOptions& e = state.options().earth;
  QVERIFY(e.site.has_value());
  QCOMPARE(e.site->latitude_deg, 45.1885);
  QCOMPARE(e.site->longitude_deg, 5.7245);
  QCOMPARE(e.site->height_m, 212.0);
  const double year = earth::decimalYearFromDate(2026, 6, 1).value();
  QCOMPARE(e.site->decimal_year.value_or(0.0), year);
  QVERIFY(state.options().north == earth::NorthReference::kTrue);
  // The references are the earth module's for that site and date (WMM2025, WGS 84).
  auto model = earth::loadShippedMagneticModel();
  QVERIFY2(model.ok(), model.ok() ? "" : model.error().toString().c_str());
  auto expected = earth::resolveEarthReferences(e, *model);
  QVERIFY(expected.ok());
  auto shown = state.resolvedReferences();
  QVERIFY(shown.ok());
  QCOMPARE(shown->gravity_mps2, expected->gravity_mps2);
  QCOMPARE(shown->inclination_deg, expected->inclination_deg);
  QVERIFY(shown->inclination_deg > 55.0 && shown->inclination_deg < 65.0);  // mid-latitude
  QVERIFY(site->derivedLabel()->text().contains(QStringLiteral("declination")));
  // Back to g and inclination: true north goes with the place.
  site->explicitButton()->setChecked(true);
  QVERIFY(!state.options().earth.site.has_value());
  QVERIFY(state.options().north == earth::NorthReference::kMagnetic);
}

void ProcessingPanelTest::widgetsShowOptionsSetFromOutside() {
  ProcessingState state;
  ProcessingPanel panel(&state, nullptr);
  pipeline::ProcessingOptions o;
  o.mode = pipeline::Mode::kDynamic;
  o.dynamic.axis = attitude::FreeAxis::kZ;
  o.dynamic.static_until_s = 2.25;
  o.filter.lowpass_hz = 5.0;
  o.filter.order = 3;
  o.mass_kg = 72.5;
  o.earth.gravity_mps2 = 9.79;
  QSignalSpy changed(&state, &ProcessingState::optionsChanged);
  state.setOptions(o);
  panel.refresh();
  QCOMPARE(changed.count(), 1);  // refresh writes nothing back
  QCOMPARE(panel.modeBox()->currentIndex(), 1);
  QCOMPARE(panel.axisBox()->currentIndex(), 2);
  QVERIFY(panel.untilIntervalButton()->isChecked());
  QCOMPARE(panel.untilBox()->value(), 2.25);
  QCOMPARE(panel.lowpassBox()->value(), 5.0);
  QCOMPARE(panel.orderBox()->value(), 3);
  QCOMPARE(panel.massBox()->value(), 72.5);
  QCOMPARE(panel.site()->gravityBox()->value(), 9.79);
}

void ProcessingPanelTest::messageLineSaysWhyAndWhatFailed() {
  ProcessingState state;
  ProcessingController controller(&state);
  ProcessingPanel panel(&state, &controller);
  panel.show();
  QVERIFY(panel.messageLabel()->isHidden());
  controller.runNow();  // no session
  QVERIFY(panel.messageLabel()->isVisible());
  QVERIFY(panel.messageLabel()->text().contains(QStringLiteral("Open a session")));
  // A failure: its short form here (the whole message is the window's banner's), naming the
  // setting it is about in the panel's words.
  emit controller.failed(Error::usage("{lowpass_hz}: too long for this session"));
  const QString text = panel.messageLabel()->text();
  QVERIFY2(text.contains(WorkbenchWords::name(Option::kLowpass)), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("above the plots")), qPrintable(text));
  QVERIFY2(!text.contains(QStringLiteral("{")), qPrintable(text));
}

QTEST_MAIN(ProcessingPanelTest)
#include "processing_panel_test.moc"
