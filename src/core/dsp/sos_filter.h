#pragma once
// Causal filtering with second-order sections, for live use: parameters (the Sos), state
// (SosState, readable and restorable) and results (the output samples) kept apart, as VQF does.
// A filter stopped, saved with state() and restored with setState() continues bit for bit as if
// it had never stopped. Equals scipy.signal.sosfilt(sos, x, zi=state) (zf = the state after).

#include <span>
#include <string>

#include "core/common/result.h"
#include "core/dsp/sos.h"

namespace geste::dsp {

class SosFilter {
 public:
  SosFilter() = default;  // no section: passes samples through unchanged
  // `sos` must be valid (Sos::isValid); the state starts at zero (scipy's default zi).
  explicit SosFilter(Sos sos);

  const Sos& sos() const { return sos_; }
  const SosState& state() const { return state_; }
  // Fails, keeping the current state, when `state` has not one pair per section or holds a
  // value that is not finite.
  Status setState(const SosState& state);
  void reset();  // zero state
  // The state after an infinitely long constant input `input` (sosfilt_zi · input): the next
  // outputs for that input are the input times the DC gain, with no start-up transient.
  void resetToSteadyState(double input);

  double process(double x);
  // `in` and `out` have the same size; they may be the same buffer.
  void process(std::span<const double> in, std::span<double> out);
  void process(std::span<double> in_out) { process(in_out, in_out); }

 private:
  Sos sos_;
  SosState state_;
};

}  // namespace geste::dsp
