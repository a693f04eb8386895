#pragma once
// Zero-phase (forward-backward) filtering with second-order sections: scipy.signal.sosfiltfilt
// with the same extension, pad length and initial conditions, so that it equals scipy's output
// to 1e-9 of the signal's range (tests/data/dsp/sosfiltfilt.json; in practice ~1e-14). The
// magnitude response is squared (a Butterworth cut-off is then at −6.02 dB) and the phase is
// zero: features stay where they are in time, which is why the report filters its figures so.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/dsp/sos.h"

namespace geste::dsp {

// How the signal is extended before filtering, to tame the start-up transients (scipy's
// padtype): kOdd mirrors it about its end points (2·x[0] − x[k]), which keeps value and slope
// continuous; kEven mirrors it (x[k]); kConstant repeats the end values; kNone does not extend.
enum class PadType { kOdd, kEven, kConstant, kNone };

struct FiltfiltOptions {
  PadType pad_type = PadType::kOdd;  // scipy's default
  // Samples added at each end [samples]; nullopt = scipy's rule (defaultPadLength(sos)).
  // Ignored with kNone. The signal must be longer than this.
  std::optional<std::size_t> pad_length;

  bool isValid(std::string* why) const;
};

// The pad length these options give for `sos` [samples].
std::size_t padLength(const Sos& sos, const FiltfiltOptions& options);

// Zero-phase filtering of one signal. Fails (ErrorKind::kInput) when the signal is not longer
// than the pad length, or when `sos` or the options are invalid.
Result<std::vector<double>> filtfilt(const Sos& sos, std::span<const double> x,
                                     const FiltfiltOptions& options = {});

// Zero-phase filtering of several channels of the same length at once: outputs[c] receives the
// filtered inputs[c]. outputs[c] may be inputs[c] (in place); channels must not otherwise
// overlap. Filtering the channels together is several times faster than one after another (the
// kernel runs up to 8 channels in the lanes of one SIMD register), with the same bits.
// `progress` is called with the fraction done; when it returns false the call fails with
// ErrorKind::kCancelled and the outputs hold partial results.
Status filtfiltChannels(const Sos& sos, std::span<const std::span<const double>> inputs,
                        std::span<const std::span<double>> outputs,
                        const FiltfiltOptions& options = {},
                        const ProgressCallback& progress = {});

}  // namespace geste::dsp
