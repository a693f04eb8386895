#include "ui/controllers/evaluation_controller.h"

#include "ui/models/option_words.h"
#include "core/fusion/orientation_filter.h"
#include "core/pipeline/fusion_evaluation.h"

namespace geste::app {

EvaluationController::EvaluationController(ProcessingState* state, QObject* parent)
    : QObject(parent), state_(state) {
  connect(state_, &ProcessingState::runChanged, this, &EvaluationController::onRun);
  connect(&job_, &BackgroundJob::failed, this, [this](const Error& error) {
    problem_ = WorkbenchWords::message(error);
    emit scoreChanged();
  });
}

EvaluationController::~EvaluationController() = default;

void EvaluationController::onRun(const std::shared_ptr<const ProcessedRun>& run) {
  job_.abandon();
  score_.reset();
  problem_.clear();
  scorable_ = run && run->result->mode == pipeline::Mode::kFusion && run->session &&
              run->session->reference;
  if (!scorable_) {
    emit scoreChanged();
    return;
  }
  emit scoreChanged();  // scoring: the old score is gone
  const fusion::FusionOptions& filter = run->options.fusion.filter;
  OrientationScore base;
  base.six_d = !filter.use_magnetometer;
  base.filter = QString::fromLatin1(fusion::filterName(filter.filter).data(),
                                    static_cast<int>(fusion::filterName(filter.filter).size()));
  // Worker thread: the result and the reference are immutable and shared.
  job_.start<OrientationScore>(
      [result = run->result, reference = run->session->reference,
       base](const ProgressCallback& progress) -> Result<OrientationScore> {
        auto errors = pipeline::scoreAgainstReference(*result, reference->quat_enu,
                                                      reference->scored);
        if (!errors) return errors.error();
        if (!reportProgress(progress, 1.0)) return Error::cancelled();
        OrientationScore score = base;
        score.errors = *errors;
        return score;
      },
      [this](OrientationScore score) {
        score_ = std::move(score);
        emit scoreChanged();
      },
      {"score this run", "scoring failed", {}});
}

}  // namespace geste::app
