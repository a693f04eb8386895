// The workbench's CSV and .mat export, offscreen, against the CLI: a sample session read and
// processed through the GUI's controllers, exported through the Export dialog, gives the file
// `geste attitude` / `geste dynamic` writes with the same options, byte for byte (the geste
// binary built beside this test is run). Presets, the selected range, the metadata header,
// cancel and errors; the .mat file read back with matio.
#include <matio.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QTemporaryDir>
#include <cstring>

#include "ui/controllers/export_controller.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/export/mat_export.h"
#include "ui/models/cursors.h"
#include "export_fixture.h"

using namespace geste;
using namespace geste::app;
using namespace geste::app::test;

namespace {

// Exports through the dialog as a user would: tick `columns`, pick the format and the span,
// type the file, press Export; waits for the controller to finish.
bool exportThroughDialog(ExportController& exports, const QString& path,
                         const std::vector<std::string>& columns, ExportFormat format,
                         bool metadata, bool range) {
  ExportDialog* dialog = exports.showCsvDialog(nullptr);
  if (dialog == nullptr) return false;
  dialog->selectColumns(columns);
  dialog->formatBox()->setCurrentIndex(dialog->formatBox()->findData(static_cast<int>(format)));
  dialog->metadataBox()->setChecked(metadata);
  (range ? dialog->rangeButton() : dialog->wholeSessionButton())->setChecked(true);
  dialog->pathEdit()->setText(path);
  QSignalSpy finished(&exports, &ExportController::finished);
  QSignalSpy failed(&exports, &ExportController::failed);
  QPushButton* ok = dialog->buttons()->button(QDialogButtonBox::Ok);
  if (!ok->isEnabled()) return false;
  ok->click();
  if (!finished.wait(kFixtureWaitMs)) {
    if (!failed.isEmpty()) qWarning("export failed: %s", failed.first().first().value<Error>().toString().c_str());
    return false;
  }
  return true;
}

std::vector<std::string> resultColumns(const ExportCurves& curves) {
  std::vector<std::string> out;
  for (const ExportCurve& c : curves.curves()) {
    if (c.source == ExportCurve::Source::kResult) out.push_back(c.column);
  }
  return out;
}

// The lines of `csv` from the header on (metadata lines dropped), split.
QList<QByteArray> tableLines(const QByteArray& csv) {
  QList<QByteArray> lines = csv.split('\n');
  while (!lines.isEmpty() && lines.front().startsWith('#')) lines.pop_front();
  return lines;
}

}  // namespace

class ExportCsvTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }
  void staticDefaultExportIsTheCliFileByteForByte();
  void staticEveryColumnFilteredWithMetadataIsTheCliFile();
  void dynamicWithMassAndAngleIsTheCliFile();
  void defaultTicksAreTheCliColumnsAndRangeNeedsASelection();
  void selectedRangeIsTheCliRowsInThatRange();
  void frenchExcelPresetReadsBackAsTheSameNumbers();
  void rawChannelsExportBeforeAnyProcessing();
  void matFileReadsBackBitForBit();
  void unwritableFolderFailsWithThePath();
  void matVariableNamesAreValidIdentifiers();
};

void ExportCsvTest::staticDefaultExportIsTheCliFileByteForByte() {
  ProcessedFixture f;
  const QString session = sampleFile("static-poses.txt");
  QVERIFY(f.open(session));
  ExportController exports(&f.sessions, &f.state);
  QTemporaryDir dir;
  const QString gui = dir.filePath(QStringLiteral("gui.csv"));
  const QString cli = dir.filePath(QStringLiteral("cli.csv"));
  QVERIFY(exportThroughDialog(exports, gui, exports.currentCurves().standardColumns(),
                              ExportFormat::kCsvStandard, false, false));
  QVERIFY(runCli({QStringLiteral("attitude"), session, QStringLiteral("--calibration"),
                  sampleCalibration(), QStringLiteral("-o"), cli}));
  const QByteArray expected = slurp(cli);
  QVERIFY(expected.startsWith("time_s,roll_deg,pitch_deg,yaw_deg\n"));
  QCOMPARE(expected.count('\n'), 10801);  // 54 s at 200 Hz, and the header
  QVERIFY(slurp(gui) == expected);
}

