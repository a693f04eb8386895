#include "ui/controllers/protocol_controller.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLocale>
#include <algorithm>
#include <cmath>

#include "core/io/session_reader.h"
#include "core/model/calibration_json.h"
#include "report/report.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"

namespace geste::app {

namespace {

constexpr double kRowMarginFraction = 0.15;  // of the row's span, each side
constexpr double kRowMinMarginS = 0.25;      // [s]: a 0.3 s cycle still shows its neighbours

// The column `key`'s index in the table, or -1.
int columnIndex(const protocols::ProtocolTable& table, const char* key) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c].key == key) return static_cast<int>(c);
  }
  return -1;
}

double cell(const protocols::ProtocolTable& table, int row, const char* key) {
  const int c = columnIndex(table, key);
  if (c < 0) return std::nan("");
  return table.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)];
}

// The first finite of the values, or NaN.
double firstFinite(std::initializer_list<double> values) {
  for (double v : values) {
    if (std::isfinite(v)) return v;
  }
  return std::nan("");
}

// Decimals a coach reads for a unit: milliseconds for times, millimetres, mm/s.
int decimalsFor(const std::string& unit) {
  if (unit == "W" || unit == "N" || unit == "%" || unit == "m/s³" || unit == "deg" ||
      unit == "°" || unit == "/min") {
    return 1;
  }
  if (unit == "m/s²") return 2;
  return 3;
}

}  // namespace

std::optional<TimeRange> protocolRowSpan(const protocols::ProtocolOutcome& outcome, int row) {
  const protocols::ProtocolTable& t = outcome.table;
  if (row < 0 || static_cast<std::size_t>(row) >= t.rows.size()) return std::nullopt;
  double begin = std::nan("");
  double end = std::nan("");
  switch (outcome.protocol) {
    case protocols::Protocol::kLifting: {
      // The rep is both its phases, whichever comes first (a squat starts going down).
      const double s = cell(t, row, "start_s"), e = cell(t, row, "end_s");
      const double es = cell(t, row, "eccentric_start_s"), ee = cell(t, row, "eccentric_end_s");
      begin = std::isfinite(es) ? std::min(s, es) : s;
      end = std::isfinite(ee) ? std::max(e, ee) : e;
      break;
    }
    case protocols::Protocol::kArchery:
      begin = firstFinite({cell(t, row, "raise_start_s"), cell(t, row, "draw_start_s")});
      end = firstFinite({cell(t, row, "follow_through_end_s"), cell(t, row, "release_s")});
      break;
    case protocols::Protocol::kHolds:
      begin = cell(t, row, "start_s");
      end = cell(t, row, "end_s");
      break;
    case protocols::Protocol::kCyclic:
      begin = cell(t, row, "start_s");
      end = begin + cell(t, row, "duration_s");
      break;
  }
  if (!std::isfinite(begin) || !std::isfinite(end) || !(end > begin)) return std::nullopt;
  return TimeRange{begin, end};
}

QString protocolCellText(const protocols::TableColumn& column, double value) {
  if (!std::isfinite(value)) return QStringLiteral("–");
  const QLocale locale;
  switch (column.kind) {
    case protocols::ColumnKind::kInteger:
      return locale.toString(static_cast<qlonglong>(std::llround(value)));
    case protocols::ColumnKind::kBoolean:
      return value != 0.0 ? QCoreApplication::translate("geste::app::ProtocolController", "yes")
                          : QCoreApplication::translate("geste::app::ProtocolController", "no");
    case protocols::ColumnKind::kNumber:
      break;
  }
  return locale.toString(value, 'f', decimalsFor(column.unit));
}

QString protocolHeaderText(const protocols::TableColumn& column) {
  const QString key = QString::fromStdString(column.key);
  if (column.unit.empty()) return key;
  return QStringLiteral("%1\n[%2]").arg(key, QString::fromStdString(column.unit));
}

