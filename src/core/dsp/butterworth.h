#pragma once
// Butterworth filter design: analog prototype, frequency transformation, pre-warped bilinear
// transform, second-order sections — the same steps, in the same order, as
// scipy.signal.butter(N, Wn, btype, fs=fs, output='sos'), so the coefficients agree with scipy's
// to ~1e-12 (tests/data/dsp/butter_sos.json). The report's filter is the default: low-pass,
// order 5, 2 Hz.

#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/dsp/sos.h"

namespace geste::dsp {

enum class FilterType { kLowPass, kHighPass, kBandPass, kBandStop };

// "lowpass", "highpass", "bandpass", "bandstop" (scipy's btype names).
std::string_view toString(FilterType type);
std::optional<FilterType> parseFilterType(std::string_view text);

inline constexpr int kMinButterworthOrder = 1;
inline constexpr int kMaxButterworthOrder = 10;

struct ButterworthSpec {
  FilterType type = FilterType::kLowPass;
  // Order of the analog low-pass prototype, 1..10 (scipy's N). A band-pass or band-stop filter
  // of order N has 2N poles and N sections; a low-pass or high-pass one has ceil(N/2) sections.
  int order = 5;
  // −3 dB cut-off of a low-pass or high-pass filter [Hz]; 0 < cutoff_hz < sample_rate_hz / 2.
  double cutoff_hz = 2.0;
  // Band edges of a band-pass or band-stop filter (−3 dB points) [Hz];
  // 0 < low_hz < high_hz < sample_rate_hz / 2.
  double low_hz = 0.0;
  double high_hz = 0.0;
  // Rate the filter will run at [Hz]; no default: it belongs to the data.
  double sample_rate_hz = 0.0;

  // Says, in words a user can act on, why a spec cannot be designed.
  bool isValid(std::string* why) const;
};

// The filter of `spec` as second-order sections (gain in the first section, sections ordered
// with the poles nearest the unit circle last, as scipy's zpk2sos with pairing='nearest').
// Fails with ErrorKind::kInput and the reason of isValid() for an invalid spec.
Result<Sos> designButterworth(const ButterworthSpec& spec);

}  // namespace geste::dsp
