#pragma once
// The simulator's random numbers: std::mt19937_64 (its output sequence is fixed by the C++
// standard) seeded through std::seed_seq (also fixed), with our own uniform and Gaussian
// transforms. std::uniform_real_distribution / std::normal_distribution were rejected: their
// algorithms are left to the library, so libstdc++ and libc++ would give different sessions
// for the same --seed.
//
// Each consumer (device calibration, scenario layout, noise) draws from its own stream, so
// switching the noise off does not change the trajectory, and the device drawn from
// --device-seed does not depend on the scenario.

#include <cstdint>
#include <random>

namespace geste::sim {

enum class RngStream : std::uint64_t {
  kDevice = 1,    // per-session calibration truth (O, S, K, b)
  kScenario = 2,  // trajectory layout: wander phases, push directions, tremor, disturbances
  kNoise = 3,     // output noise: Vcc, accelerometer, magnetometer
  kGyro = 4,      // the gyroscope's noise and bias random walk (gyroscope.h)
};

class Rng {
 public:
  Rng(std::uint64_t seed, RngStream stream);

  double uniform01();                       // [0, 1), 53 random bits
  double uniform(double lo, double hi);     // [lo, hi)
  double normal();                          // standard Gaussian (Box-Muller, both halves used)
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // +1 or -1 with equal probability.
  double sign() { return uniform01() < 0.5 ? -1.0 : 1.0; }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace geste::sim