void ExportCsvTest::staticEveryColumnFilteredWithMetadataIsTheCliFile() {
  ProcessedFixture f;
  const QString session = sampleFile("static-poses.txt");
  QVERIFY(f.open(session));
  pipeline::FilterOptions filter;
  filter.lowpass_hz = 4.0;
  filter.prefilter_hz = 20.0;
  filter.order = 3;
  f.state.setFilter(filter);
  f.state.setStaticMethod(attitude::StaticMethod::kWahba);
  QVERIFY(f.waitForRun());
  ExportController exports(&f.sessions, &f.state);
  QTemporaryDir dir;
  const QString gui = dir.filePath(QStringLiteral("gui.csv"));
  const QString cli = dir.filePath(QStringLiteral("cli.csv"));
  QVERIFY(exportThroughDialog(exports, gui, resultColumns(exports.currentCurves()),
                              ExportFormat::kCsvStandard, true, false));
  QVERIFY(runCli({QStringLiteral("attitude"), session, QStringLiteral("--calibration"),
                  sampleCalibration(), QStringLiteral("--method"), QStringLiteral("wahba"),
                  QStringLiteral("--lowpass"), QStringLiteral("4"), QStringLiteral("--prefilter"),
                  QStringLiteral("20"), QStringLiteral("--order"), QStringLiteral("3"),
                  QStringLiteral("--with-quaternion"), QStringLiteral("--with-flags"),
                  QStringLiteral("--with-calibrated"), QStringLiteral("--with-reliability"),
                  QStringLiteral("--with-metadata"), QStringLiteral("-o"), cli}));
  const QByteArray expected = slurp(cli);
  QVERIFY(expected.startsWith("# software: geste "));
  QVERIFY(expected.contains(",field_norm,reliable,filtered\n"));
  QVERIFY(expected.contains("# filter: "));
  QVERIFY(expected.contains(",q_w,q_x,q_y,q_z,moving,disturbed,no_attitude,"));
  QVERIFY(slurp(gui) == expected);
}

void ExportCsvTest::dynamicWithMassAndAngleIsTheCliFile() {
  ProcessedFixture f;
  const QString session = sampleFile("dynamic-z.txt");
  QVERIFY(f.open(session));
  f.state.setMode(pipeline::Mode::kDynamic);
  f.state.setFreeAxis(attitude::FreeAxis::kZ);
  f.state.setMass(2.5);
  QVERIFY(f.waitForRun());
  QCOMPARE(f.state.result()->mode, pipeline::Mode::kDynamic);
  ExportController exports(&f.sessions, &f.state);
  const ExportCurves curves = exports.currentCurves();
  QVERIFY(curves.find("theta_deg") != nullptr);
  QVERIFY(curves.find("power_W") != nullptr && curves.find("power_W")->standard);
  QTemporaryDir dir;
  const QString gui = dir.filePath(QStringLiteral("gui.csv"));
  const QString cli = dir.filePath(QStringLiteral("cli.csv"));
  std::vector<std::string> columns = curves.standardColumns();
  columns.push_back("theta_deg");
  QVERIFY(exportThroughDialog(exports, gui, columns, ExportFormat::kCsvStandard, false, false));
  QVERIFY(runCli({QStringLiteral("dynamic"), session, QStringLiteral("--calibration"),
                  sampleCalibration(), QStringLiteral("--axis"), QStringLiteral("z"),
                  QStringLiteral("--mass"), QStringLiteral("2.5"), QStringLiteral("--with-angle"),
                  QStringLiteral("-o"), cli}));
  const QByteArray expected = slurp(cli);
  QVERIFY(expected.startsWith("time_s,ax_mps2,ay_mps2,az_mps2,vx_mps,"));
  QVERIFY(slurp(gui) == expected);
}

