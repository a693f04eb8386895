#pragma once
// The simulator's measurement chain one output sample at a time: what simulate() runs over a
// whole session, and what a live source runs for as long as it is asked (the trajectory
// holds its last state past the scenario's length). The same options give the same samples
// bit for bit either way: simulate() is this stream read `count()` times.
//
// Kept separate from simulate() so a paced live simulator needs no session in memory (a
// 10-minute 10 kHz run would hold 336 MB of voltages) and can run without an end.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/result.h"
#include "core/sim/biquad.h"
#include "core/sim/rng.h"
#include "core/sim/scenario_options.h"
#include "core/sim/simulator.h"
#include "core/sim/trajectory.h"

namespace geste::sim {

class SampleStream {
 public:
  // Builds the trajectory, draws the device and sets the chain up. Errors: kUsage for invalid
  // options (the message says which), or a duration x rate beyond kMaxOutputSamples.
  static Result<SampleStream> create(const ScenarioOptions& options);

  // The next output sample: ax ay az hx hy hz vcc [V] and, when `truth` is given, the truth
  // at its instant. Sample n is at n / rate.
  void next(std::array<double, 7>& volts_V, TruthSample* truth = nullptr);

  std::uint64_t index() const { return next_; }  // the sample next() makes next
  // Samples of the session simulate() makes (the scenario's length or options.duration_s at
  // the rate); next() may go on past it.
  std::size_t count() const { return count_; }
  double rateHz() const { return rate_hz_; }
  // Everything in the truth but the per-sample series (which the caller collects).
  const Truth& truth() const { return truth_; }
  const std::shared_ptr<const Trajectory>& trajectory() const { return trajectory_; }
  const ScenarioOptions& options() const { return options_; }

 private:
  SampleStream(const ScenarioOptions& options, std::shared_ptr<const Trajectory> trajectory);
  void stepInternal(std::uint64_t j, std::array<double, 6>& ratio, MotionState* state, Vec3* f,
                    Vec3* h);

  ScenarioOptions options_;  // progress callback cleared
  std::shared_ptr<const Trajectory> trajectory_;
  Truth truth_;
  double rate_hz_ = 0.0;
  double internal_rate_hz_ = 0.0;
  std::uint64_t k_ = 1;  // internal samples per output sample
  std::size_t count_ = 0;
  std::uint64_t next_ = 0;
  std::vector<ButterworthLowpass2> filters_;
  Rng noise_;
  std::array<double, 6> sigma_{};
  double lsb_ = 0.0, code_lo_ = 0.0, code_hi_ = 0.0;
};

}  // namespace geste::sim
