// ESP index (5.13): ~0 for a contracting reservoir, clearly positive for one that keeps
// its initial state, and equal to a hand evaluation of (5.13) on a one-unit reservoir.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tf/esn/esp_index.hpp"

namespace tf::esn {
namespace {

Eigen::MatrixXd random_inputs(int rows, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd u(rows, steps);
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < rows; ++i) {
      u(i, k) = uniform(rng);
    }
  }
  return u;
}

TEST(EspIndex, ContractingReservoirForgetsItsInitialState) {
  ReservoirConfig config;  // Table 5.1 sizes
  config.spectral_radius = 0.5;
  config.inter_layer_scaling = 0.3;
  config.seed = 3;
  const DeepReservoir reservoir(config);
  EspOptions options;
  options.initial_conditions = 20;
  options.washout_steps = 200;
  const EspReport report = esp_index(reservoir, random_inputs(10, 400, 1), options);
  ASSERT_EQ(report.index_per_layer.size(), 5u);
  for (int l = 0; l < 5; ++l) {
    EXPECT_LT(report.index_per_layer[static_cast<std::size_t>(l)], 1e-12) << "layer " << l;
    EXPECT_NEAR(report.spectral_radius_per_layer[static_cast<std::size_t>(l)], 0.5, 1e-9);
  }
  EXPECT_EQ(report.steps, 400);
  EXPECT_EQ(report.washout_steps, 200);
}

TEST(EspIndex, Table51ReservoirSatisfiesTheEsp) {
  // The thesis network itself, with its own washout of 5 over a long run: the index
  // falls as the run gets longer (transients are averaged away).
  const DeepReservoir reservoir{ReservoirConfig{}};
  const Eigen::MatrixXd u = random_inputs(10, 2000, 2);
  const EspReport short_run = esp_index(reservoir, u.leftCols(100));
  const EspReport long_run = esp_index(reservoir, u);
  for (std::size_t l = 0; l < 5; ++l) {
    EXPECT_LT(long_run.index_per_layer[l], short_run.index_per_layer[l]);
    EXPECT_LT(long_run.index_per_layer[l], 0.05);
  }
}

TEST(EspIndex, ExpandingReservoirKeepsItsInitialState) {
  // rho = 3 with zero input: zero is a fixed point, random states settle elsewhere.
  ReservoirConfig config;
  config.layer_count = 2;
  config.spectral_radius = 3.0;
  config.seed = 4;
  const DeepReservoir reservoir(config);
  const EspReport report = esp_index(reservoir, Eigen::MatrixXd::Zero(10, 300));
  for (const double index : report.index_per_layer) {
    EXPECT_GT(index, 0.5);
  }
}

TEST(EspIndex, MatchesAHandEvaluationOnOneUnit) {
  ReservoirConfig config;
  config.input_count = 1;
  config.units_per_layer = 1;
  config.layer_count = 1;
  config.washout_steps = 3;
  config.spectral_radius = 0.95;
  const DeepReservoir reservoir(config);
  const double w_in = reservoir.input_weights()(0, 0);
  const double w = reservoir.recurrent_weights(0)(0, 0);
  const Eigen::MatrixXd u = random_inputs(1, 12, 8);
  EspOptions options;
  options.initial_conditions = 4;
  options.seed = 77;
  options.initial_state_amplitude = 0.8;
  const EspReport report = esp_index(reservoir, u, options);

  // Same draws as the library: mt19937_64(seed), top 53 bits -> [0, 1) -> [-a, a].
  std::mt19937_64 rng(77);
  double expected = 0.0;
  for (int j = 0; j < 4; ++j) {
    double x0 = 0.0;
    double xj = 0.8 * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
    double sum = 0.0;
    for (int k = 1; k <= 12; ++k) {
      x0 = std::tanh(w_in * u(0, k - 1) + w * x0);
      xj = std::tanh(w_in * u(0, k - 1) + w * xj);
      if (k > 3) {
        sum += std::abs(x0 - xj);
      }
    }
    expected += sum / (12 - 3);
  }
  expected /= 4;
  ASSERT_EQ(report.index_per_layer.size(), 1u);
  EXPECT_NEAR(report.index_per_layer[0], expected, 1e-15);
  EXPECT_GT(expected, 1e-6);
}

TEST(EspIndex, RejectsBadArguments) {
  const DeepReservoir reservoir{ReservoirConfig{}};
  EXPECT_THROW(esp_index(reservoir, Eigen::MatrixXd::Zero(9, 50)), std::invalid_argument);
  EXPECT_THROW(esp_index(reservoir, Eigen::MatrixXd::Zero(10, 5)), std::invalid_argument);  // N <= N_w
  EspOptions options;
  options.initial_conditions = 0;
  EXPECT_THROW(esp_index(reservoir, Eigen::MatrixXd::Zero(10, 50), options), std::invalid_argument);
}

}  // namespace
}  // namespace tf::esn
