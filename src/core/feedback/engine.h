#pragma once
// The feedback engine: a rule set run sample by sample on a stream of calibrated readings.
// Blocks of any size go in (what an acquisition delivers: 1, 7, 100 samples at a time), and
// the decisions that come out — which rule, which action, on which sample — do not depend on
// how the stream was cut: every state is per sample (the front end's filters and windows,
// each clause's hysteresis and arming, each rule's hold and cooldown), so a recorded session
// fed as one block gives the decisions the live stream gave (tested on random cuttings).
//
// Latency hooks: a block carries the clock reading of its arrival (arrival_ns, from the
// acquisition thread); each decision records now − arrival, and each block the time from its
// arrival to the end of its processing. The clock is steady_clock unless a test sets another.
// Nothing in process() allocates once the decision vector has room.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"
#include "core/feedback/latency.h"
#include "core/feedback/quantity.h"
#include "core/feedback/rules.h"

namespace geste::feedback {

struct LiveBlock {
  std::span<const double> time_s;            // sample times [s]
  std::span<const Vec3> acc_sensor_mps2;     // calibrated, sensor frame
  std::span<const Vec3> field_sensor_unit;
  // The raw channels named in StreamSetup::channel_names, in that order, each as long as
  // time_s; may be empty when no rule watches a channel.
  std::span<const std::span<const double>> channels;
  std::int64_t arrival_ns = -1;  // clock when the block arrived; < 0: not timed
};

struct Decision {
  std::uint64_t sample = 0;   // index of the deciding sample in the stream (0-based)
  double time_s = 0.0;        // its time [s]
  std::size_t rule = 0;       // index in RuleSet::rules
  std::size_t action = 0;     // index in that rule's actions
  ActionKind kind = ActionKind::kTone;
  bool stop = false;          // sonify: the continuous tone ends here
  double value = 0.0;         // the rule's first clause's quantity at this sample
  double pitch_hz = 0.0;      // sonify: the pitch now [Hz]
  std::int64_t latency_ns = -1;  // clock at the decision − the block's arrival; −1 untimed

  bool sameDecision(const Decision& o) const;  // everything but the latency
};

class FeedbackEngine {
 public:
  static Result<FeedbackEngine> create(RuleSet rules, const StreamSetup& setup);

  // Runs the block's samples through the front end and the rules, appending what fires.
  // Errors: spans of different lengths, or a channel count that is not the setup's.
  Status process(const LiveBlock& block, std::vector<Decision>* decisions);

  // The clock of the latency hooks [ns, any steady origin]; default std::chrono::steady_clock.
  void setClock(std::function<std::int64_t()> now_ns);
  std::int64_t now() const;

  const LatencyHistogram& decisionLatency() const { return decision_latency_; }
  const LatencyHistogram& blockLatency() const { return block_latency_; }
  void clearLatency();

  const QuantityValues& quantities() const { return front_end_->values(); }
  std::uint64_t samplesSeen() const { return samples_; }
  const RuleSet& rules() const { return rules_; }
  // Back to the state before the first sample (rules and clock kept).
  void reset();

 private:
  struct ClauseState {
    bool on = false;
    bool armed = false;
    bool initialised = false;
    double previous = 0.0;  // kIncreases: the last sample's value
    int channel = -1;  // index into the block's channels (kChannel)
  };
  struct RuleState {
    std::vector<ClauseState> clauses;
    bool edge_rule = false;      // has a rising/falling clause: hold_s does not apply
    bool condition = false;
    double true_since_s = 0.0;
    bool held = false;
    bool fired_once = false;
    double last_fire_s = 0.0;
    bool sonifying = false;
    double last_update_s = 0.0;
    int sonify_channel = -1;
  };

  FeedbackEngine() = default;
  bool evaluateClause(const Clause& c, ClauseState& s, double x) const;
  double quantityValue(QuantityId id, int channel, const LiveBlock& b, std::size_t i) const;
  void stepRules(const LiveBlock& b, std::size_t i, std::vector<Decision>* out);

  RuleSet rules_;
  StreamSetup setup_;
  std::optional<LiveFrontEnd> front_end_;  // always set once created
  std::vector<RuleState> states_;
  std::uint64_t samples_ = 0;
  std::function<std::int64_t()> clock_;
  std::int64_t arrival_ns_ = -1;
  LatencyHistogram decision_latency_, block_latency_;
};

// Pitch of a sonification for quantity value x (clamped to the range, logarithmic scale).
double sonifyPitchHz(const SonifyAction& s, double x);

}  // namespace geste::feedback
