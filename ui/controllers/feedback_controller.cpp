#include "ui/controllers/feedback_controller.h"

#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <set>
#include <utility>

#include "core/feedback/rules_json.h"
#include "core/io/atomic_file.h"
#include "ui/controllers/session_controller.h"
#include "ui/controllers/tone_output.h"
#include "ui/controllers/tools_controller.h"
#include "ui/models/markers.h"
#include "ui/models/processing_state.h"
#include "ui/models/time_window.h"

namespace geste::app {

namespace {

const char* const kDefaultPreset = "archery-smooth-draw";

Result<std::unique_ptr<FeedbackFeed>> sessionFeed(std::shared_ptr<const Session> session,
                                                  const std::optional<Calibration>& calibration,
                                                  const SensorProfile& profile,
                                                  const SessionFeedOptions& options) {
  auto feed = SessionFeed::create(std::move(session), calibration, profile, options);
  if (!feed) return feed.error();
  return std::unique_ptr<FeedbackFeed>(std::move(*feed));
}

}  // namespace

FeedbackController::FeedbackController(SessionController* sessions, ProcessingState* processing,
                                       ToolsController* tools, QObject* parent)
    : QObject(parent),
      sessions_(sessions),
      processing_(processing),
      tools_(tools),
      tone_(new ToneOutput(this)),
      feed_factory_(sessionFeed),
      job_(this) {
  connect(sessions_, &SessionController::loaded, this, &FeedbackController::sessionLoaded);
  connect(&job_, &BackgroundJob::started, this, &FeedbackController::started);
  connect(&job_, &BackgroundJob::failed, this, [this](const Error& error) {
    setResult(nullptr, std::nullopt);
    last_error_ = error;
    emit failed(error);
    emit resultChanged();
  });
  loadPreset(QString::fromLatin1(kDefaultPreset));
}

FeedbackController::~FeedbackController() = default;

QStringList FeedbackController::presetNames() {
  QStringList names;
  for (const std::string& n : feedback::builtinPresetNames()) names << QString::fromStdString(n);
  return names;
}

bool FeedbackController::loadPreset(const QString& name) {
  auto preset = feedback::builtinPreset(name.toStdString());
  if (!preset) return false;
  setRulesText(QString::fromStdString(feedback::ruleSetToJson(*preset)));
  preset_ = name;
  emit rulesChanged();
  return true;
}

void FeedbackController::setRulesText(const QString& text) {
  text_ = text;
  preset_.clear();
  auto parsed = feedback::ruleSetFromJson(text.toStdString(), "rules");
  if (parsed) {
    rules_ = std::move(*parsed);
    rules_error_.reset();
  } else {
    rules_.reset();
    rules_error_ = parsed.error();
  }
  emit rulesChanged();
}

Status FeedbackController::loadRulesFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error::io(path.toStdString(), "cannot be read: " + file.errorString().toStdString());
  }
  const QString text = QString::fromUtf8(file.readAll());
  setRulesText(text);
  // The error names the file rather than the editor.
  if (rules_error_) {
    auto parsed = feedback::ruleSetFromJson(text.toStdString(), path.toStdString());
    if (!parsed) rules_error_ = parsed.error();
    emit rulesChanged();
  }
  return {};
}

Status FeedbackController::saveRulesFile(const QString& path) const {
  if (rules_error_) return *rules_error_;
  // The text as written (its layout and order), not a re-serialisation: it parses.
  auto file = io::AtomicFile::create(path.toStdString());
  if (!file) return file.error();
  if (Status s = (*file)->write(text_.toStdString()); !s) return s;
  return (*file)->commit();
}

QString FeedbackController::blocker() const {
  if (!sessions_->current()) return tr("Open a session first.");
  if (processing_->options().profile.ratiometric && !processing_->calibration()) {
    return tr("Choose a calibration: the medallion's channels are voltages.");
  }
  if (!rules_) return tr("Fix the rules first.");
  return QString();
}