ProtocolController::ProtocolController(SessionController* sessions, ProcessingState* processing,
                                       ToolsController* tools, QObject* parent)
    : QObject(parent),
      sessions_(sessions),
      processing_(processing),
      tools_(tools),
      job_(this),
      report_job_(this) {
  connect(sessions_, &SessionController::loaded, this, &ProtocolController::sessionLoaded);
  connect(&job_, &BackgroundJob::started, this, &ProtocolController::started);
  connect(&job_, &BackgroundJob::failed, this, [this](const Error& error) {
    // The old table was of other choices: showing it beside the error would mislead.
    outcome_.reset();
    outcome_session_.reset();
    last_error_ = error;
    emit failed(error);
    emit outcomeChanged();
  });
  // A report that could not be written leaves the table as it is.
  connect(&report_job_, &BackgroundJob::failed, this, &ProtocolController::failed);
}

ProtocolController::~ProtocolController() = default;

void ProtocolController::setOptions(const protocols::ProtocolRunOptions& options) {
  options_ = options;
  options_.bow = nullptr;
  options_.bow_file.clear();
  emit optionsChanged();
}

void ProtocolController::setProtocol(protocols::Protocol protocol) {
  if (options_.protocol == protocol) return;
  options_.protocol = protocol;
  emit optionsChanged();
}

void ProtocolController::setBowPath(const QString& path) {
  if (bow_path_ == path) return;
  bow_path_ = path;
  emit optionsChanged();
}

void ProtocolController::setBowCalibrationPath(const QString& path) {
  if (bow_calibration_path_ == path) return;
  bow_calibration_path_ = path;
  emit optionsChanged();
}

QString ProtocolController::blocker() const {
  if (!sessions_->current()) return tr("Open a session first.");
  const pipeline::ProcessingOptions& p = processing_->options();
  if (p.profile.ratiometric && !processing_->calibration()) {
    return tr("Choose a calibration: the medallion's channels are voltages.");
  }
  std::string why;
  if (!options_.lifting.isValid(&why) || !options_.archery.isValid(&why) ||
      !options_.holds.isValid(&why) || !options_.cyclic.isValid(&why)) {
    return QString::fromStdString(why);
  }
  return QString();
}

bool ProtocolController::run() {
  if (!blocker().isEmpty()) return false;
  std::shared_ptr<const LoadedSession> session = sessions_->current();
  const pipeline::ProcessingOptions& p = processing_->options();
  protocols::ProtocolSessionOptions session_options;
  session_options.apply = p.apply;
  auto earth = processing_->resolvedReferences();
  if (!earth) {
    last_error_ = earth.error();
    emit failed(earth.error());
    emit outcomeChanged();
    return false;
  }
  session_options.references = attitude::AttitudeReferences::fromSite(
      earth->gravity_mps2, earth->inclination_deg, p.profile.field_polarity);
  const std::optional<Calibration> calibration = processing_->calibration();
  const SensorProfile profile = p.profile;
  const protocols::ProtocolRunOptions options = options_;
  const std::string bow_path = bow_path_.toStdString();
  const std::string bow_calibration_path = bow_calibration_path_.toStdString();
  const std::string file = session->session->source_path;

  job_.start<std::shared_ptr<const protocols::ProtocolOutcome>>(
      [session, session_options, calibration, profile, options, bow_path, bow_calibration_path,
       file](const ProgressCallback& progress)
          -> Result<std::shared_ptr<const protocols::ProtocolOutcome>> {
        const auto named = [](Error e, const std::string& name) {
          if (e.file.empty() && e.kind != ErrorKind::kUsage) e.message = name + ": " + e.message;
          return e;
        };
        auto wrist =
            protocols::prepareSession(*session->session, calibration, profile, session_options);
        if (!wrist) return named(wrist.error(), file);
        if (!reportProgress(progress, 0.4)) return Error::cancelled();
        protocols::ProtocolRunOptions run_options = options;
        std::optional<protocols::ProtocolSession> bow;
        if (!bow_path.empty() && options.protocol == protocols::Protocol::kArchery) {
          std::optional<Calibration> bow_calibration = calibration;
          if (!bow_calibration_path.empty()) {
            auto c = readCalibrationFile(bow_calibration_path);
            if (!c) return c.error();
            bow_calibration = std::move(*c);
          }
          auto bow_session = io::readSession(bow_path);
          if (!bow_session) return bow_session.error();
          auto b =
              protocols::prepareSession(*bow_session, bow_calibration, profile, session_options);
          if (!b) return named(b.error(), bow_path);
          bow = std::move(*b);
          run_options.bow = &*bow;
          run_options.bow_file = bow_path;
        }
        if (!reportProgress(progress, 0.6)) return Error::cancelled();
        auto outcome = protocols::runProtocol(*wrist, run_options);
        if (!outcome) {
          Error e = outcome.error();
          if (e.kind == ErrorKind::kProcessing) e.message = file + ": " + e.message;
          return e;
        }
        return std::shared_ptr<const protocols::ProtocolOutcome>(
            std::make_shared<protocols::ProtocolOutcome>(std::move(*outcome)));
      },
      [this, session](std::shared_ptr<const protocols::ProtocolOutcome> outcome) {
        outcome_ = std::move(outcome);
        outcome_session_ = session;
        last_error_.reset();
        emit finished();
        emit outcomeChanged();
      },
      {"run this protocol", "the protocol failed", ""});
  return true;
}

