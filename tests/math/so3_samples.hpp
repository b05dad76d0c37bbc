#pragma once
// Seeded rotation-vector samples for the SO(3) property tests. The sample set mixes
// generic angles with the numerically hard regimes: exactly 0, tiny angles (series
// branches), angles within 1e-9 of pi (log axis recovery) and exactly pi.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace tf::math::test {

struct RotationSample {
  Eigen::Vector3d phi_rad;  // |phi_rad| in [0, pi]
};

inline Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(n(rng), n(rng), n(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// Draws `count` rotation vectors: 40 % uniform angle in [0, pi), 20 % log-uniform in
/// [1e-12, 1e-1] (near 0), 30 % pi - delta with delta log-uniform in [1e-15, 1e-9]
/// (near pi), 5 % exactly 0 and 5 % exactly pi. Axes are uniform on the sphere,
/// plus a few coordinate axes to hit sparse matrices.
inline std::vector<RotationSample> rotation_samples(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<RotationSample> out;
  out.reserve(count);
  constexpr double pi = std::numbers::pi;
  for (std::size_t k = 0; k < count; ++k) {
    Eigen::Vector3d axis = random_unit_vector(rng);
    if (k % 97 == 0) {
      axis = Eigen::Vector3d::Unit(static_cast<Eigen::Index>(k % 3));
      if (k % 2 == 1) axis = -axis;
    }
    const double r = u01(rng);
    double angle = 0.0;
    if (r < 0.40) {
      angle = pi * u01(rng);
    } else if (r < 0.60) {
      angle = std::pow(10.0, -12.0 + 11.0 * u01(rng));
    } else if (r < 0.90) {
      angle = pi - std::pow(10.0, -15.0 + 6.0 * u01(rng));
    } else if (r < 0.95) {
      angle = 0.0;
    } else {
      angle = pi;
    }
    out.push_back({angle * axis});
  }
  return out;
}

inline constexpr std::size_t kSampleCount = 20000;

}  // namespace tf::math::test
