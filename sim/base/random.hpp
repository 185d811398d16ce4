// Counter-based random numbers: a draw is a pure function of (seed, robot, purpose, counter), so
// adding a robot never changes another robot's noise and no draw depends on thread or order.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace swarmbox {

enum class RandomPurpose : std::uint64_t {
  sensor_noise = 1,
  layout = 2,
  sweep_seed = 3,
  range_noise = 4,    ///< noise.range_std: counter (step << 32) | neighbour
  bearing_noise = 5,  ///< noise.bearing_std: counter (step << 32) | neighbour
  heading_noise = 6,  ///< noise.heading_std: counter step
  wheel_noise = 7,    ///< noise.wheel_std: counter 2 step (left wheel), 2 step + 1 (right)
  comm_dropout = 8,   ///< comm.dropout: counter (step << 32) | neighbour
  /// obstacles.<k>.generate: the `robot` slot holds the entry index k, counter = draw number
  /// (sim/scenario/obstacle_field.hpp), so a field never shifts any other draw.
  obstacle_field = 9,
};

/// SplitMix64 finaliser: a good 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t random_bits(std::uint64_t seed, std::uint64_t robot, RandomPurpose purpose,
                                    std::uint64_t counter) {
  return mix64(mix64(mix64(mix64(seed) ^ robot) ^ static_cast<std::uint64_t>(purpose)) ^ counter);
}

/// Uniform in (0, 1).
constexpr double random_uniform(std::uint64_t seed, std::uint64_t robot, RandomPurpose purpose,
                                std::uint64_t counter) {
  return (static_cast<double>(random_bits(seed, robot, purpose, counter) >> 11) + 0.5) *
         (1.0 / 9007199254740992.0);
}

/// Standard normal (Box-Muller on two counter draws).
inline double random_gaussian(std::uint64_t seed, std::uint64_t robot, RandomPurpose purpose,
                              std::uint64_t counter) {
  const double u1 = random_uniform(seed, robot, purpose, 2 * counter);
  const double u2 = random_uniform(seed, robot, purpose, 2 * counter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace swarmbox
