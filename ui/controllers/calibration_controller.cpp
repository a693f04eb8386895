#include "ui/controllers/calibration_controller.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <nlohmann/json.hpp>

#include "ui/models/calibration_library.h"
#include "core/calibration/calibrate.h"
#include "core/calibration/report_json.h"
#include "core/calibration/source_checksum.h"
#include "core/model/calibration_json.h"

namespace geste::app {

namespace {
constexpr double kReadShare = 0.35;     // reading the calibration session
constexpr double kFitShare = 0.95;      // then the fits; the checksum takes the rest

const QString kSampleCalibrationName = QStringLiteral("calibration-tumble.truth-calibration.json");

// The session's start as ISO 8601 (the reader's start_datetime), else the file's time (UTC).
std::string sessionDate(const Session& session, const QString& path) {
  for (const auto& [key, value] : session.metadata) {
    if (key == "start_datetime" && !value.empty()) return value;
  }
  return QFileInfo(path).lastModified().toUTC().toString(Qt::ISODate).toStdString();
}

QString percent(double value) { return QLocale().toString(value, 'f', 2); }

}  // namespace

QString verdictWord(calib::Verdict verdict) {
  switch (verdict) {
    case calib::Verdict::kGood:
      return CalibrationController::tr("Good");
    case calib::Verdict::kUsable:
      return CalibrationController::tr("Usable");
    case calib::Verdict::kRefuse:
      return CalibrationController::tr("Refused");
  }
  return QString();
}

QString findingText(const calib::Finding& f) {
  using calib::FindingKind;
  const QLocale locale;
  const auto pct = [&locale](double v) { return locale.toString(v, 'f', v < 10.0 ? 1 : 0); };
  switch (f.kind) {
    case FindingKind::kFewSamples:
      return CalibrationController::tr("only %1 usable samples (%2 needed): record a longer, "
                                       "slower tumble")
          .arg(f.count)
          .arg(static_cast<qulonglong>(f.limit));
    case FindingKind::kCoverage:
      return CalibrationController::tr("%1 % of the directions seen (%2 % wanted)")
          .arg(pct(f.value), pct(f.limit));
    case FindingKind::kResidual:
      return CalibrationController::tr("the norm still varies by %1 % after calibration (%2 % "
                                       "allowed): the data do not fit the sensor model")
          .arg(percent(f.value), percent(f.limit));
    case FindingKind::kCondition:
      return CalibrationController::tr("the directions seen do not separate offset from scale "
                                       "(condition number %1): turn through every direction")
          .arg(locale.toString(f.value, 'f', f.value >= 100.0 ? 0 : 1));
    case FindingKind::kSingular:
      return CalibrationController::tr("the fit is not determined by the data");
    case FindingKind::kUnstableFieldNorm:
      return CalibrationController::tr("%1 % of the samples are off the earth's field (metal "
                                       "nearby?)")
          .arg(pct(f.value));
    case FindingKind::kRejected:
      if (f.motion > 0.0 || f.acceleration > 0.0) {
        return CalibrationController::tr("%1 % of the samples set aside (moving %2 %, jolts %3 "
                                         "%): hold the sensor gently, turn it slowly")
            .arg(pct(f.value), pct(f.motion), pct(f.acceleration));
      }
      return CalibrationController::tr("%1 % of the samples set aside as magnetically disturbed")
          .arg(pct(f.value));
    case FindingKind::kFieldChangedWhileStill:
      return CalibrationController::tr("the field changed by %1 % while the sensor was still "
                                       "(%2–%3 s; metal nearby?)")
          .arg(pct(f.value), locale.toString(f.from_s, 'f', 1), locale.toString(f.to_s, 'f', 1));
    case FindingKind::kDipAngle:
      return CalibrationController::tr("gravity and field are %1° apart where the site gives "
                                       "%2°: a wrong site, or metal nearby")
          .arg(locale.toString(f.value, 'f', 1), locale.toString(f.limit, 'f', 1));
  }
  return QString();
}

QString missingText(const calib::MissingRegion& region, SensorKind kind, FieldPolarity polarity) {
  // region.axes is "+x", "-y+z", ...: the reading never seen, component by component.
  struct Component {
    QChar axis;
    int sign;
  };
  std::vector<Component> parts;
  const QString axes = QString::fromStdString(region.axes);
  for (qsizetype i = 0; i + 1 < axes.size(); i += 2) {
    parts.push_back({axes[i + 1], axes[i] == QLatin1Char('-') ? -1 : 1});
  }
  if (parts.empty()) return QString::fromStdString(region.advice);
  QStringList words;
  if (kind == SensorKind::kAccelerometer) {
    // At rest the accelerometer reads "up": a reading never seen along +k means +k never
    // pointed up.
    for (const Component& c : parts) {
      words << (c.sign > 0 ? CalibrationController::tr("+%1 points up").arg(c.axis)
                           : CalibrationController::tr("+%1 points down").arg(c.axis));
    }
    QString text = CalibrationController::tr("turn the sensor so that %1")
                       .arg(words.join(CalibrationController::tr(" and ")));
    if (parts.size() == 2) text = CalibrationController::tr("%1, each 45° from the vertical").arg(text);
    if (parts.size() == 3) text = CalibrationController::tr("%1, each 55° from the vertical").arg(text);
    return text;
  }
  // A −B sensor reads the field's opposite: the direction to point along the field line is
  // the missing reading's opposite.
  for (const Component& c : parts) {
    const int sign = polarity == FieldPolarity::kMinusB ? -c.sign : c.sign;
    words << QStringLiteral("%1%2").arg(sign > 0 ? QLatin1Char('+') : QChar(0x2212)).arg(c.axis);
  }
  const QString direction =
      words.size() == 1 ? words.front()
                        : CalibrationController::tr("the direction halfway between %1")
                              .arg(words.join(CalibrationController::tr(" and ")));
  return CalibrationController::tr("turn the sensor so that %1 points along the magnetic field "
                                   "(towards magnetic north, dipping like the local field)")
      .arg(direction);
}

QString reportText(const calib::CalibrationReport& report, FieldPolarity polarity) {
  // Per sensor: its verdict, then why (each reason once, in its own sensor's block), then the
  // norm error explained, the coverage and where to turn.
  QStringList lines;
  for (const auto* sensor : {&report.accelerometer, &report.magnetometer}) {
    if (!*sensor) continue;
    const calib::SensorReport& s = **sensor;
    const QString name = s.kind == SensorKind::kAccelerometer
                             ? CalibrationController::tr("Accelerometer")
                             : CalibrationController::tr("Magnetometer");
    lines << CalibrationController::tr("%1 (%2): %3")
                 .arg(name, QString::fromStdString(std::string(calib::toString(s.method))),
                      verdictWord(s.verdict));
    QStringList seen;
    bool metal = false;
    bool coverage_said = false;
    for (const calib::Finding& f : s.findings) {
      const QString text = findingText(f);
      if (text.isEmpty() || seen.contains(text)) continue;
      seen << text;
      lines << CalibrationController::tr("  • %1").arg(text);
      metal = metal || f.kind == calib::FindingKind::kUnstableFieldNorm ||
              f.kind == calib::FindingKind::kFieldChangedWhileStill;
      coverage_said = coverage_said || f.kind == calib::FindingKind::kCoverage;
    }
    if (metal) lines << CalibrationController::tr("  → Calibrate away from metal.");
    // "Before" is the plain ellipsoid regression of every sample the fit starts from, "after"
    // this calibration on the samples it kept: what the sample selection and the fit gained.
    lines << CalibrationController::tr("  norm error (RMS): %1 % for a plain fit of every "
                                       "sample, %2 % for this calibration on the samples used")
                 .arg(percent(s.residuals.before_percent), percent(s.residuals.after_percent));
    if (coverage_said) {
      lines << CalibrationController::tr("  %1 of %2 samples used")
                   .arg(QLocale().toString(static_cast<qulonglong>(s.counts.used)),
                        QLocale().toString(static_cast<qulonglong>(s.counts.total)));
    } else {
      lines << CalibrationController::tr("  %1 % of the directions seen, %2 of %3 samples used")
                   .arg(QLocale().toString(100.0 * s.coverage.fraction, 'f', 0),
                        QLocale().toString(static_cast<qulonglong>(s.counts.used)),
                        QLocale().toString(static_cast<qulonglong>(s.counts.total)));
    }
    for (const calib::MissingRegion& missing : s.coverage.missing) {
      lines << CalibrationController::tr("  not seen: %1 — %2")
                   .arg(QString::fromStdString(missing.axes),
                        missingText(missing, s.kind, polarity));
    }
  }
  return lines.join(QLatin1Char('\n'));
}

CalibrationController::CalibrationController(ProcessingState* state, CalibrationLibrary* library,
                                             QObject* parent)
    : QObject(parent),
      state_(state),
      library_(library),
      reader_([](const std::string& path, const io::ReadOptions& options) {
        return io::readSession(path, options);
      }),
      calibrator_([](const Session& session, const calib::CalibrationOptions& options) {
        return calib::calibrateSession(session, options);
      }) {
  qRegisterMetaType<std::shared_ptr<const ComputedCalibration>>();
  connect(&job_, &BackgroundJob::progress, this, &CalibrationController::computeProgress);
  connect(&job_, &BackgroundJob::failed, this, &CalibrationController::computeFailed);
  connect(&job_, &BackgroundJob::cancelled, this, &CalibrationController::computeCancelled);
}

CalibrationController::~CalibrationController() = default;

Status CalibrationController::loadFile(const QString& path) {
  auto calibration = readCalibrationFile(QDir::toNativeSeparators(path).toStdString());
  if (!calibration) {
    emit loadFailed(calibration.error());
    return calibration.error();
  }
  setNote(QString());
  const bool in_library = library_ != nullptr && library_->rowOf(path) >= 0;
  CalibrationSource source;
  source.kind = in_library ? CalibrationSource::Kind::kLibrary : CalibrationSource::Kind::kFile;
  source.path = QFileInfo(path).absoluteFilePath();
  state_->setCalibration(std::move(*calibration), source);
  return {};
}

Status CalibrationController::useLibraryEntry(int row) {
  if (library_ == nullptr || row < 0 || row >= library_->rowCount()) {
    Error e = Error::usage("no calibration chosen in the library");
    emit loadFailed(e);
    return e;
  }
  return loadFile(library_->entries()[static_cast<std::size_t>(row)].path);
}

Result<calib::CalibrationOptions> CalibrationController::computeOptions(
    calib::Method method) const {
  calib::CalibrationOptions options;
  options.method = method;
  options.profile = state_->options().profile;
  if (!options.profile.ratiometric) options.nominal_field_S.reset();
  auto references = state_->resolvedReferences();
  if (!references) return references.error();
  options.gravity_mps2 = references->gravity_mps2;
  options.inclination_deg = references->inclination_deg;
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  return options;
}

void CalibrationController::compute(const QString& session_path, calib::Method method) {
  job_.abandon();
  auto options = computeOptions(method);
  if (!options) {
    emit computeFailed(options.error());
    return;
  }
  const earth::EarthReferenceOptions& earth = state_->options().earth;
  nlohmann::ordered_json refs;
  refs["gravity_mps2"] = options->gravity_mps2;
  refs["inclination_deg"] = options->inclination_deg;
  refs["field_norm"] = options->field_norm;
  refs["from_site"] = earth.site.has_value();
  emit computeStarted(session_path);
  // Worker thread: its own copies of the reader, the fit, the path and the options.
  job_.start<std::shared_ptr<const ComputedCalibration>>(
      [reader = reader_, calibrator = calibrator_, session_path, options = std::move(*options),
       references = refs.dump()](const ProgressCallback& report) mutable
      -> Result<std::shared_ptr<const ComputedCalibration>> {
        const std::string path = session_path.toStdString();
        io::ReadOptions read;
        read.progress = subProgress(report, 0.0, kReadShare);
        Result<Session> session = reader(path, read);
        if (!session) return session.error();
        options.progress = subProgress(report, kReadShare, kFitShare);
        Result<calib::CalibrationReport> fitted = calibrator(*session, options);
        if (!fitted) return fitted.error();
        calib::ReportContext context;
        context.source_file = path;
        // A session that was not read from a file (tests) has no checksum to record.
        if (QFileInfo::exists(session_path)) {
          auto digest = calib::fileSha256Hex(path, subProgress(report, kFitShare, 1.0));
          if (!digest) return digest.error();
          context.source_sha256 = *digest;
        }
        context.session_date = sessionDate(*session, session_path);
        context.created_utc = calib::utcNowIso8601();
        context.additional.emplace_back("references", references);
        calib::attachExtras(*fitted, context);
        auto computed = std::make_shared<ComputedCalibration>();
        computed->report = std::move(*fitted);
        computed->method = options.method;
        computed->session_path = session_path;
        return std::shared_ptr<const ComputedCalibration>(std::move(computed));
      },
      [this](std::shared_ptr<const ComputedCalibration> computed) { onComputed(std::move(computed)); },
      {"compute the calibration", "the calibration failed", {}});
}

void CalibrationController::cancelCompute() { job_.cancel(); }

void CalibrationController::onComputed(std::shared_ptr<const ComputedCalibration> computed) {
  computed_ = std::move(computed);
  emit computeFinished(computed_);
  if (computed_->report.verdict != calib::Verdict::kRefuse) useComputed();
}

void CalibrationController::useComputed() { useComputedFrom(computed_ ? computed_->saved_path : QString()); }

void CalibrationController::useComputedFrom(const QString& path) {
  if (!computed_) return;
  setNote(QString());
  CalibrationSource source;
  source.kind = CalibrationSource::Kind::kComputed;
  source.path = path;
  source.session_path = computed_->session_path;
  state_->setCalibration(computed_->report.calibration, source);
}

Result<QString> CalibrationController::saveComputedToLibrary() {
  if (!computed_) return Error::usage("no calibration has been computed");
  if (library_ == nullptr) return Error::usage("there is no calibration library");
  auto path = library_->add(
      computed_->report.calibration,
      CalibrationLibrary::suggestedFileName(computed_->report.calibration,
                                            QDateTime::currentDateTime()));
  if (!path) return path.error();
  auto updated = std::make_shared<ComputedCalibration>(*computed_);
  updated->saved_path = *path;
  computed_ = updated;
  useComputedFrom(*path);
  emit saved(*path);
  return path;
}

Result<QString> CalibrationController::saveComputedAs(const QString& path) {
  if (!computed_) return Error::usage("no calibration has been computed");
  if (Status s = writeCalibrationFile(path.toStdString(), computed_->report.calibration); !s) {
    return s.error();
  }
  auto updated = std::make_shared<ComputedCalibration>(*computed_);
  updated->saved_path = QFileInfo(path).absoluteFilePath();
  computed_ = updated;
  if (library_ != nullptr && QFileInfo(path).absolutePath() == QDir(library_->folder()).absolutePath()) {
    library_->refresh();
  }
  useComputedFrom(updated->saved_path);
  emit saved(updated->saved_path);
  return updated->saved_path;
}

QString CalibrationController::sampleCalibrationFor(const QString& session_path) {
  const QFileInfo session(session_path);
  const QDir dir = session.absoluteDir();
  const QString calibration = dir.filePath(kSampleCalibrationName);
  const QString truth = dir.filePath(session.completeBaseName() + QStringLiteral(".truth.json"));
  if (!QFileInfo::exists(calibration) || !QFileInfo::exists(truth)) return QString();
  return calibration;
}

void CalibrationController::sessionOpened(const std::shared_ptr<const LoadedSession>& session) {
  const QString path = QString::fromStdString(session->session->source_path);
  if (computed_ && computed_->session_path != path) {
    computed_.reset();
    emit computedDismissed();
  }
  const QString sample = sampleCalibrationFor(path);
  const CalibrationSource::Kind kind = state_->calibrationSource().kind;
  if (sample.isEmpty()) {
    if (kind == CalibrationSource::Kind::kSample) {
      state_->clearCalibration();
      setNote(tr("The sample calibration was removed: it is the simulated device's, not the "
                 "one of %1. Choose this session's calibration.")
                  .arg(QFileInfo(path).fileName()));
    }
    return;
  }
  if (kind != CalibrationSource::Kind::kNone && kind != CalibrationSource::Kind::kSample) return;
  auto calibration = readCalibrationFile(sample.toStdString());
  if (!calibration) {
    emit loadFailed(calibration.error());
    return;
  }
  CalibrationSource source;
  source.kind = CalibrationSource::Kind::kSample;
  source.path = sample;
  if (kind != CalibrationSource::Kind::kSample || state_->calibrationSource().path != sample) {
    state_->setCalibration(std::move(*calibration), source);
  }
  setNote(tr("%1 is a bundled sample session, so the sample device's true calibration is used. "
             "Load, compute or choose your own calibration to replace it.")
              .arg(QFileInfo(path).fileName()));
}

void CalibrationController::setNote(const QString& note) {
  if (note == note_) return;
  note_ = note;
  emit noteChanged(note_);
}

}  // namespace geste::app