void ExportCsvTest::defaultTicksAreTheCliColumnsAndRangeNeedsASelection() {
  ProcessedFixture f;
  QVERIFY(f.open(sampleFile("static-poses.txt")));
  CursorModel cursors;
  ExportController exports(&f.sessions, &f.state, &cursors);
  ExportDialog* dialog = exports.showCsvDialog(nullptr);
  QVERIFY(dialog != nullptr);
  std::vector<std::string> ticked;
  for (int i = 0; i < dialog->curveList()->count(); ++i) {
    if (dialog->curveList()->item(i)->checkState() == Qt::Checked) {
      ticked.push_back(dialog->curveList()->item(i)->data(Qt::UserRole).toString().toStdString());
    }
  }
  QCOMPARE(ticked, (std::vector<std::string>{"roll_deg", "pitch_deg", "yaw_deg"}));
  QVERIFY(!dialog->rangeButton()->isEnabled());
  QVERIFY(dialog->wholeSessionButton()->isChecked());
  QVERIFY(dialog->metadataBox()->isEnabled());
  // No file yet: Export is disabled and says why; no curve: the same.
  QVERIFY(!dialog->buttons()->button(QDialogButtonBox::Ok)->isEnabled());
  dialog->pathEdit()->setText(QStringLiteral("/tmp/x.csv"));
  QVERIFY(dialog->buttons()->button(QDialogButtonBox::Ok)->isEnabled());
  dialog->selectColumns({});
  QVERIFY(!dialog->buttons()->button(QDialogButtonBox::Ok)->isEnabled());
  // The format changes the file's suffix.
  dialog->formatBox()->setCurrentIndex(
      dialog->formatBox()->findData(static_cast<int>(ExportFormat::kMat)));
  QCOMPARE(dialog->pathEdit()->text(), QStringLiteral("/tmp/x.mat"));
  dialog->close();

  cursors.setRange(TimeRange{10.0, 12.0});
  dialog = exports.showCsvDialog(nullptr);
  QVERIFY(dialog->rangeButton()->isEnabled());
  QVERIFY(dialog->rangeButton()->isChecked());  // a selection is what the user meant
  QVERIFY(dialog->rangeButton()->text().contains(QStringLiteral("10.000")));
  dialog->close();
}

void ExportCsvTest::selectedRangeIsTheCliRowsInThatRange() {
  ProcessedFixture f;
  const QString session = sampleFile("static-poses.txt");
  QVERIFY(f.open(session));
  CursorModel cursors;
  cursors.setRange(TimeRange{10.0025, 12.5});
  ExportController exports(&f.sessions, &f.state, &cursors);
  QTemporaryDir dir;
  const QString gui = dir.filePath(QStringLiteral("gui.csv"));
  const QString cli = dir.filePath(QStringLiteral("cli.csv"));
  QVERIFY(exportThroughDialog(exports, gui, exports.currentCurves().standardColumns(),
                              ExportFormat::kCsvStandard, true, true));
  QVERIFY(runCli({QStringLiteral("attitude"), session, QStringLiteral("--calibration"),
                  sampleCalibration(), QStringLiteral("-o"), cli}));
  // The CLI's rows whose time is in [10.0025, 12.5], in the CLI's bytes.
  const QList<QByteArray> all = tableLines(slurp(cli));
  QByteArray expected = all.front() + '\n';
  int rows = 0;
  for (qsizetype i = 1; i < all.size(); ++i) {
    if (all[i].isEmpty()) continue;
    const double t = all[i].left(all[i].indexOf(',')).toDouble();
    if (t >= 10.0025 && t <= 12.5) {
      expected += all[i] + '\n';
      ++rows;
    }
  }
  QCOMPARE(rows, 500);  // 10.005 .. 12.5 s at 200 Hz
  const QByteArray written = slurp(gui);
  QVERIFY(written.contains("# range_s: 10.0025 to 12.5\n"));
  QVERIFY(written.contains("# calibration: " + sampleCalibration().toUtf8() + '\n'));
  QByteArray table;
  for (const QByteArray& line : tableLines(written)) {
    if (!line.isEmpty()) table += line + '\n';
  }
  QVERIFY(table == expected);
}

