#pragma once
// Second-order sections ("biquads"): the coefficients of an IIR filter as a cascade, laid out
// like scipy's sos arrays so numbers can be compared with scipy.signal one to one. A cascade of
// biquads is preferred to one high-order transfer function (b, a) because the polynomial form of
// a 10th-order low-pass at 2 Hz / 1 kHz has coefficients that cancel to 1e-20: it is unusable in
// double precision, while each section stays well conditioned.

#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace geste::dsp {

// One section H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²): scipy's row
// [b0 b1 b2 1 a1 a2] (a0 is always 1).
struct SosSection {
  double b0 = 1.0;
  double b1 = 0.0;
  double b2 = 0.0;
  double a1 = 0.0;
  double a2 = 0.0;
};

// A cascade: the input goes through sections[0] first. The overall gain sits in sections[0]'s
// numerator, as scipy's zpk2sos puts it.
struct Sos {
  std::vector<SosSection> sections;

  std::size_t size() const { return sections.size(); }
  bool empty() const { return sections.empty(); }
  // Every coefficient finite and at least one section.
  bool isValid(std::string* why) const;
};

// The delays of each section in transposed direct form II, scipy's zi/zf layout
// (n_sections × 2): state[s][0] is added to the next output of section s, state[s][1] is the
// second delay. Reading it and writing it back resumes a filter exactly where it stopped.
using SosState = std::vector<std::array<double, 2>>;

// scipy.signal.sosfilt_zi: the state a cascade settles to under a constant input of 1, so a
// filter started at zi·x0 shows no transient on a signal that begins at x0.
SosState sosfiltZi(const Sos& sos);

// scipy.signal.sosfiltfilt's default pad length, in samples at each end:
// 3 · (2·n_sections + 1 − min(#sections with b2 == 0, #sections with a2 == 0)).
// (The subtraction compensates the pole and zero at the origin of odd-order designs.)
std::size_t defaultPadLength(const Sos& sos);

// H(e^{jω}) at `frequency_hz` for a filter run at `sample_rate_hz`.
std::complex<double> frequencyResponse(const Sos& sos, double frequency_hz,
                                       double sample_rate_hz);

// True when every pole is strictly inside the unit circle (for a section: |a2| < 1 and
// |a1| < 1 + a2, the Jury conditions), so the filter's output stays bounded.
bool isStable(const Sos& sos);

}  // namespace geste::dsp
