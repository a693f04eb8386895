#include "core/feedback/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace geste::feedback {
namespace {

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A tenth of a microsecond of slack on time comparisons, so a hold of 0.5 s at 200 Hz is met
// on the 100th sample whatever the rounding of the times.
constexpr double kTimeSlack_s = 1e-7;

int channelIndex(const StreamSetup& setup, const std::string& name) {
  const auto it = std::find(setup.channel_names.begin(), setup.channel_names.end(), name);
  return it == setup.channel_names.end() ? -1
                                         : static_cast<int>(it - setup.channel_names.begin());
}

}  // namespace

bool Decision::sameDecision(const Decision& o) const {
  auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  return sample == o.sample && time_s == o.time_s && rule == o.rule && action == o.action &&
         kind == o.kind && stop == o.stop && same(value, o.value) && same(pitch_hz, o.pitch_hz);
}

double sonifyPitchHz(const SonifyAction& s, double x) {
  if (std::isnan(x)) return s.min_hz;
  const double u = std::clamp((x - s.min_value) / (s.max_value - s.min_value), 0.0, 1.0);
  return s.min_hz * std::pow(s.max_hz / s.min_hz, u);
}

Result<FeedbackEngine> FeedbackEngine::create(RuleSet rules, const StreamSetup& setup) {
  std::string why;
  if (!rules.isValid(&why) || !setup.isValid(&why)) return Error::usage("feedback: " + why);
  auto fe = LiveFrontEnd::create(rules.front_end, setup);
  if (!fe) return fe.error();
  FeedbackEngine e;
  e.setup_ = setup;
  e.front_end_ = std::move(*fe);
  e.states_.resize(rules.rules.size());
  for (std::size_t r = 0; r < rules.rules.size(); ++r) {
    const Rule& rule = rules.rules[r];
    RuleState& st = e.states_[r];
    st.clauses.resize(rule.when.size());
    for (std::size_t c = 0; c < rule.when.size(); ++c) {
      const Clause& clause = rule.when[c];
      if (clause.test == ClauseTest::kRising || clause.test == ClauseTest::kFalling ||
          clause.test == ClauseTest::kIncreases) {
        st.edge_rule = true;
      }
      if (clause.quantity == QuantityId::kChannel) {
        st.clauses[c].channel = channelIndex(setup, clause.channel);
        if (st.clauses[c].channel < 0) {
          return Error::input("feedback: rule '" + rule.name + "' watches channel '" +
                              clause.channel + "', which the stream does not have");
        }
      }
    }
    for (const Action& a : rule.actions) {
      if (a.kind == ActionKind::kSonify && a.sonify.quantity == QuantityId::kChannel) {
        st.sonify_channel = channelIndex(setup, a.sonify.channel);
        if (st.sonify_channel < 0) {
          return Error::input("feedback: rule '" + rule.name + "' sonifies channel '" +
                              a.sonify.channel + "', which the stream does not have");
        }
      }
    }
  }
  e.rules_ = std::move(rules);
  e.clock_ = steadyNowNs;
  return e;
}

void FeedbackEngine::setClock(std::function<std::int64_t()> now_ns) {
  clock_ = now_ns ? std::move(now_ns) : std::function<std::int64_t()>(steadyNowNs);
}

std::int64_t FeedbackEngine::now() const { return clock_(); }

void FeedbackEngine::clearLatency() {
  decision_latency_.clear();
  block_latency_.clear();
}

void FeedbackEngine::reset() {
  front_end_->reset();
  for (RuleState& st : states_) {
    for (ClauseState& c : st.clauses) {
      const int channel = c.channel;
      c = ClauseState{};
      c.channel = channel;
    }
    st.condition = st.held = st.fired_once = st.sonifying = false;
    st.true_since_s = st.last_fire_s = st.last_update_s = 0.0;
  }
  samples_ = 0;
}

bool FeedbackEngine::evaluateClause(const Clause& c, ClauseState& s, double x) const {
  if (std::isnan(x)) {
    s.on = false;
    if (c.test == ClauseTest::kIncreases) s.initialised = false;
    return false;
  }
  const double h = c.hysteresis;
  switch (c.test) {
    case ClauseTest::kAbove: s.on = s.on ? x > c.threshold - h : x > c.threshold; return s.on;
    case ClauseTest::kBelow: s.on = s.on ? x < c.threshold + h : x < c.threshold; return s.on;
    case ClauseTest::kInside:
      s.on = s.on ? (x >= c.low - h && x <= c.high + h) : (x >= c.low && x <= c.high);
      return s.on;
    case ClauseTest::kOutside:
      s.on = s.on ? (x < c.low + h || x > c.high - h) : (x < c.low || x > c.high);
      return s.on;
    case ClauseTest::kRising: {
      if (!s.initialised) {
        s.initialised = true;
        s.armed = x <= c.threshold - h;
        return false;
      }
      const bool fired = s.armed && x > c.threshold;
      if (fired) s.armed = false;
      if (x <= c.threshold - h) s.armed = true;
      return fired;
    }
    case ClauseTest::kIncreases: {
      const bool fired = s.initialised && x > s.previous + h;
      s.initialised = true;
      s.previous = x;
      return fired;
    }
    case ClauseTest::kFalling: {
      if (!s.initialised) {
        s.initialised = true;
        s.armed = x >= c.threshold + h;
        return false;
      }
      const bool fired = s.armed && x < c.threshold;
      if (fired) s.armed = false;
      if (x >= c.threshold + h) s.armed = true;
      return fired;
    }
  }
  return false;
}

