#pragma once
// Where the feedback engine's blocks come from, behind one small interface so the workbench
// runs a rule set the same way whatever delivers the samples: the opened session now
// (SessionFeed, cut into the blocks an acquisition would deliver), a live acquisition's
// stream later (a feed whose feed() returns when the recording stops). runFeedback() is the
// one loop: FeedbackEngine::create from the feed's setup, every block through process(),
// the decisions and the engine's two latency histograms out.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/calibrated_series.h"
#include "core/attitude/references.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/feedback/engine.h"
#include "core/feedback/latency.h"
#include "core/feedback/rules.h"
#include "core/model/calibration.h"
#include "core/model/sensor_profile.h"
#include "core/model/session.h"

namespace geste::app {

class FeedbackFeed {
 public:
  virtual ~FeedbackFeed() = default;
  // The stream the blocks belong to: rate, Earth references, raw channel names.
  virtual const feedback::StreamSetup& setup() const = 0;
  // Calls sink(block) for every block in order, each stamped with now_ns() when it is handed
  // over (its arrival), until the stream ends, the sink fails, or progress answers false
  // (Error::cancelled). Runs on the caller's thread.
  virtual Status feed(const std::function<Status(const feedback::LiveBlock&)>& sink,
                      const std::function<std::int64_t()>& now_ns,
                      const ProgressCallback& progress) = 0;
  // Warnings about the stream (the calibration's), for the panel.
  virtual std::vector<std::string> warnings() const { return {}; }
};

struct SessionFeedOptions {
  // Samples per block [count]: 2 at 200 Hz is a block every 10 ms, what the acquisition
  // thread hands its consumers. The decisions do not depend on it (docs/feedback.md).
  std::size_t block_samples = 2;
  attitude::AttitudeReferences references = attitude::AttitudeReferences::reportDefaults();
  analysis::ApplyCalibrationOptions apply;

  bool isValid(std::string* why) const;
};

// A recorded session as a live stream: calibrated once (analysis::applyCalibration, as
// feedback::runOnSession does), then handed over block by block.
class SessionFeed final : public FeedbackFeed {
 public:
  // Errors: no calibration for a ratiometric profile (kUsage), the calibration's (missing
  // channels or entries), a time that does not increase.
  static Result<std::unique_ptr<SessionFeed>> create(std::shared_ptr<const Session> session,
                                                     const std::optional<Calibration>& calibration,
                                                     const SensorProfile& profile,
                                                     const SessionFeedOptions& options = {});

  const feedback::StreamSetup& setup() const override { return setup_; }
  Status feed(const std::function<Status(const feedback::LiveBlock&)>& sink,
              const std::function<std::int64_t()>& now_ns,
              const ProgressCallback& progress) override;
  std::vector<std::string> warnings() const override { return series_.warnings; }

 private:
  SessionFeed() = default;
  std::shared_ptr<const Session> session_;
  analysis::CalibratedSeries series_;
  std::vector<double> times_;
  feedback::StreamSetup setup_;
  std::size_t block_samples_ = 2;
};

struct FeedbackRunResult {
  std::vector<feedback::Decision> decisions;
  feedback::LatencyHistogram decision_latency;  // sample arrival → decision [ns]
  feedback::LatencyHistogram block_latency;     // block arrival → end of its processing [ns]
  std::uint64_t samples = 0;
  std::uint64_t blocks = 0;
  std::vector<std::string> warnings;
};

// Runs `rules` over everything `feed` delivers. Errors: the engine's (a rule on a channel the
// stream lacks), the feed's, kCancelled.
Result<FeedbackRunResult> runFeedback(FeedbackFeed& feed, const feedback::RuleSet& rules,
                                      const ProgressCallback& progress = {});

}  // namespace geste::app
