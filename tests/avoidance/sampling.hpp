#pragma once
// Random numbers and directions of the execution-error tests' Monte Carlo and brute force: the
// same numbers on every standard library (std::normal_distribution is not specified).
#include <cmath>
#include <random>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid::test {

/// A uniform double in [0, 1) from 53 bits.
inline double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// A standard normal by Box-Muller.
inline double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng), u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * constants::pi * u2);
}

/// The Fibonacci sphere: direction i of n nearly uniform unit vectors (golden-angle spiral).
inline Vector3d fibonacci_direction(int i, int n) {
  const double z = 1.0 - (2.0 * i + 1.0) / n;
  const double r = std::sqrt(1.0 - z * z);
  const double phi = i * constants::pi * (3.0 - std::sqrt(5.0));
  return Vector3d(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace cavoid::test
