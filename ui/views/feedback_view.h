#pragma once
// The Feedback view: the rules that tell an athlete about the gesture while it happens.
// Pick a preset or load a rule set (geste-feedback-rules JSON), edit it as text — every edit
// is checked and the error says where, in the workbench's words — and run it over the
// opened session as the live stream would feed it: the decisions (tones, sonifications,
// flashes, markers) are listed and marked on the plots, and the latency counters say how
// long a sample waited for its decision (p50/p99) and a block for its processing. "Test
// tone" plays a rule's tone on the audio output, or says there is none.
//
// Its state is the FeedbackController's, so a view re-made after a language change shows the
// same text and decisions.

#include <QWidget>

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace geste::app {

class FeedbackController;
class ProgressStrip;

class FeedbackView : public QWidget {
  Q_OBJECT

 public:
  explicit FeedbackView(FeedbackController* controller, QWidget* parent = nullptr);

  QComboBox* presetBox() const { return preset_; }
  QPushButton* loadButton() const { return load_; }
  QPushButton* saveButton() const { return save_; }
  QPlainTextEdit* editor() const { return editor_; }
  QLabel* validationLabel() const { return validation_; }
  QPushButton* runButton() const { return run_; }
  ProgressStrip* progress() const { return progress_; }
  QLabel* errorLabel() const { return error_; }
  QTableWidget* decisions() const { return decisions_; }
  QLabel* latencyLabel() const { return latency_; }
  QComboBox* toneRuleBox() const { return tone_rule_; }
  QPushButton* testToneButton() const { return test_tone_; }
  QLabel* audioLabel() const { return audio_; }

  void refresh();

 signals:
  void message(const QString& text);

 private:
  void showRules();
  void showResult();
  void showAudio();
  void loadFile();
  void saveFile();

  FeedbackController* controller_;
  QComboBox* preset_;
  QPushButton* load_;
  QPushButton* save_;
  QPlainTextEdit* editor_;
  QLabel* validation_;
  QPushButton* run_;
  ProgressStrip* progress_;
  QLabel* error_;
  QTableWidget* decisions_;
  QLabel* latency_;
  QComboBox* tone_rule_;
  QPushButton* test_tone_;
  QLabel* audio_;
  bool showing_ = false;
};

// A duration for the latency counters: "42 µs", "1.3 ms", in the user's locale.
QString latencyText(double ns);

}  // namespace geste::app
