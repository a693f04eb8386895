#include "core/analysis/integration.h"

#include <cassert>
#include <cmath>
#include <string>

namespace geste::analysis {
namespace {

// The rules are linear in the samples, so one template serves scalars and 3-vectors. `T` is
// double or Vec3; the expressions are evaluated into T at once (no Eigen expression is kept).
template <typename T>
std::vector<T> trapezoidImpl(std::span<const T> y, double h, const T& initial) {
  std::vector<T> out(y.size());
  if (y.empty()) return out;
  out[0] = initial;
  for (std::size_t i = 1; i < y.size(); ++i) {
    out[i] = T(out[i - 1] + (0.5 * h) * (y[i - 1] + y[i]));
  }
  return out;
}

template <typename T>
std::vector<T> simpsonImpl(std::span<const T> y, double h, const T& initial) {
  const std::size_t n = y.size();
  if (n < 3) return trapezoidImpl(y, h, initial);
  std::vector<T> out(n);
  out[0] = initial;
  if (n == 3) {
    out[1] = T(initial + (h / 12.0) * (5.0 * y[0] + 8.0 * y[1] - y[2]));
    out[2] = T(initial + (h / 3.0) * (y[0] + 4.0 * y[1] + y[2]));
    return out;
  }
  out[1] = T(initial + (h / 24.0) * (9.0 * y[0] + 19.0 * y[1] - 5.0 * y[2] + y[3]));
  // Even indices: the running composite 1/3 rule; odd ones branch off it with a 3/8 tail.
  for (std::size_t i = 2; i < n; i += 2) {
    out[i] = T(out[i - 2] + (h / 3.0) * (y[i - 2] + 4.0 * y[i - 1] + y[i]));
  }
  for (std::size_t i = 3; i < n; i += 2) {
    out[i] = T(out[i - 3] +
               (3.0 * h / 8.0) * (y[i - 3] + 3.0 * y[i - 2] + 3.0 * y[i - 1] + y[i]));
  }
  return out;
}

}  // namespace

std::string_view integrationRuleName(IntegrationRule rule) {
  return rule == IntegrationRule::kSimpson ? "simpson" : "trapezoid";
}

Result<IntegrationRule> parseIntegrationRule(std::string_view name) {
  if (name == "trapezoid") return IntegrationRule::kTrapezoid;
  if (name == "simpson") return IntegrationRule::kSimpson;
  return Error::usage("unknown integration rule '" + std::string(name) +
                      "'; expected trapezoid or simpson");
}

std::vector<double> cumulativeTrapezoid(std::span<const double> y, double dt_s, double initial) {
  assert(dt_s > 0.0 && std::isfinite(dt_s));
  return trapezoidImpl(y, dt_s, initial);
}

std::vector<double> cumulativeSimpson(std::span<const double> y, double dt_s, double initial) {
  assert(dt_s > 0.0 && std::isfinite(dt_s));
  return simpsonImpl(y, dt_s, initial);
}

std::vector<double> cumulativeIntegral(std::span<const double> y, double dt_s,
                                       IntegrationRule rule, double initial) {
  return rule == IntegrationRule::kSimpson ? cumulativeSimpson(y, dt_s, initial)
                                           : cumulativeTrapezoid(y, dt_s, initial);
}

std::vector<Vec3> cumulativeIntegral(std::span<const Vec3> y, double dt_s, IntegrationRule rule,
                                     const Vec3& initial) {
  assert(dt_s > 0.0 && std::isfinite(dt_s));
  return rule == IntegrationRule::kSimpson ? simpsonImpl(y, dt_s, initial)
                                           : trapezoidImpl(y, dt_s, initial);
}

Result<std::vector<double>> cumulativeTrapezoid(std::span<const double> y,
                                                std::span<const double> times_s,
                                                double initial) {
  if (times_s.size() != y.size()) {
    return Error::input("integration: " + std::to_string(times_s.size()) + " times for " +
                        std::to_string(y.size()) + " samples");
  }
  std::vector<double> out(y.size());
  if (y.empty()) return out;
  out[0] = initial;
  for (std::size_t i = 1; i < y.size(); ++i) {
    const double dt = times_s[i] - times_s[i - 1];
    if (!(dt >= 0.0)) {
      return Error::input("integration: the times decrease at sample " + std::to_string(i + 1));
    }
    out[i] = out[i - 1] + 0.5 * dt * (y[i - 1] + y[i]);
  }
  return out;
}

}  // namespace geste::analysis