void ExportCsvTest::frenchExcelPresetReadsBackAsTheSameNumbers() {
  ProcessedFixture f;
  const QString session = sampleFile("static-poses.txt");
  QVERIFY(f.open(session));
  ExportController exports(&f.sessions, &f.state);
  QTemporaryDir dir;
  const QString fr = dir.filePath(QStringLiteral("excel.csv"));
  const QString cli = dir.filePath(QStringLiteral("cli.csv"));
  QVERIFY(exportThroughDialog(exports, fr, exports.currentCurves().standardColumns(),
                              ExportFormat::kCsvFrenchExcel, false, false));
  QVERIFY(runCli({QStringLiteral("attitude"), session, QStringLiteral("--calibration"),
                  sampleCalibration(), QStringLiteral("-o"), cli}));
  QByteArray french = slurp(fr);
  QVERIFY(french.startsWith("\xEF\xBB\xBFtime_s;roll_deg;pitch_deg;yaw_deg\n"));
  // The same digits with the characters swapped: the CLI's numbers, readable by Excel.
  QByteArray mapped = slurp(cli);
  for (char& c : mapped) {
    if (c == ',') c = ';';
    else if (c == '.') c = ',';
  }
  QVERIFY(french.mid(3) == mapped);
}

void ExportCsvTest::rawChannelsExportBeforeAnyProcessing() {
  ProcessedFixture f;
  QVERIFY(f.open(sampleFile("static-poses.txt"), QString()));  // no calibration: no run
  QVERIFY(f.state.run() == nullptr);
  ExportController exports(&f.sessions, &f.state);
  const ExportCurves curves = exports.currentCurves();
  QVERIFY(curves.result() == nullptr);
  QCOMPARE(curves.standardColumns(),
           (std::vector<std::string>{"ax (V)", "ay (V)", "az (V)", "hx (V)", "hy (V)", "hz (V)",
                                     "vcc (V)"}));
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("raw.csv"));
  ExportDialog* dialog = exports.showCsvDialog(nullptr);
  QVERIFY(!dialog->metadataBox()->isEnabled());  // nothing processed to describe
  dialog->close();
  QVERIFY(exportThroughDialog(exports, path, {"ax (V)", "vcc (V)"}, ExportFormat::kCsvStandard,
                              false, false));
  auto back = io::readSession(path.toStdString());
  QVERIFY(back.ok());
  QCOMPARE(back->rows(), std::size_t{10800});
  const Session& original = *f.sessions.current()->session;
  QVERIFY(back->find("ax") != nullptr && back->find("vcc") != nullptr);
  QVERIFY(back->find("ax")->values == original.find("ax")->values);
  QVERIFY(back->find("vcc")->values == original.find("vcc")->values);
}

