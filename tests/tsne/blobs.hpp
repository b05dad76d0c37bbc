#pragma once
// Test data with known structure: isotropic Gaussian blobs around well-separated centres.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace tf::tsne::testing {

struct Blobs {
  Eigen::MatrixXd rows;
  std::vector<int> label;
};

inline double standard_normal(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// `clusters` centres at separation * e_c (pairwise distance separation sqrt 2), each with
/// `per_cluster` points of standard deviation 1 per axis, in `dims` >= clusters dimensions.
inline Blobs make_blobs(int clusters, int per_cluster, int dims, double separation, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Blobs b;
  b.rows.resize(clusters * per_cluster, dims);
  for (int c = 0; c < clusters; ++c) {
    for (int k = 0; k < per_cluster; ++k) {
      const int i = c * per_cluster + k;
      for (int d = 0; d < dims; ++d) b.rows(i, d) = standard_normal(rng) + (d == c ? separation : 0.0);
      b.label.push_back(c);
    }
  }
  return b;
}

}  // namespace tf::tsne::testing