double FeedbackEngine::quantityValue(QuantityId id, int channel, const LiveBlock& b,
                                     std::size_t i) const {
  if (id == QuantityId::kChannel) return b.channels[static_cast<std::size_t>(channel)][i];
  return front_end_->values()[id];
}

void FeedbackEngine::stepRules(const LiveBlock& b, std::size_t i, std::vector<Decision>* out) {
  const double t = b.time_s[i];
  const std::uint64_t sample = samples_;
  for (std::size_t r = 0; r < rules_.rules.size(); ++r) {
    const Rule& rule = rules_.rules[r];
    RuleState& st = states_[r];
    if (!rule.enabled) continue;
    // Every clause is evaluated (no short cut), so each keeps its hysteresis and arming.
    bool all = true;
    for (std::size_t c = 0; c < rule.when.size(); ++c) {
      const Clause& clause = rule.when[c];
      const double x = quantityValue(clause.quantity, st.clauses[c].channel, b, i);
      all = evaluateClause(clause, st.clauses[c], x) && all;
    }
    if (all && !st.condition) st.true_since_s = t;
    st.condition = all;
    const bool was_held = st.held;
    st.held = all && (st.edge_rule || t - st.true_since_s >= rule.hold_s - kTimeSlack_s);
    const double first_value =
        quantityValue(rule.when.front().quantity, st.clauses.front().channel, b, i);

    auto emit = [&](std::size_t action, ActionKind kind, bool stop, double pitch) {
      Decision d;
      d.sample = sample;
      d.time_s = t;
      d.rule = r;
      d.action = action;
      d.kind = kind;
      d.stop = stop;
      d.value = first_value;
      d.pitch_hz = pitch;
      if (arrival_ns_ >= 0) {
        d.latency_ns = clock_() - arrival_ns_;
        decision_latency_.add(d.latency_ns);
      }
      out->push_back(d);
    };

    if (st.held && !was_held &&
        (!st.fired_once || t - st.last_fire_s >= rule.cooldown_s - kTimeSlack_s)) {
      st.fired_once = true;
      st.last_fire_s = t;
      for (std::size_t a = 0; a < rule.actions.size(); ++a) {
        const Action& action = rule.actions[a];
        if (action.kind == ActionKind::kSonify) {
          const double x = quantityValue(action.sonify.quantity, st.sonify_channel, b, i);
          emit(a, ActionKind::kSonify, false, sonifyPitchHz(action.sonify, x));
          st.sonifying = true;
          st.last_update_s = t;
        } else {
          emit(a, action.kind, false, 0.0);
        }
      }
    } else if (st.sonifying) {
      for (std::size_t a = 0; a < rule.actions.size(); ++a) {
        const Action& action = rule.actions[a];
        if (action.kind != ActionKind::kSonify) continue;
        const double x = quantityValue(action.sonify.quantity, st.sonify_channel, b, i);
        if (!st.held) {
          emit(a, ActionKind::kSonify, true, sonifyPitchHz(action.sonify, x));
        } else if (t - st.last_update_s >= action.sonify.update_interval_s - kTimeSlack_s) {
          emit(a, ActionKind::kSonify, false, sonifyPitchHz(action.sonify, x));
          st.last_update_s = t;
        }
      }
      if (!st.held) st.sonifying = false;
    }
  }
}

Status FeedbackEngine::process(const LiveBlock& b, std::vector<Decision>* decisions) {
  const std::size_t n = b.time_s.size();
  if (b.acc_sensor_mps2.size() != n || b.field_sensor_unit.size() != n) {
    return Error::processing("feedback: a block's times, accelerations and fields differ in "
                             "length");
  }
  if (!b.channels.empty() || !setup_.channel_names.empty()) {
    if (b.channels.size() != setup_.channel_names.size()) {
      return Error::processing("feedback: a block carries " + std::to_string(b.channels.size()) +
                               " raw channels, the stream was set up with " +
                               std::to_string(setup_.channel_names.size()));
    }
    for (const auto& c : b.channels) {
      if (c.size() != n) return Error::processing("feedback: a raw channel's block is short");
    }
  }
  arrival_ns_ = b.arrival_ns;
  for (std::size_t i = 0; i < n; ++i) {
    front_end_->step(b.time_s[i], b.acc_sensor_mps2[i], b.field_sensor_unit[i]);
    stepRules(b, i, decisions);
    ++samples_;
  }
  if (arrival_ns_ >= 0 && n > 0) block_latency_.add(clock_() - arrival_ns_);
  return {};
}

}  // namespace geste::feedback
