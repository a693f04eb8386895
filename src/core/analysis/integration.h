#pragma once
// Cumulative integration of sampled signals (acceleration → velocity → position, power → work).
// Every output has the input's length: out[0] = initial, out[i] = initial + ∫ from t0 to ti
// (scipy.integrate.cumulative_trapezoid(y, dx=dt, initial=0) + initial, which keeps the
// samples aligned with the time base instead of dropping the first).
//
// Simpson, cumulative: composite Simpson's 1/3 rule needs an even number of intervals, so a
// cumulative value at an odd index needs something else. The variant used here keeps every
// cumulative value exact for polynomials of degree ≤ 3 (what Simpson's rule promises):
//   - even i:  composite 1/3 rule over [t0, ti] (a running sum, h/3 (f0 + 4f1 + 2f2 + … + fi));
//   - odd i ≥ 3: composite 1/3 rule over [t0, t(i−3)], then Simpson's 3/8 rule over the last
//     three intervals, 3h/8 (f(i−3) + 3f(i−2) + 3f(i−1) + fi);
//   - i = 1: the integral over the first interval of the cubic through f0..f3,
//     h/24 (9f0 + 19f1 − 5f2 + f3) (with only 3 samples, the parabola's h/12 (5f0 + 8f1 − f2),
//     exact to degree 2; with 2 samples, the trapezoid).
// Rejected: integrating the parabola through three samples over each single interval
// (scipy ≥ 1.12's cumulative_simpson, not in Debian's scipy 1.10), which is exact only to
// degree 2 at odd indices; and the average of the "first"/"last" 3/8 placements (scipy's old
// even='avg'), which needs both ends and is not cumulative.
// Simpson is for uniform sampling only; irregular times use the trapezoid.

#include <span>
#include <string_view>
#include <vector>

#include "core/common/math_types.h"
#include "core/common/result.h"

namespace geste::analysis {

enum class IntegrationRule { kTrapezoid, kSimpson };

std::string_view integrationRuleName(IntegrationRule rule);  // "trapezoid" | "simpson"
Result<IntegrationRule> parseIntegrationRule(std::string_view name);  // usage Error otherwise

// Uniform step dt_s > 0 [s] (asserted: a non-positive step is a programming error).
std::vector<double> cumulativeTrapezoid(std::span<const double> y, double dt_s,
                                        double initial = 0.0);
std::vector<double> cumulativeSimpson(std::span<const double> y, double dt_s,
                                      double initial = 0.0);
std::vector<double> cumulativeIntegral(std::span<const double> y, double dt_s,
                                       IntegrationRule rule, double initial = 0.0);
// Per component of a 3-vector series.
std::vector<Vec3> cumulativeIntegral(std::span<const Vec3> y, double dt_s, IntegrationRule rule,
                                     const Vec3& initial = Vec3::Zero());

// Irregular sampling: the trapezoid on each interval. `times_s` as long as `y` and
// non-decreasing (an Error otherwise).
Result<std::vector<double>> cumulativeTrapezoid(std::span<const double> y,
                                                std::span<const double> times_s,
                                                double initial = 0.0);

}  // namespace geste::analysis
