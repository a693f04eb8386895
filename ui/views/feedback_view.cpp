#include "ui/views/feedback_view.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ui/controllers/feedback_controller.h"
#include "ui/controllers/tone_output.h"
#include "ui/models/option_words.h"
#include "ui/views/progress_strip.h"
#include "ui/views/wheel_guard.h"

namespace geste::app {

namespace {

QLabel* wrappedLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

QString actionWord(const feedback::Decision& d) {
  switch (d.kind) {
    case feedback::ActionKind::kTone:
      return FeedbackView::tr("tone");
    case feedback::ActionKind::kSonify:
      return d.stop ? FeedbackView::tr("sonify stop") : FeedbackView::tr("sonify");
    case feedback::ActionKind::kFlash:
      return FeedbackView::tr("flash");
    case feedback::ActionKind::kMarker:
      return FeedbackView::tr("marker");
  }
  return QString();
}

}  // namespace

QString latencyText(double ns) {
  const QLocale locale;
  if (ns < 1e3) return FeedbackView::tr("%1 ns").arg(locale.toString(ns, 'f', 0));
  if (ns < 1e6) return FeedbackView::tr("%1 µs").arg(locale.toString(ns / 1e3, 'f', 1));
  return FeedbackView::tr("%1 ms").arg(locale.toString(ns / 1e6, 'f', 2));
}

FeedbackView::FeedbackView(FeedbackController* controller, QWidget* parent)
    : QWidget(parent),
      controller_(controller),
      preset_(new QComboBox(this)),
      load_(new QPushButton(tr("&Load…"), this)),
      save_(new QPushButton(tr("&Save…"), this)),
      editor_(new QPlainTextEdit(this)),
      validation_(wrappedLabel(this)),
      run_(new QPushButton(tr("Run over the &session"), this)),
      progress_(new ProgressStrip({tr("Stop this run; the decisions shown stay"), 0, 120}, this)),
      error_(wrappedLabel(this)),
      decisions_(new QTableWidget(this)),
      latency_(wrappedLabel(this)),
      tone_rule_(new QComboBox(this)),
      test_tone_(new QPushButton(tr("&Test tone"), this)),
      audio_(wrappedLabel(this)) {
  preset_->setObjectName(QStringLiteral("feedbackPreset"));
  preset_->addItem(tr("(edited)"), QString());
  for (const QString& name : FeedbackController::presetNames()) preset_->addItem(name, name);
  preset_->setToolTip(tr("The rule sets that ship with Geste"));
  load_->setToolTip(tr("Read a rule set file (JSON)"));
  save_->setToolTip(tr("Write these rules to a file, as a preset or for the project"));
  editor_->setObjectName(QStringLiteral("feedbackRules"));
  editor_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  editor_->setLineWrapMode(QPlainTextEdit::NoWrap);
  editor_->setMinimumHeight(160);
  validation_->setObjectName(QStringLiteral("feedbackValidation"));
  run_->setObjectName(QStringLiteral("runFeedback"));
  run_->setToolTip(tr("Feed the opened session to the rules block by block, as a live "
                      "stream would, and list what they decide"));
  progress_->setText(tr("Running the rules…"));
  progress_->follow(controller_->job());
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->hide();
  decisions_->setObjectName(QStringLiteral("feedbackDecisions"));
  decisions_->setColumnCount(5);
  decisions_->setHorizontalHeaderLabels(
      {tr("time\n[s]"), tr("action"), tr("rule / label"), tr("value"), tr("pitch\n[Hz]")});
  decisions_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  decisions_->setSelectionBehavior(QAbstractItemView::SelectRows);
  decisions_->setSelectionMode(QAbstractItemView::SingleSelection);
  decisions_->verticalHeader()->hide();
  decisions_->horizontalHeader()->setStretchLastSection(true);
  decisions_->setToolTip(tr("Click a decision: cursor A goes to its sample"));
  decisions_->setMinimumHeight(120);
  latency_->setObjectName(QStringLiteral("feedbackLatency"));
  tone_rule_->setToolTip(tr("The rule whose tone Test tone plays"));
  test_tone_->setObjectName(QStringLiteral("testTone"));
  audio_->setObjectName(QStringLiteral("feedbackAudio"));

  auto* preset_row = new QHBoxLayout;
  preset_row->addWidget(preset_, 1);
  preset_row->addWidget(load_);
  preset_row->addWidget(save_);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_);
  run_row->addWidget(progress_, 1);
  auto* tone_row = new QHBoxLayout;
  tone_row->addWidget(tone_rule_, 1);
  tone_row->addWidget(test_tone_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(preset_row);
  layout->addWidget(editor_, 1);
  layout->addWidget(validation_);
  layout->addLayout(run_row);
  layout->addWidget(error_);
  layout->addWidget(decisions_, 1);
  layout->addWidget(latency_);
  layout->addLayout(tone_row);
  layout->addWidget(audio_);
  (new WheelGuard(this))->guardChildrenOf(this);

  connect(preset_, &QComboBox::currentIndexChanged, this, [this] {
    if (showing_) return;
    const QString name = preset_->currentData().toString();
    if (!name.isEmpty()) controller_->loadPreset(name);
  });
  connect(editor_, &QPlainTextEdit::textChanged, this, [this] {
    if (!showing_) controller_->setRulesText(editor_->toPlainText());
  });
  connect(load_, &QPushButton::clicked, this, &FeedbackView::loadFile);
  connect(save_, &QPushButton::clicked, this, &FeedbackView::saveFile);
  connect(run_, &QPushButton::clicked, controller_, [this] {
    if (!controller_->run()) {
      error_->setText(controller_->blocker());
      error_->show();
    }
  });
  connect(progress_, &ProgressStrip::cancelRequested, controller_, &FeedbackController::cancel);
  connect(decisions_, &QTableWidget::itemSelectionChanged, this, [this] {
    const QList<QTableWidgetItem*> selected = decisions_->selectedItems();
    if (!selected.isEmpty()) controller_->showDecision(selected.front()->row());
  });
  connect(test_tone_, &QPushButton::clicked, controller_,
          [this] { controller_->playTestTone(tone_rule_->currentData().toInt()); });
  connect(controller_, &FeedbackController::rulesChanged, this, &FeedbackView::showRules);
  connect(controller_, &FeedbackController::resultChanged, this, &FeedbackView::showResult);
  connect(controller_, &FeedbackController::toneChanged, this, &FeedbackView::showAudio);
  refresh();
}

void FeedbackView::refresh() {
  showRules();
  showResult();
  showAudio();
}

void FeedbackView::showRules() {
  showing_ = true;
  const int index = preset_->findData(controller_->presetName());
  preset_->setCurrentIndex(index < 0 ? 0 : index);
  if (editor_->toPlainText() != controller_->rulesText()) {
    editor_->setPlainText(controller_->rulesText());
  }
  if (const auto& error = controller_->rulesError()) {
    validation_->setStyleSheet(QStringLiteral("color: #b00020;"));
    validation_->setText(WorkbenchWords::render(*error));
  } else if (const auto& rules = controller_->rules()) {
    validation_->setStyleSheet(QStringLiteral("color: #1b7a2f;"));
    validation_->setText(tr("%n rule(s), valid", "", static_cast<int>(rules->rules.size())) +
                         (rules->description.empty()
                              ? QString()
                              : QStringLiteral(": ") + QString::fromStdString(rules->description)));
  }
  save_->setEnabled(!controller_->rulesError());
  const int chosen = tone_rule_->currentData().toInt();
  tone_rule_->clear();
  for (const auto& [rule, name] : controller_->toneRules()) tone_rule_->addItem(name, rule);
  const int again = tone_rule_->findData(chosen);
  if (again >= 0) tone_rule_->setCurrentIndex(again);
  test_tone_->setEnabled(tone_rule_->count() > 0);
  test_tone_->setToolTip(tone_rule_->count() > 0 ? tr("Play the chosen rule's tone")
                                                 : tr("No rule of this set has a tone"));
  showing_ = false;
}

void FeedbackView::showResult() {
  const QSignalBlocker block(decisions_);
  decisions_->setRowCount(0);
  if (const auto& error = controller_->lastError()) {
    error_->setText(WorkbenchWords::render(*error));
    error_->show();
  } else {
    error_->clear();
    error_->hide();
  }
  const auto& result = controller_->result();
  if (!result) {
    latency_->setText(tr("Run the rules to see their decisions and how long each took."));
    return;
  }
  const QLocale locale;
  decisions_->setRowCount(static_cast<int>(result->decisions.size()));
  for (std::size_t i = 0; i < result->decisions.size(); ++i) {
    const feedback::Decision& d = result->decisions[i];
    const int row = static_cast<int>(i);
    const auto put = [&](int column, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      if (column != 1 && column != 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      decisions_->setItem(row, column, item);
    };
    put(0, locale.toString(d.time_s, 'f', 3));
    put(1, actionWord(d));
    put(2, controller_->decisionLabel(d));
    put(3, std::isfinite(d.value) ? locale.toString(d.value, 'g', 4) : QStringLiteral("–"));
    put(4, d.kind == feedback::ActionKind::kSonify && !d.stop ? locale.toString(d.pitch_hz, 'f', 0)
                                                              : QString());
  }
  decisions_->resizeColumnsToContents();
  const feedback::LatencyHistogram& dl = result->decision_latency;
  const feedback::LatencyHistogram& bl = result->block_latency;
  QString text = tr("%n decision(s) over %1 samples in %2 blocks.", "",
                    static_cast<int>(result->decisions.size()))
                     .arg(locale.toString(static_cast<qulonglong>(result->samples)))
                     .arg(locale.toString(static_cast<qulonglong>(result->blocks)));
  if (dl.count() > 0) {
    text += QLatin1Char('\n') + tr("Sample arrival → decision: p50 %1, p99 %2 (max %3)")
                                    .arg(latencyText(dl.quantileNs(0.5)),
                                         latencyText(dl.quantileNs(0.99)),
                                         latencyText(dl.maxNs()));
  }
  if (bl.count() > 0) {
    text += QLatin1Char('\n') + tr("Block arrival → processed: p50 %1, p99 %2")
                                    .arg(latencyText(bl.quantileNs(0.5)),
                                         latencyText(bl.quantileNs(0.99)));
  }
  for (const std::string& w : result->warnings) {
    text += QStringLiteral("\n⚠ ") + WorkbenchWords::render(w);
  }
  latency_->setText(text);
}

void FeedbackView::showAudio() {
  QString text = controller_->toneOutput()->statusText();
  if (const auto& error = controller_->toneError()) {
    text += QLatin1Char('\n') + WorkbenchWords::render(*error);
  }
  audio_->setText(text);
}

void FeedbackView::loadFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Read a rule set"), QString(),
                                                    tr("Rule sets (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (Status s = controller_->loadRulesFile(path); !s) {
    error_->setText(WorkbenchWords::render(s.error()));
    error_->show();
  }
}

void FeedbackView::saveFile() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the rule set"), QString(),
                                                    tr("Rule sets (*.json)"));
  if (path.isEmpty()) return;
  if (Status s = controller_->saveRulesFile(path); !s) {
    error_->setText(WorkbenchWords::render(s.error()));
    error_->show();
    return;
  }
  emit message(tr("Rules written to %1").arg(path));
}

}  // namespace geste::app
