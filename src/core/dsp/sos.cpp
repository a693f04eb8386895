#include "core/dsp/sos.h"

#include <algorithm>
#include <cmath>

#include "core/common/math_types.h"

namespace geste::dsp {

bool Sos::isValid(std::string* why) const {
  if (sections.empty()) {
    if (why != nullptr) *why = "the filter has no section";
    return false;
  }
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const SosSection& c = sections[s];
    for (double v : {c.b0, c.b1, c.b2, c.a1, c.a2}) {
      if (!std::isfinite(v)) {
        if (why != nullptr) {
          *why = "section " + std::to_string(s) + " has a coefficient that is not finite";
        }
        return false;
      }
    }
  }
  return true;
}

SosState sosfiltZi(const Sos& sos) {
  // Per section, lfilter_zi solves zi = A·zi + B with A the companion matrix of (1, a1, a2) and
  // B = (b1 − a1·b0, b2 − a2·b0); for a 2×2 system the solution has a closed form, which
  // avoids a general solver and is what LAPACK returns up to rounding. The input of section s
  // at steady state is the DC gain of the sections before it (scipy's `scale`).
  SosState zi(sos.size());
  double scale = 1.0;
  for (std::size_t s = 0; s < sos.size(); ++s) {
    const SosSection& c = sos.sections[s];
    const double r0 = c.b1 - c.a1 * c.b0;
    const double r1 = c.b2 - c.a2 * c.b0;
    const double z0 = (r0 + r1) / (1.0 + c.a1 + c.a2);
    const double z1 = r1 - c.a2 * z0;
    zi[s] = {scale * z0, scale * z1};
    scale *= (c.b0 + c.b1 + c.b2) / (1.0 + c.a1 + c.a2);
  }
  return zi;
}

std::size_t defaultPadLength(const Sos& sos) {
  std::size_t b2_zero = 0;
  std::size_t a2_zero = 0;
  for (const SosSection& c : sos.sections) {
    if (c.b2 == 0.0) ++b2_zero;
    if (c.a2 == 0.0) ++a2_zero;
  }
  const std::size_t taps = 2 * sos.size() + 1 - std::min(b2_zero, a2_zero);
  return 3 * taps;
}

std::complex<double> frequencyResponse(const Sos& sos, double frequency_hz,
                                       double sample_rate_hz) {
  const double w = 2.0 * kPi * frequency_hz / sample_rate_hz;
  const std::complex<double> z1 = std::polar(1.0, -w);  // z⁻¹
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h = 1.0;
  for (const SosSection& c : sos.sections) {
    h *= (c.b0 + c.b1 * z1 + c.b2 * z2) / (1.0 + c.a1 * z1 + c.a2 * z2);
  }
  return h;
}

bool isStable(const Sos& sos) {
  for (const SosSection& c : sos.sections) {
    if (!(std::abs(c.a2) < 1.0 && std::abs(c.a1) < 1.0 + c.a2)) return false;
  }
  return true;
}

}  // namespace geste::dsp