void ProtocolController::cancel() { job_.cancel(); }

void ProtocolController::sessionLoaded(std::shared_ptr<const LoadedSession> session) {
  if (session == outcome_session_) return;
  job_.abandon();
  outcome_.reset();
  outcome_session_.reset();
  last_error_.reset();
  emit outcomeChanged();
}

bool ProtocolController::showRow(int row) {
  if (!outcome_) return false;
  const std::optional<TimeRange> span = protocolRowSpan(*outcome_, row);
  if (!span) return false;
  const double margin = std::max(kRowMinMarginS, kRowMarginFraction * span->spanS());
  tools_->timeWindow()->setVisible({span->begin_s - margin, span->end_s + margin});
  tools_->placeCursorA(span->begin_s);
  tools_->placeCursorB(span->end_s);
  return true;
}

Status ProtocolController::exportCsv(const QString& path) const {
  if (!outcome_) return Error::usage("there is no table to export: run a protocol first");
  return protocols::writeTableCsv(path.toStdString(), outcome_->table);
}

bool ProtocolController::writeReport(const QString& path, const QString& athlete,
                                     const QString& language_code) {
  if (!outcome_ || !outcome_session_) return false;
  auto language = report::parseLanguage(language_code.toStdString());
  if (!language) {
    emit failed(language.error());
    return false;
  }
  std::shared_ptr<const protocols::ProtocolOutcome> outcome = outcome_;
  std::shared_ptr<const LoadedSession> session = outcome_session_;
  const std::optional<Calibration> calibration = processing_->calibration();
  report::ReportFacts facts = report::factsFrom(
      *session->session, calibration, QFileInfo(QString::fromStdString(
                                          session->session->source_path)).fileName().toStdString(),
      QFileInfo(processing_->calibrationSource().path).fileName().toStdString(),
      processing_->options().profile.name);
  facts.athlete = athlete.toStdString();
  report::ReportOptions report_options;
  report_options.language = *language;
  const std::string target = path.toStdString();
  report_job_.start<QString>(
      [outcome, facts, report_options, target](const ProgressCallback&) -> Result<QString> {
        if (Status s = report::writeReport(target, *outcome, facts, report_options); !s) {
          return s.error();
        }
        return QString::fromStdString(target);
      },
      [this](QString written) { emit reportWritten(written); },
      {"write this report", "the report could not be written", target});
  return true;
}

}  // namespace geste::app
