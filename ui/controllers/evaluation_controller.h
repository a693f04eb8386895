#pragma once
// EvaluationController scores each fusion run against the orientation reference its session
// brought (a BROAD trial's optical truth), with pipeline::scoreAgainstReference, the call
// `geste evaluate` makes: the same run gives the same total / heading / inclination RMSE in
// the workbench's error table and on the command line. Scoring runs as a BackgroundJob (a run
// of a one-hour trial is millions of quaternion products), superseded by the next run.
//
// Nothing to score (no run, not the fusion mode, a session without a reference) clears the
// score; the view then hides the table.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "ui/controllers/background_job.h"
#include "ui/models/processing_state.h"
#include "core/common/error.h"
#include "core/fusion/evaluation.h"

namespace geste::app {

// One run's score.
struct OrientationScore {
  fusion::OrientationErrors errors;
  // 6D (no magnetometer): the heading is arbitrary, only the inclination is judged (total and
  // heading are not shown, as `geste evaluate` prints n/a).
  bool six_d = false;
  QString filter;  // "vqf", "vqf-offline", "madgwick", "mahony" (the CLI's --filter words)
};

class EvaluationController : public QObject {
  Q_OBJECT

 public:
  explicit EvaluationController(ProcessingState* state, QObject* parent = nullptr);
  ~EvaluationController() override;

  // True when the current run can be scored (a fusion run of a session with a reference).
  bool hasReference() const { return scorable_; }
  // The current run's score (nullopt while scoring, when there is nothing to score, after a
  // failure).
  const std::optional<OrientationScore>& score() const { return score_; }
  // Why the current run has no score ("" when it has one or there is nothing to score).
  const QString& problem() const { return problem_; }
  bool isRunning() const { return job_.isRunning(); }
  const BackgroundJob* job() const { return &job_; }

 signals:
  // The score, the problem or hasReference() changed.
  void scoreChanged();

 private:
  void onRun(const std::shared_ptr<const ProcessedRun>& run);

  ProcessingState* state_;
  bool scorable_ = false;
  std::optional<OrientationScore> score_;
  QString problem_;
  BackgroundJob job_;
};

}  // namespace geste::app
