#include "core/dsp/filtfilt.h"

#include <algorithm>
#include <cassert>

#include "core/dsp/sos_kernel.h"

namespace geste::dsp {
namespace {

using detail::kLanes;
using detail::LaneState;

// Samples between two progress reports (and cancellation checks): ~1 ms of work.
constexpr std::size_t kProgressChunk = std::size_t{1} << 16;

// The extension of one channel (scipy's odd_ext / even_ext / const_ext), kept out of line so
// the signal itself is never copied: left[i] is ext[i], right[i] is ext[pad + n + i].
void makeExtension(std::span<const double> x, std::size_t pad, PadType type, double* left,
                   double* right) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < pad; ++i) {
    const double l = x[pad - i];
    const double r = x[n - 2 - i];
    switch (type) {
      case PadType::kOdd:
        left[i] = 2.0 * x[0] - l;
        right[i] = 2.0 * x[n - 1] - r;
        break;
      case PadType::kEven:
        left[i] = l;
        right[i] = r;
        break;
      case PadType::kConstant:
      case PadType::kNone:
        left[i] = x[0];
        right[i] = x[n - 1];
        break;
    }
  }
}

class Runner {
 public:
  Runner(const Sos& sos, const ProgressCallback& progress, std::size_t total_steps)
      : sos_(sos), progress_(progress), total_(static_cast<double>(total_steps)) {}

  // Runs `count` samples through the kernel in chunks, reporting progress between them.
  bool run(LaneState& state, int channels, const double* const* src, double* const* dst,
           std::ptrdiff_t stride, std::size_t count) {
    const double* s[kLanes];
    double* d[kLanes];
    for (std::size_t done = 0; done < count; done += kProgressChunk) {
      const std::size_t n = std::min(kProgressChunk, count - done);
      const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(done) * stride;
      for (int c = 0; c < channels; ++c) {
        s[c] = src[c] + offset;
        d[c] = dst[c] + offset;
      }
      detail::runCascade(sos_, state, channels, s, d, stride, n);
      done_ += static_cast<double>(n);
      if (!reportProgress(progress_, total_ > 0.0 ? done_ / total_ : 1.0)) return false;
    }
    return true;
  }

 private:
  const Sos& sos_;
  const ProgressCallback& progress_;
  double total_;
  double done_ = 0.0;
};

// scipy's initial conditions: the steady state for a constant input equal to `value`.
void setSteadyState(const SosState& zi, const double* values, int channels, LaneState& state) {
  for (std::size_t s = 0; s < zi.size(); ++s) {
    for (int c = 0; c < channels; ++c) {
      state.at(s, 0, c) = zi[s][0] * values[c];
      state.at(s, 1, c) = zi[s][1] * values[c];
    }
  }
}

}  // namespace

bool FiltfiltOptions::isValid(std::string* /*why*/) const { return true; }

std::size_t padLength(const Sos& sos, const FiltfiltOptions& options) {
  if (options.pad_type == PadType::kNone) return 0;
  return options.pad_length.value_or(defaultPadLength(sos));
}

Status filtfiltChannels(const Sos& sos, std::span<const std::span<const double>> inputs,
                        std::span<const std::span<double>> outputs,
                        const FiltfiltOptions& options, const ProgressCallback& progress) {
  std::string why;
  if (!sos.isValid(&why)) return Error::input("invalid filter: " + why);
  if (!options.isValid(&why)) return Error::input("invalid zero-phase options: " + why);
  assert(inputs.size() == outputs.size());
  if (inputs.empty()) return {};
  const std::size_t n = inputs[0].size();
  for (std::size_t c = 0; c < inputs.size(); ++c) {
    assert(inputs[c].size() == n && outputs[c].size() == n);
  }
  const std::size_t pad = padLength(sos, options);
  if (n <= pad) {
    return Error::input(
        "a signal of " + std::to_string(n) + " samples is too short for this zero-phase " +
        "filter: it must be longer than the " + std::to_string(pad) +
        " samples the filter adds at each end before running forwards and backwards; use a " +
        "longer recording, a lower filter order, or a shorter pad length");
  }

  const SosState zi = sosfiltZi(sos);
  // Forward over pad + n + pad samples, backward over pad + n (the backward pass over the left
  // extension would only produce samples that are cut off).
  const std::size_t groups = (inputs.size() + kLanes - 1) / kLanes;
  Runner runner(sos, progress, groups * (2 * pad + n + pad + n));
  std::vector<double> pads(4 * pad * kLanes);  // left, right, right filtered, scratch
  for (std::size_t first = 0; first < inputs.size(); first += kLanes) {
    const int channels = static_cast<int>(std::min<std::size_t>(kLanes, inputs.size() - first));
    const double* x[kLanes];
    double* y[kLanes];
    const double* left_in[kLanes];
    const double* right_in[kLanes];
    double* right_out[kLanes];
    double* scratch[kLanes];
    double start[kLanes];
    for (int c = 0; c < channels; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      x[c] = inputs[first + cc].data();
      y[c] = outputs[first + cc].data();
      double* left = pads.data() + (0 * kLanes + cc) * pad;
      double* right = pads.data() + (1 * kLanes + cc) * pad;
      makeExtension(inputs[first + cc], pad, options.pad_type, left, right);
      left_in[c] = left;
      right_in[c] = right;
      right_out[c] = pads.data() + (2 * kLanes + cc) * pad;
      scratch[c] = pads.data() + (3 * kLanes + cc) * pad;
      start[c] = pad > 0 ? left[0] : x[c][0];
    }
    LaneState state(sos.size());
    setSteadyState(zi, start, channels, state);
    if (!runner.run(state, channels, left_in, scratch, 1, pad) ||
        !runner.run(state, channels, x, y, 1, n) ||
        !runner.run(state, channels, right_in, right_out, 1, pad)) {
      return Error::cancelled();
    }
    // Backward, from the last filtered sample of the extension.
    const double* back_in[kLanes];
    double* back_scratch[kLanes];
    double* y_last[kLanes];
    for (int c = 0; c < channels; ++c) {
      start[c] = pad > 0 ? right_out[c][pad - 1] : y[c][n - 1];
      back_in[c] = pad > 0 ? right_out[c] + (pad - 1) : nullptr;
      back_scratch[c] = pad > 0 ? scratch[c] + (pad - 1) : nullptr;
      y_last[c] = y[c] + (n - 1);
    }
    setSteadyState(zi, start, channels, state);
    if (!runner.run(state, channels, back_in, back_scratch, -1, pad) ||
        !runner.run(state, channels, y_last, y_last, -1, n)) {
      return Error::cancelled();
    }
  }
  return {};
}

Result<std::vector<double>> filtfilt(const Sos& sos, std::span<const double> x,
                                     const FiltfiltOptions& options) {
  std::vector<double> y(x.size());
  const std::span<const double> in[1] = {x};
  const std::span<double> out[1] = {y};
  Status status = filtfiltChannels(sos, in, out, options);
  if (!status.ok()) return status.error();
  return y;
}

}  // namespace geste::dsp
