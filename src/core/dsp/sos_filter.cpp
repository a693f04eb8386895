#include "core/dsp/sos_filter.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/dsp/sos_kernel.h"

namespace geste::dsp {

SosFilter::SosFilter(Sos sos) : sos_(std::move(sos)), state_(sos_.size(), {0.0, 0.0}) {
  assert(sos_.isValid(nullptr));
}

Status SosFilter::setState(const SosState& state) {
  if (state.size() != sos_.size()) {
    return Error::input("the filter state has " + std::to_string(state.size()) +
                        " sections, the filter " + std::to_string(sos_.size()));
  }
  for (const auto& pair : state) {
    if (!std::isfinite(pair[0]) || !std::isfinite(pair[1])) {
      return Error::input("the filter state holds a value that is not finite");
    }
  }
  state_ = state;
  return {};
}

void SosFilter::reset() { state_.assign(sos_.size(), {0.0, 0.0}); }

void SosFilter::resetToSteadyState(double input) {
  state_ = sosfiltZi(sos_);
  for (auto& pair : state_) {
    pair[0] *= input;
    pair[1] *= input;
  }
}

double SosFilter::process(double x) {
  for (std::size_t s = 0; s < sos_.size(); ++s) {
    x = detail::biquadStep(sos_.sections[s], state_[s][0], state_[s][1], x);
  }
  return x;
}

void SosFilter::process(std::span<const double> in, std::span<double> out) {
  assert(in.size() == out.size());
  if (sos_.empty()) {
    if (in.data() != out.data()) std::copy(in.begin(), in.end(), out.begin());
    return;
  }
  // A handful of samples (live use) goes the scalar way; blocks go through the SIMD kernel,
  // which gives the same bits.
  if (in.size() < 16) {
    for (std::size_t i = 0; i < in.size(); ++i) out[i] = process(in[i]);
    return;
  }
  detail::LaneState lanes(sos_.size());
  for (std::size_t s = 0; s < sos_.size(); ++s) {
    lanes.at(s, 0, 0) = state_[s][0];
    lanes.at(s, 1, 0) = state_[s][1];
  }
  const double* src = in.data();
  double* dst = out.data();
  detail::runCascade(sos_, lanes, 1, &src, &dst, 1, in.size());
  for (std::size_t s = 0; s < sos_.size(); ++s) {
    state_[s] = {lanes.at(s, 0, 0), lanes.at(s, 1, 0)};
  }
}

}  // namespace geste::dsp
