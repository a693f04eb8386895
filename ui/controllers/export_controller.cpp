#include "ui/controllers/export_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>

#include "ui/controllers/session_controller.h"
#include "ui/controllers/worker_exception.h"
#include "ui/dialogs/export_dialog.h"
#include "ui/export/mat_export.h"
#include "ui/export/plot_image_export.h"
#include "ui/models/cursors.h"
#include "ui/models/processing_state.h"

namespace geste::app {

namespace {
constexpr double kProgressStep = 0.01;
}

struct ExportController::Job {
  std::atomic<bool> cancel{false};
};

ExportController::ExportController(SessionController* sessions, ProcessingState* processing,
                                   QObject* parent)
    : QObject(parent), sessions_(sessions), processing_(processing) {
  qRegisterMetaType<Error>();
  qRegisterMetaType<CsvExportRequest>();
  pool_.setMaxThreadCount(1);
}

void ExportController::setCursors(CursorModel* cursors) { cursors_ = cursors; }
void ExportController::setProcessing(ProcessingState* processing) { processing_ = processing; }

ExportController::~ExportController() {
  if (job_) job_->cancel = true;
  pool_.waitForDone();
}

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
  if (job_) job_->cancel = true;  // a newer export supersedes the one running
  if (with_metadata) {
    auto lines = metadataFor(request.range);
    request.metadata.insert(request.metadata.begin(), lines.begin(), lines.end());
  }
  auto job = std::make_shared<Job>();
  job_ = job;
  last_progress_ = 0.0;
  const QString path = QString::fromStdString(request.path);
  emit started(path);
  // The curves are built here, on the GUI thread, from the state as it is now; the worker
  // only reads them (shared_ptr views of an immutable result).
  (void)QtConcurrent::run(&pool_, [this, job, path, writer = std::move(writer),
                                   curves = currentCurves(), request = std::move(request)] {
    ExportController* self = this;
    double posted = 0.0;
    const ProgressCallback report = [self, job, &posted](double fraction) {
      if (fraction >= posted + kProgressStep || (fraction >= 1.0 && posted < 1.0)) {
        posted = fraction;
        QMetaObject::invokeMethod(
            self, [self, job, fraction] { self->relayProgress(job, fraction); },
            Qt::QueuedConnection);
      }
      return !job->cancel.load();
    };
    Status status;
    try {
      status = writer(curves, request, report);
    } catch (...) {
      status = Error::io(request.path, currentExceptionMessage("export", "export failed"));
    }
    QMetaObject::invokeMethod(
        self, [self, job, status, path] { self->finish(job, status, path); },
        Qt::QueuedConnection);
  });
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

Status ExportController::exportPlots(QWidget* plots, const QString& path) {
  Status status = writePlotsImage(shownCharts(plots), plotsTitle(), path);
  if (status) {
    emit finished(path);
  } else {
    emit failed(status.error());
  }
  return status;
}

void ExportController::showPlotsDialog(QWidget* parent, QWidget* plots) {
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
  QPointer<QWidget> target(plots);
  connect(dialog, &QFileDialog::fileSelected, this,
          [this, target](const QString& path) { (void)exportPlots(target, path); });
  dialog->open();
}

void ExportController::cancel() {
  if (!job_) return;
  job_->cancel = true;
  job_.reset();
  emit cancelled();
}

void ExportController::relayProgress(const std::shared_ptr<Job>& job, double fraction) {
  if (job != job_ || fraction <= last_progress_) return;
  last_progress_ = std::min(fraction, 1.0);
  emit progress(last_progress_);
}

void ExportController::finish(const std::shared_ptr<Job>& job, const Status& status,
                              const QString& path) {
  if (job != job_) return;
  job_.reset();
  if (status) {
    emit finished(path);
  } else if (status.error().kind == ErrorKind::kCancelled) {
    emit cancelled();
  } else {
    emit failed(status.error());
  }
}

}  // namespace geste::app