void ExportCsvTest::matFileReadsBackBitForBit() {
  ProcessedFixture f;
  QVERIFY(f.open(sampleFile("static-poses.txt")));
  CursorModel cursors;
  cursors.setRange(TimeRange{1.0, 2.0});
  ExportController exports(&f.sessions, &f.state, &cursors);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("poses.mat"));
  QVERIFY(exportThroughDialog(exports, path, {"roll_deg", "q_w", "ax (V)"}, ExportFormat::kMat,
                              true, true));
  QVERIFY(!QFile::exists(path + QStringLiteral(".part")));
  mat_t* mat = Mat_Open(path.toLocal8Bit().constData(), MAT_ACC_RDONLY);
  QVERIFY(mat != nullptr);
  const pipeline::ProcessingResult& r = *f.state.result();
  const auto [first, last] = rowsIn(r.time, TimeRange{1.0, 2.0});
  QCOMPARE(last - first, std::size_t{201});
  const auto expectColumn = [&](const char* name, const std::vector<double>& full) {
    matvar_t* v = Mat_VarRead(mat, name);
    QVERIFY2(v != nullptr, name);
    QCOMPARE(v->class_type, MAT_C_DOUBLE);
    QCOMPARE(v->dims[0], last - first);
    QCOMPARE(v->dims[1], std::size_t{1});
    QVERIFY(std::memcmp(v->data, full.data() + first, (last - first) * sizeof(double)) == 0);
    Mat_VarFree(v);
  };
  expectColumn("roll_deg", r.roll_deg);
  expectColumn("q_w", r.q_w);
  expectColumn("ax_V", f.sessions.current()->session->find("ax")->values);
  const std::vector<double> times = r.time.materialize();
  expectColumn("time_s", times);

  matvar_t* columns = Mat_VarRead(mat, "geste_columns");
  QVERIFY(columns != nullptr && columns->class_type == MAT_C_CELL);
  QCOMPARE(columns->dims[1], std::size_t{3});
  matvar_t* third = Mat_VarGetCell(columns, 2);
  QCOMPARE(QByteArray(static_cast<const char*>(third->data), static_cast<int>(third->dims[1])),
           QByteArray("ax (V)"));
  Mat_VarFree(columns);
  matvar_t* metadata = Mat_VarRead(mat, "geste_metadata");
  QVERIFY(metadata != nullptr);
  QCOMPARE(metadata->dims[1], std::size_t{2});
  matvar_t* key = Mat_VarGetCell(metadata, 0);
  QCOMPARE(QByteArray(static_cast<const char*>(key->data), static_cast<int>(key->dims[1])),
           QByteArray("software"));
  Mat_VarFree(metadata);
  Mat_Close(mat);
}

void ExportCsvTest::unwritableFolderFailsWithThePath() {
  ProcessedFixture f;
  QVERIFY(f.open(sampleFile("static-poses.txt")));
  ExportController exports(&f.sessions, &f.state);
  CsvExportRequest request;
  request.path = "/nonexistent-folder/out.csv";
  request.columns = {"roll_deg"};
  QSignalSpy failed(&exports, &ExportController::failed);
  exports.exportCsv(request, false);
  QVERIFY(failed.wait(kFixtureWaitMs));
  const Error e = failed.first().first().value<Error>();
  QVERIFY(QString::fromStdString(e.toString()).contains(QStringLiteral("/nonexistent-folder")));
  request.path = "/nonexistent-folder/out.mat";
  exports.exportMat(request, false);
  QVERIFY(failed.wait(kFixtureWaitMs));
  request.path = QTemporaryDir().path().toStdString() + "/no-curve.csv";
  request.columns = {"no_such_curve"};
  exports.exportCsv(request, false);
  QVERIFY(failed.wait(kFixtureWaitMs));
  QCOMPARE(failed.last().first().value<Error>().kind, ErrorKind::kUsage);
}

void ExportCsvTest::matVariableNamesAreValidIdentifiers() {
  QCOMPARE(matVariableName("ax (V)"), std::string("ax_V"));
  QCOMPARE(matVariableName("roll_deg"), std::string("roll_deg"));
  QCOMPARE(matVariableName("1st"), std::string("x1st"));
  QCOMPARE(matVariableName("Température (°C)"), std::string("Temp_rature_C"));
  QCOMPARE(matVariableName("(((")[0], 'x');
  QVERIFY(matVariableName(std::string(100, 'a')).size() == 63);
}

QTEST_MAIN(ExportCsvTest)
#include "export_csv_test.moc"
