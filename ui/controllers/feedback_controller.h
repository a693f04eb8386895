#pragma once
// FeedbackController: the feedback rules of the workbench. It holds the rule set being
// edited (its JSON text, checked on every edit by feedback::ruleSetFromJson, so the view
// shows the error where it is), runs it "as live" over the opened session — the feedback
// engine fed block by block from a FeedbackFeed on a BackgroundJob, as it is fed by an
// acquisition — and keeps the decisions and the latency counters (sample arrival →
// decision, block arrival → end of its processing: the engine's own hooks). The tones,
// flashes and markers the rules decided are put on the plots as markers; the view lists
// every decision. "Test tone" plays a rule's tone through the ToneOutput.
//
// The rule text and the last run live here, not in the view, so a view re-made after a
// language change shows them again. A new session drops the old run (and its markers go
// with the session's).

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/error.h"
#include "core/feedback/rules.h"
#include "ui/controllers/background_job.h"
#include "ui/controllers/feedback_feed.h"
#include "ui/models/loaded_session.h"

namespace geste::app {

class ProcessingState;
class SessionController;
class ToneOutput;
class ToolsController;

class FeedbackController : public QObject {
  Q_OBJECT

 public:
  FeedbackController(SessionController* sessions, ProcessingState* processing,
                     ToolsController* tools, QObject* parent = nullptr);
  ~FeedbackController() override;

  // The presets that ship with Geste (feedback::builtinPresetNames).
  static QStringList presetNames();
  // Replaces the text with the preset's JSON. False for an unknown name.
  bool loadPreset(const QString& name);
  // The preset the text came from ("" once it was edited or loaded from a file).
  const QString& presetName() const { return preset_; }

  const QString& rulesText() const { return text_; }
  // Any edit: parsed at once; rules() or rulesError() tell the outcome.
  void setRulesText(const QString& text);
  const std::optional<feedback::RuleSet>& rules() const { return rules_; }
  const std::optional<Error>& rulesError() const { return rules_error_; }
  // A rule set file (geste-feedback-rules JSON). Reading replaces the text even when it does
  // not parse (the error then names the file), so it can be fixed here.
  Status loadRulesFile(const QString& path);
  Status saveRulesFile(const QString& path) const;

  // Samples per block handed to the engine (a live stream's block; 2 = 10 ms at 200 Hz).
  std::size_t blockSamples() const { return block_samples_; }
  void setBlockSamples(std::size_t samples) { block_samples_ = samples == 0 ? 1 : samples; }

  // Why no run can start ("" when one can): no session, no calibration, rules that do not
  // parse.
  QString blocker() const;
  // Runs the rules over the opened session (a SessionFeed unless setFeedFactory gave another
  // source). False (nothing started) when blocker() says why.
  bool run();
  void cancel();
  const BackgroundJob* job() const { return &job_; }

  // How a run gets its blocks: from the opened session by default. A live acquisition plugs
  // in here with a feed of its own stream.
  using FeedFactory = std::function<Result<std::unique_ptr<FeedbackFeed>>(
      std::shared_ptr<const Session> session, const std::optional<Calibration>& calibration,
      const SensorProfile& profile, const SessionFeedOptions& options)>;
  void setFeedFactory(FeedFactory factory) { feed_factory_ = std::move(factory); }

  // The last run (null before, after a new session or a failure), the rule set it ran.
  const std::shared_ptr<const FeedbackRunResult>& result() const { return result_; }
  const std::optional<feedback::RuleSet>& ranRules() const { return ran_rules_; }
  const std::optional<Error>& lastError() const { return last_error_; }
  // What a decision is called: the marker's label, else the rule's name.
  QString decisionLabel(const feedback::Decision& decision) const;
  // The markers the last run put on the plots (their ids in the ToolsController's model).
  const std::vector<int>& markerIds() const { return marker_ids_; }

  // The rules of the current text that have a tone, as (rule index, name).
  std::vector<std::pair<int, QString>> toneRules() const;
  // Plays rule `rule`'s first tone. The error (no audio device, no such rule) is also kept
  // in toneError() for the view.
  Status playTestTone(int rule);
  const std::optional<Error>& toneError() const { return tone_error_; }
  ToneOutput* toneOutput() const { return tone_; }

  // Puts cursor A on decision `index` of the last run and centres the plots on it.
  bool showDecision(int index);

 signals:
  void rulesChanged();   // the text, its parse
  void started();
  void finished();
  void failed(const geste::Error& error);
  void resultChanged();  // result() or lastError()
  void toneChanged();    // a tone was played or refused

 private:
  void sessionLoaded(std::shared_ptr<const LoadedSession> session);
  void setResult(std::shared_ptr<const FeedbackRunResult> result,
                 std::optional<feedback::RuleSet> rules);
  void removeMarkers();

  SessionController* sessions_;
  ProcessingState* processing_;
  ToolsController* tools_;
  ToneOutput* tone_;
  QString text_;
  QString preset_;
  std::optional<feedback::RuleSet> rules_;
  std::optional<Error> rules_error_;
  std::size_t block_samples_ = 2;
  FeedFactory feed_factory_;
  std::shared_ptr<const FeedbackRunResult> result_;
  std::shared_ptr<const LoadedSession> result_session_;
  std::optional<feedback::RuleSet> ran_rules_;
  std::optional<Error> last_error_;
  std::optional<Error> tone_error_;
  std::vector<int> marker_ids_;
  BackgroundJob job_;
};

}  // namespace geste::app
