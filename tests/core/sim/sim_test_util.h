#pragma once
// Shared by the simulator tests: options for an ideal chain and small statistics.

#include <cmath>
#include <vector>

#include "core/sim/simulator.h"

namespace geste::sim::test {

// No bandwidth, no noise, no quantization, no clipping: the voltages are Eq. 3 exactly.
inline ScenarioOptions idealOptions(Scenario scenario) {
  ScenarioOptions o;
  o.scenario = scenario;
  o.chain.bandwidth = false;
  o.chain.noise = false;
  o.chain.quantize = false;
  o.chain.clip_to_supply = false;
  return o;
}

inline SimulatedSession run(const ScenarioOptions& o) {
  auto r = simulate(o);
  if (!r) {
    ADD_FAILURE() << r.error().toString();
    return {};
  }
  return std::move(*r);
}

inline double mean(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = v.size();
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return s / static_cast<double>(to - from);
}

inline double stddev(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = v.size();
  const double m = mean(v, from, to);
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += (v[i] - m) * (v[i] - m);
  return std::sqrt(s / static_cast<double>(to - from - 1));
}

inline Vec3 channels3(const Session& s, const char* a, const char* b, const char* c,
                      std::size_t i) {
  return Vec3(s.find(a)->values[i], s.find(b)->values[i], s.find(c)->values[i]);
}

}  // namespace geste::sim::test