bool FeedbackController::run() {
  if (!blocker().isEmpty()) return false;
  std::shared_ptr<const LoadedSession> session = sessions_->current();
  const pipeline::ProcessingOptions& p = processing_->options();
  SessionFeedOptions feed_options;
  feed_options.block_samples = block_samples_;
  feed_options.apply = p.apply;
  auto earth = processing_->resolvedReferences();
  if (!earth) {
    setResult(nullptr, std::nullopt);
    last_error_ = earth.error();
    emit failed(earth.error());
    emit resultChanged();
    return false;
  }
  feed_options.references = attitude::AttitudeReferences::fromSite(
      earth->gravity_mps2, earth->inclination_deg, p.profile.field_polarity);
  const std::optional<Calibration> calibration = processing_->calibration();
  const SensorProfile profile = p.profile;
  const feedback::RuleSet rules = *rules_;
  const FeedFactory factory = feed_factory_;
  job_.start<std::shared_ptr<const FeedbackRunResult>>(
      [session, calibration, profile, feed_options, rules,
       factory](const ProgressCallback& progress)
          -> Result<std::shared_ptr<const FeedbackRunResult>> {
        auto feed = factory(session->session, calibration, profile, feed_options);
        if (!feed) return feed.error();
        auto result = runFeedback(**feed, rules, progress);
        if (!result) return result.error();
        return std::shared_ptr<const FeedbackRunResult>(
            std::make_shared<FeedbackRunResult>(std::move(*result)));
      },
      [this, session, rules](std::shared_ptr<const FeedbackRunResult> result) {
        result_session_ = session;
        setResult(std::move(result), rules);
        last_error_.reset();
        emit finished();
        emit resultChanged();
      },
      {"run these rules", "the feedback run failed", ""});
  return true;
}

void FeedbackController::cancel() { job_.cancel(); }

QString FeedbackController::decisionLabel(const feedback::Decision& d) const {
  if (!ran_rules_ || d.rule >= ran_rules_->rules.size()) return QString();
  const feedback::Rule& rule = ran_rules_->rules[d.rule];
  const feedback::Action& action = rule.actions[d.action];
  if (action.kind == feedback::ActionKind::kMarker && !action.marker.label.empty()) {
    return QString::fromStdString(action.marker.label);
  }
  return QString::fromStdString(rule.name);
}

void FeedbackController::removeMarkers() {
  for (int id : marker_ids_) tools_->markers()->remove(id);
  marker_ids_.clear();
}

void FeedbackController::setResult(std::shared_ptr<const FeedbackRunResult> result,
                                   std::optional<feedback::RuleSet> rules) {
  removeMarkers();
  result_ = std::move(result);
  ran_rules_ = std::move(rules);
  if (!result_) return;
  // One marker per rule firing: its tone, flash and marker actions share the sample, and a
  // sonification's pitch updates are not events.
  std::set<std::pair<std::uint64_t, std::size_t>> placed;
  for (const feedback::Decision& d : result_->decisions) {
    if (d.kind == feedback::ActionKind::kSonify) continue;
    if (!placed.insert({d.sample, d.rule}).second) continue;
    QString name;
    for (const feedback::Decision& e : result_->decisions) {
      if (e.sample == d.sample && e.rule == d.rule && e.kind == feedback::ActionKind::kMarker) {
        name = decisionLabel(e);
      }
    }
    if (name.isEmpty()) name = decisionLabel(d);
    marker_ids_.push_back(tools_->markers()->add(d.time_s, name));
  }
}

void FeedbackController::sessionLoaded(std::shared_ptr<const LoadedSession> session) {
  if (session == result_session_) return;
  job_.abandon();
  marker_ids_.clear();  // the new session's markers are its own (the tools cleared them)
  result_.reset();
  ran_rules_.reset();
  result_session_.reset();
  last_error_.reset();
  emit resultChanged();
}

std::vector<std::pair<int, QString>> FeedbackController::toneRules() const {
  std::vector<std::pair<int, QString>> out;
  if (!rules_) return out;
  for (std::size_t r = 0; r < rules_->rules.size(); ++r) {
    const feedback::Rule& rule = rules_->rules[r];
    if (std::any_of(rule.actions.begin(), rule.actions.end(), [](const feedback::Action& a) {
          return a.kind == feedback::ActionKind::kTone;
        })) {
      out.emplace_back(static_cast<int>(r), QString::fromStdString(rule.name));
    }
  }
  return out;
}

Status FeedbackController::playTestTone(int rule) {
  Status s = [&]() -> Status {
    if (!rules_ || rule < 0 || static_cast<std::size_t>(rule) >= rules_->rules.size()) {
      return Error::usage("choose a rule that has a tone");
    }
    for (const feedback::Action& a : rules_->rules[static_cast<std::size_t>(rule)].actions) {
      if (a.kind == feedback::ActionKind::kTone) return tone_->play(a.tone);
    }
    return Error::usage("the rule " + rules_->rules[static_cast<std::size_t>(rule)].name +
                        " has no tone");
  }();
  if (s) {
    tone_error_.reset();
  } else {
    tone_error_ = s.error();
  }
  emit toneChanged();
  return s;
}

bool FeedbackController::showDecision(int index) {
  if (!result_ || index < 0 || static_cast<std::size_t>(index) >= result_->decisions.size()) {
    return false;
  }
  const double t = result_->decisions[static_cast<std::size_t>(index)].time_s;
  TimeWindow* window = tools_->timeWindow();
  const double half = 0.5 * window->visible().spanS();
  window->setVisible({t - half, t + half});
  tools_->placeCursorA(t);
  return true;
}

}  // namespace geste::app
