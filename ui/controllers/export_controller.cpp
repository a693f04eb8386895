#include "ui/controllers/export_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>

#include "ui/controllers/session_controller.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/export/mat_export.h"
#include "ui/export/plot_image_export.h"
#include "ui/models/cursors.h"
#include "ui/models/processing_state.h"

namespace geste::app {

namespace {
constexpr double kProgressStep = 0.01;
}

ExportController::ExportController(SessionController* sessions, ProcessingState* processing,
                                   CursorModel* cursors, QObject* parent)
    : QObject(parent),
      sessions_(sessions),
      processing_(processing),
      cursors_(cursors),
      job_(nullptr, kProgressStep, 1) {
  qRegisterMetaType<CsvExportRequest>();
  connect(&job_, &BackgroundJob::progress, this, &ExportController::progress);
  connect(&job_, &BackgroundJob::failed, this, &ExportController::failed);
  connect(&job_, &BackgroundJob::cancelled, this, &ExportController::cancelled);
}

ExportController::~ExportController() = default;

ExportCurves ExportController::currentCurves() const {
  const std::shared_ptr<const LoadedSession> loaded = sessions_ ? sessions_->current() : nullptr;
  if (!loaded) return {};
  if (processing_ && processing_->run() && processing_->run()->session == loaded) {
    return ExportCurves::build(loaded->session, processing_->run()->result);
  }
  return ExportCurves::build(loaded->session, nullptr);
}

std::optional<TimeRange> ExportController::selectedRange() const {
  return cursors_ ? cursors_->range() : std::nullopt;
}

std::vector<std::pair<std::string, std::string>> ExportController::metadataFor(
    const std::optional<TimeRange>& range) const {
  const std::shared_ptr<const LoadedSession> loaded = sessions_ ? sessions_->current() : nullptr;
  if (!loaded || !processing_ || !processing_->run() || processing_->run()->session != loaded) {
    return {};
  }
  return exportMetadata(*processing_->run(), range);
}

ExportDialog* ExportController::showCsvDialog(QWidget* parent) {
  const ExportCurves curves = currentCurves();
  if (curves.empty()) return nullptr;
  auto* dialog = new ExportDialog(curves, selectedRange(), curves.result() != nullptr, parent);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &ExportDialog::exportRequested, this,
          [this](const CsvExportRequest& request, bool with_metadata, ExportFormat format) {
            format == ExportFormat::kMat ? exportMat(request, with_metadata)
                                         : exportCsv(request, with_metadata);
          });
  dialog->open();
  return dialog;
}

void ExportController::exportCsv(CsvExportRequest request, bool with_metadata) {
  start(std::move(request), with_metadata,
        [](const ExportCurves& c, const CsvExportRequest& r, const ProgressCallback& p) {
          return writeCurvesCsv(c, r, p);
        });
}

void ExportController::exportMat(CsvExportRequest request, bool with_metadata) {
  start(std::move(request), with_metadata,
        [](const ExportCurves& c, const CsvExportRequest& r, const ProgressCallback& p) {
          return writeCurvesMat(c, r, p);
        });
}

void ExportController::start(CsvExportRequest request, bool with_metadata, Writer writer) {
  if (with_metadata) {
    auto lines = metadataFor(request.range);
    request.metadata.insert(request.metadata.begin(), lines.begin(), lines.end());
  }
  const QString path = QString::fromStdString(request.path);
  const std::string file = request.path;
  emit started(path);
  // The curves are built here, on the GUI thread, from the state as it is now; the worker
  // only reads them (shared_ptr views of an immutable result). A newer export supersedes the
  // one running.
  job_.start<QString>(
      [path, writer = std::move(writer), curves = currentCurves(),
       request = std::move(request)](const ProgressCallback& report) -> Result<QString> {
        if (Status written = writer(curves, request, report); !written) return written.error();
        return path;
      },
      [this](QString written) { emit finished(written); },
      {"export", "export failed", file});
}

QString ExportController::plotsTitle() const {
  const auto loaded = sessions_ ? sessions_->current() : nullptr;
  if (!loaded) return tr("Geste workbench");
  const QString name =
      QFileInfo(QString::fromStdString(loaded->session->source_path)).fileName();
  if (!processing_ || !processing_->run() || processing_->run()->session != loaded) {
    return tr("%1 — raw channels").arg(name);
  }
  const pipeline::ProcessingOptions& o = processing_->run()->options;
  const QString method = o.method == attitude::StaticMethod::kTriad ? tr("TRIAD") : tr("Wahba");
  QString run = o.mode == pipeline::Mode::kStatic
                    ? tr("static mode, %1").arg(method)
                    : tr("dynamic mode, free axis %1")
                          .arg(QString::fromLatin1(attitude::freeAxisName(o.dynamic.axis).data()));
  if (o.filter.lowpass_hz > 0.0) {
    run = tr("%1, low-pass %2 Hz").arg(run, QLocale().toString(o.filter.lowpass_hz, 'g', 4));
  }
  return tr("%1 — %2").arg(name, run);
}

Status ExportController::exportPlots(const std::vector<QWidget*>& charts, const QString& path) {
  Status status = writePlotsImage(charts, plotsTitle(), path);
  if (status) {
    emit finished(path);
  } else {
    emit failed(status.error());
  }
  return status;
}

void ExportController::showPlotsDialog(QWidget* parent, ChartsShown charts) {
  auto* dialog = new QFileDialog(parent, tr("Export the plots"));
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setNameFilters({tr("PNG image (*.png)"), tr("SVG drawing (*.svg)"),
                          tr("PDF document (*.pdf)")});
  dialog->setDefaultSuffix(QStringLiteral("png"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowModality(Qt::WindowModal);
  connect(dialog, &QFileDialog::filterSelected, dialog, [dialog](const QString& filter) {
    dialog->setDefaultSuffix(filter.contains(QLatin1String("*.svg"))   ? QStringLiteral("svg")
                             : filter.contains(QLatin1String("*.pdf")) ? QStringLiteral("pdf")
                                                                       : QStringLiteral("png"));
  });
  connect(dialog, &QFileDialog::fileSelected, this,
          [this, charts = std::move(charts)](const QString& path) { (void)exportPlots(charts(), path); });
  dialog->open();
}

void ExportController::cancel() { job_.cancel(); }

}  // namespace geste::app
