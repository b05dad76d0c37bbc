// ESP trajectories (Fig. 5.3): the same initial states as esp_index(), so the index they
// give is esp_index()'s; column 0 is the plain run from zero.
#include <gtest/gtest.h>

#include <random>

#include "tf/esn/esp_index.hpp"
#include "tf/esn/esp_trajectories.hpp"

namespace tf::esn {
namespace {

Eigen::MatrixXd inputs(int steps) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd u(10, steps);
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
  return u;
}

TEST(EspTrajectories, IndexEqualsEspIndexAndDistancesShrink) {
  for (const double rho : {0.5, 0.9}) {
    ReservoirConfig config;
    config.spectral_radius = rho;
    config.seed = 8;
    const DeepReservoir reservoir(config);
    EspOptions options;
    options.initial_conditions = 6;
    options.washout_steps = 20;
    const Eigen::MatrixXd u = inputs(150);
    const EspTrajectories t = esp_trajectories(reservoir, u, options, 3);
    const EspReport r = esp_index(reservoir, u, options);
    ASSERT_EQ(t.distance.size(), 5u);
    for (std::size_t l = 0; l < 5; ++l) {
      EXPECT_NEAR(t.report.index_per_layer[l], r.index_per_layer[l], 1e-12 * (1.0 + r.index_per_layer[l]));
      EXPECT_EQ(t.report.spectral_radius_per_layer[l], r.spectral_radius_per_layer[l]);
      EXPECT_EQ(t.unit_state[l].cols(), 7);
      // Contraction: the last distance is far below the first.
      EXPECT_LT(t.distance[l].row(149).maxCoeff(), 1e-3 * t.distance[l].row(0).maxCoeff()) << "rho " << rho;
    }
    DeepReservoir fresh = reservoir;
    fresh.reset();
    for (Eigen::Index k = 0; k < 150; ++k) {
      fresh.update(u.col(k));
      for (int l = 0; l < 5; ++l) EXPECT_EQ(t.unit_state[static_cast<std::size_t>(l)](k, 0), fresh.layer_state(l)(3));
    }
  }
}

TEST(EspTrajectories, BadUnitIsRefusedByName) {
  const DeepReservoir reservoir{ReservoirConfig{}};
  EXPECT_THROW((void)esp_trajectories(reservoir, inputs(20), EspOptions{}, 20), std::invalid_argument);
}

}  // namespace
}  // namespace tf::esn
