#pragma once
// Zeros, poles and gain of a digital filter, and their grouping into second-order sections.
// Public so that other designs (Bessel, Chebyshev, a notch) can reuse zpkToSos.

#include <complex>
#include <vector>

#include "core/dsp/sos.h"

namespace geste::dsp {

struct Zpk {
  std::vector<std::complex<double>> zeros;
  std::vector<std::complex<double>> poles;
  double gain = 1.0;
};

// scipy.signal.zpk2sos(z, p, k, pairing='nearest') for a digital filter: each complex value
// must come with its conjugate (to 100 eps). Poles are taken from the one nearest the unit
// circle, each paired with the nearest zeros, and placed from the last section backwards, so
// the sections with the highest Q come last where their gain peaks are least amplified; the gain
// goes into the first section's numerator. The same algorithm step for step (including its
// tie-breaking) so that the sections, not just the overall response, match scipy's.
Sos zpkToSos(const Zpk& zpk);

}  // namespace geste::dsp
