#include "ui/controllers/feedback_feed.h"

#include <algorithm>
#include <span>

namespace geste::app {

bool SessionFeedOptions::isValid(std::string* why) const {
  if (block_samples == 0) {
    if (why) *why = "a block holds at least one sample";
    return false;
  }
  return references.isValid(why);
}

Result<std::unique_ptr<SessionFeed>> SessionFeed::create(
    std::shared_ptr<const Session> session, const std::optional<Calibration>& calibration,
    const SensorProfile& profile, const SessionFeedOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::usage(why);
  if (profile.ratiometric && !calibration) {
    return Error::usage("a calibration is required: the " + profile.name +
                        " profile's channels are voltages");
  }
  auto series = analysis::applyCalibration(*session, calibration.value_or(Calibration{}),
                                           profile, options.apply);
  if (!series) return series.error();
  const double step = session->time.meanStepS();
  if (!(step > 0.0)) return Error::input("the session's time does not increase: no sample rate");
  std::unique_ptr<SessionFeed> feed(new SessionFeed);
  feed->setup_.sample_rate_hz = 1.0 / step;
  feed->setup_.references = options.references;
  feed->setup_.channel_names = session->channelNames();
  feed->times_ = session->time.materialize();
  feed->series_ = std::move(*series);
  feed->block_samples_ = options.block_samples;
  feed->session_ = std::move(session);
  return feed;
}

Status SessionFeed::feed(const std::function<Status(const feedback::LiveBlock&)>& sink,
                         const std::function<std::int64_t()>& now_ns,
                         const ProgressCallback& progress) {
  const Session& session = *session_;
  const std::size_t n = times_.size();
  std::vector<std::span<const double>> channels(session.channels.size());
  for (std::size_t begin = 0; begin < n;) {
    const std::size_t size = std::min(block_samples_, n - begin);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      channels[c] = std::span<const double>(session.channels[c].values).subspan(begin, size);
    }
    feedback::LiveBlock block;
    block.time_s = std::span<const double>(times_).subspan(begin, size);
    block.acc_sensor_mps2 = std::span<const Vec3>(series_.acc_sensor_mps2).subspan(begin, size);
    block.field_sensor_unit =
        std::span<const Vec3>(series_.field_sensor_unit).subspan(begin, size);
    block.channels = channels;
    block.arrival_ns = now_ns ? now_ns() : -1;
    if (Status s = sink(block); !s) return s;
    begin += size;
    if (!reportProgress(progress, static_cast<double>(begin) / static_cast<double>(n))) {
      return Error::cancelled();
    }
  }
  return {};
}

Result<FeedbackRunResult> runFeedback(FeedbackFeed& feed, const feedback::RuleSet& rules,
                                      const ProgressCallback& progress) {
  auto engine = feedback::FeedbackEngine::create(rules, feed.setup());
  if (!engine) return engine.error();
  FeedbackRunResult result;
  result.warnings = feed.warnings();
  feedback::FeedbackEngine& e = *engine;
  const Status fed = feed.feed(
      [&](const feedback::LiveBlock& block) {
        result.samples += block.time_s.size();
        ++result.blocks;
        return e.process(block, &result.decisions);
      },
      [&e] { return e.now(); }, progress);
  if (!fed) return fed.error();
  result.decision_latency = e.decisionLatency();
  result.block_latency = e.blockLatency();
  return result;
}

}  // namespace geste::app
