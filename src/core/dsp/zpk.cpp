#include "core/dsp/zpk.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/dsp/complex_numpy.h"

namespace geste::dsp {
namespace {

using detail::Complex;
using detail::numpyMultiply;

bool isReal(Complex c) { return c.imag() == 0.0; }  // numpy.isreal

std::size_t countReal(const std::vector<Complex>& v) {
  return static_cast<std::size_t>(std::count_if(v.begin(), v.end(), isReal));
}

// scipy's _cplxreal: one value of each conjugate pair (the mean of the pair, positive
// imaginary part), sorted by real part, then the real values.
std::vector<Complex> conjugatePairsThenReals(std::vector<Complex> z) {
  if (z.empty()) return z;
  const double tol = 100.0 * std::numeric_limits<double>::epsilon();
  // numpy.lexsort is stable: equal keys keep their order.
  std::stable_sort(z.begin(), z.end(), [](Complex a, Complex b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return std::fabs(a.imag()) < std::fabs(b.imag());
  });
  std::vector<Complex> reals;
  std::vector<Complex> positive;
  std::vector<Complex> negative;
  for (Complex c : z) {
    if (std::fabs(c.imag()) <= tol * std::abs(c)) {
      reals.emplace_back(c.real(), 0.0);
    } else if (c.imag() > 0.0) {
      positive.push_back(c);
    } else {
      negative.push_back(c);
    }
  }
  assert(positive.size() == negative.size() && "zpkToSos needs complex conjugate pairs");
  // Runs of (nearly) equal real parts are ordered by |imag| in both halves, so the halves match.
  const auto by_abs_imag = [](Complex a, Complex b) {
    return std::fabs(a.imag()) < std::fabs(b.imag());
  };
  std::size_t start = 0;
  while (start < positive.size()) {
    std::size_t stop = start;
    while (stop + 1 < positive.size() &&
           positive[stop + 1].real() - positive[stop].real() <= tol * std::abs(positive[stop])) {
      ++stop;
    }
    if (stop > start) {
      const auto first = static_cast<std::ptrdiff_t>(start);
      const auto last = static_cast<std::ptrdiff_t>(stop + 1);
      std::stable_sort(positive.begin() + first, positive.begin() + last, by_abs_imag);
      std::stable_sort(negative.begin() + first, negative.begin() + last, by_abs_imag);
    }
    start = stop + 1;
  }
  std::vector<Complex> out;
  out.reserve(positive.size() + reals.size());
  for (std::size_t i = 0; i < positive.size(); ++i) {
    assert(std::abs(positive[i] - std::conj(negative[i])) <= tol * std::abs(negative[i]));
    out.push_back((positive[i] + std::conj(negative[i])) * 0.5);
  }
  out.insert(out.end(), reals.begin(), reals.end());
  return out;
}

// The pole nearest the unit circle (first one on ties, as numpy.argmin).
std::size_t indexOfWorst(const std::vector<Complex>& p, const std::vector<std::size_t>& among) {
  std::size_t best = among.front();
  double best_distance = std::fabs(1.0 - std::abs(p[best]));
  for (std::size_t i : among) {
    const double d = std::fabs(1.0 - std::abs(p[i]));
    if (d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

std::vector<std::size_t> allIndices(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

enum class Which { kAny, kReal, kComplex };

// scipy's _nearest_real_complex_idx. Ties are broken by position (a stable sort); numpy's
// argsort is only stable below 17 values, but equal distances to a pole come from equal
// zeros (the N zeros at −1 of a low-pass), so the value picked is the same either way.
std::size_t nearestIndex(const std::vector<Complex>& from, Complex to, Which which) {
  std::vector<std::size_t> order = allIndices(from.size());
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(from[a] - to) < std::abs(from[b] - to);
  });
  for (std::size_t i : order) {
    if (which == Which::kAny || (which == Which::kReal) == isReal(from[i])) return i;
  }
  assert(false && "zpkToSos: no zero of the requested kind");
  return order.front();
}

Complex takeAt(std::vector<Complex>& v, std::size_t i) {
  const Complex c = v[i];
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  return c;
}

// numpy.poly: the monic polynomial with these roots, highest power first.
std::vector<Complex> polyFromRoots(const std::vector<Complex>& roots) {
  std::vector<Complex> a{Complex(1.0, 0.0)};
  for (Complex r : roots) {
    std::vector<Complex> next(a.size() + 1, Complex(0.0, 0.0));
    for (std::size_t i = 0; i < a.size(); ++i) {
      next[i] += a[i];
      next[i + 1] += numpyMultiply(a[i], -r);
    }
    a = std::move(next);
  }
  return a;
}

// scipy's _single_zpksos: numerator and denominator right-aligned in [b0 b1 b2] and [1 a1 a2].
SosSection sectionFrom(const std::vector<Complex>& zeros, const std::vector<Complex>& poles) {
  const std::vector<Complex> b = polyFromRoots(zeros);
  const std::vector<Complex> a = polyFromRoots(poles);
  double coeffs[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < b.size(); ++i) coeffs[3 - b.size() + i] = b[i].real();
  for (std::size_t i = 0; i < a.size(); ++i) coeffs[6 - a.size() + i] = a[i].real();
  assert(coeffs[3] == 1.0);
  return SosSection{coeffs[0], coeffs[1], coeffs[2], coeffs[4], coeffs[5]};
}

}  // namespace

Sos zpkToSos(const Zpk& zpk) {
  std::vector<Complex> z = zpk.zeros;
  std::vector<Complex> p = zpk.poles;
  if (z.empty() && p.empty()) return Sos{{SosSection{zpk.gain, 0.0, 0.0, 0.0, 0.0}}};
  // Same number of poles and zeros (extra ones at the origin), and an even count for 'nearest'.
  while (p.size() < z.size()) p.emplace_back(0.0, 0.0);
  while (z.size() < p.size()) z.emplace_back(0.0, 0.0);
  const std::size_t n_sections = (p.size() + 1) / 2;
  if (p.size() % 2 == 1) {
    p.emplace_back(0.0, 0.0);
    z.emplace_back(0.0, 0.0);
  }
  z = conjugatePairsThenReals(std::move(z));
  p = conjugatePairsThenReals(std::move(p));

  Sos sos;
  sos.sections.resize(n_sections);
  for (std::size_t k = n_sections; k-- > 0;) {
    const Complex p1 = takeAt(p, indexOfWorst(p, allIndices(p.size())));
    SosSection& section = sos.sections[k];
    if (isReal(p1) && countReal(p) == 0) {
      // The last real pole: a first-order section (padded with a pole and zero at 0).
      const Complex z1 = takeAt(z, nearestIndex(z, p1, Which::kReal));
      section = sectionFrom({z1, 0.0}, {p1, 0.0});
    } else if (p.size() + 1 == z.size() && !isReal(p1) && countReal(p) == 1 &&
               countReal(z) == 1) {
      // One real pole and one real zero must stay together: take a complex zero.
      const Complex z1 = takeAt(z, nearestIndex(z, p1, Which::kComplex));
      section = sectionFrom({z1, std::conj(z1)}, {p1, std::conj(p1)});
    } else {
      Complex p2;
      if (isReal(p1)) {
        std::vector<std::size_t> real_indices;
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (isReal(p[i])) real_indices.push_back(i);
        }
        p2 = takeAt(p, indexOfWorst(p, real_indices));
      } else {
        p2 = std::conj(p1);
      }
      if (z.empty()) {
        section = sectionFrom({}, {p1, p2});
      } else {
        const Complex z1 = takeAt(z, nearestIndex(z, p1, Which::kAny));
        if (!isReal(z1)) {
          section = sectionFrom({z1, std::conj(z1)}, {p1, p2});
        } else if (!z.empty()) {
          const Complex z2 = takeAt(z, nearestIndex(z, p1, Which::kReal));
          section = sectionFrom({z1, z2}, {p1, p2});
        } else {
          section = sectionFrom({z1}, {p1, p2});
        }
      }
    }
  }
  assert(p.empty() && z.empty());
  SosSection& first = sos.sections.front();
  first.b0 *= zpk.gain;
  first.b1 *= zpk.gain;
  first.b2 *= zpk.gain;
  return sos;
}

}  // namespace geste::dsp
