// The deep reservoir (5.2a): weight draws, spectral-radius scaling (5.4), determinism,
// and the update equation recomputed by hand from the exposed matrices.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "tf/esn/deep_reservoir.hpp"

namespace tf::esn {
namespace {

double radius_by_complex_schur(const Eigen::MatrixXd& m) {
  // Independent of the real EigenSolver the library uses: complex Schur decomposition.
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(m.cast<std::complex<double>>(), false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(DeepReservoir, Table51DefaultsGiveOneHundredOneFeatures) {
  const ReservoirConfig config;
  EXPECT_EQ(config.input_count, 10);
  EXPECT_EQ(config.units_per_layer, 20);
  EXPECT_EQ(config.layer_count, 5);
  EXPECT_EQ(config.spectral_radius, 0.9);
  EXPECT_EQ(config.leak_rate, 1.0);
  EXPECT_EQ(config.washout_steps, 5);
  const DeepReservoir reservoir(config);
  EXPECT_EQ(reservoir.feature_count(), 101);
  EXPECT_EQ(reservoir.features().size(), 101);
  EXPECT_EQ(reservoir.features()(100), 1.0);  // bias
  EXPECT_EQ(reservoir.features().head(100).norm(), 0.0);  // zero initial state
}

TEST(DeepReservoir, RecurrentMatricesHaveTheConfiguredSpectralRadius) {
  for (const double target : {0.9, 0.5, 1.2}) {
    for (const int units : {20, 100}) {
      ReservoirConfig config;
      config.units_per_layer = units;
      config.spectral_radius = target;
      config.seed = 17;
      const DeepReservoir reservoir(config);
      for (int l = 0; l < config.layer_count; ++l) {
        EXPECT_NEAR(reservoir.spectral_radius(l), target, 1e-9);
        EXPECT_NEAR(radius_by_complex_schur(reservoir.recurrent_weights(l)), target, 1e-9);
      }
    }
  }
}

TEST(DeepReservoir, InputAndInterLayerWeightsAreScaledUniformDraws) {
  ReservoirConfig config;
  config.units_per_layer = 60;
  config.input_scaling = 0.3;
  config.inter_layer_scaling = 2.0;
  const DeepReservoir reservoir(config);
  const Eigen::MatrixXd& w_in = reservoir.input_weights();
  ASSERT_EQ(w_in.rows(), 60);
  ASSERT_EQ(w_in.cols(), 10);
  EXPECT_LE(w_in.cwiseAbs().maxCoeff(), 0.3);
  EXPECT_GT(w_in.cwiseAbs().maxCoeff(), 0.29);  // fills the range
  EXPECT_NEAR(w_in.mean(), 0.0, 0.03);
  // U[-s, s] has variance s^2 / 3.
  EXPECT_NEAR(w_in.squaredNorm() / static_cast<double>(w_in.size()), 0.09 / 3.0, 0.004);
  for (int l = 1; l < config.layer_count; ++l) {
    const Eigen::MatrixXd& w_il = reservoir.inter_layer_weights(l);
    EXPECT_LE(w_il.cwiseAbs().maxCoeff(), 2.0);
    EXPECT_GT(w_il.cwiseAbs().maxCoeff(), 1.95);
    EXPECT_NEAR(w_il.squaredNorm() / static_cast<double>(w_il.size()), 4.0 / 3.0, 0.1);
  }
  EXPECT_THROW(reservoir.inter_layer_weights(0), std::invalid_argument);
  EXPECT_THROW(reservoir.recurrent_weights(5), std::invalid_argument);
}

TEST(DeepReservoir, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  ReservoirConfig config;
  config.seed = 1234;
  const DeepReservoir a(config);
  const DeepReservoir b(config);
  config.seed = 1235;
  const DeepReservoir c(config);
  EXPECT_EQ(a.input_weights(), b.input_weights());
  EXPECT_NE(a.input_weights(), c.input_weights());
  for (int l = 0; l < config.layer_count; ++l) {
    EXPECT_EQ(a.recurrent_weights(l), b.recurrent_weights(l));
    EXPECT_NE(a.recurrent_weights(l), c.recurrent_weights(l));
    if (l > 0) {
      EXPECT_EQ(a.inter_layer_weights(l), b.inter_layer_weights(l));
    }
  }
}

TEST(DeepReservoir, UpdateFollowsEquation52ByHand) {
  for (const double leak : {1.0, 0.3}) {
    SCOPED_TRACE(leak);
    ReservoirConfig config;
    config.layer_count = 3;
    config.units_per_layer = 7;
    config.leak_rate = leak;
    config.seed = 99;
    DeepReservoir reservoir(config);
    std::vector<Eigen::VectorXd> x(3, Eigen::VectorXd::Zero(7));
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd u(10);
      for (int i = 0; i < 10; ++i) {
        u(i) = std::sin(0.7 * k + i);
      }
      reservoir.update(u);
      for (int l = 0; l < 3; ++l) {
        const Eigen::VectorXd drive =
            l == 0 ? Eigen::VectorXd(reservoir.input_weights() * u)
                   : Eigen::VectorXd(reservoir.inter_layer_weights(l) * x[static_cast<std::size_t>(l - 1)]);
        const Eigen::VectorXd pre = drive + reservoir.recurrent_weights(l) * x[static_cast<std::size_t>(l)];
        x[static_cast<std::size_t>(l)] =
            (1.0 - leak) * x[static_cast<std::size_t>(l)] + leak * pre.array().tanh().matrix();
        EXPECT_LE((reservoir.layer_state(l) - x[static_cast<std::size_t>(l)]).cwiseAbs().maxCoeff(), 1e-14);
      }
    }
    EXPECT_EQ(reservoir.features()(21), 1.0);
    EXPECT_EQ(reservoir.features().segment(7, 7), reservoir.layer_state(1));
  }
}

TEST(DeepReservoir, InputNormalisationIsAppliedBeforeTheInputWeights) {
  ReservoirConfig plain;
  plain.seed = 5;
  ReservoirConfig normalised = plain;
  normalised.input_offset = Eigen::VectorXd::LinSpaced(10, -5.0, 5.0);
  normalised.input_scale = Eigen::VectorXd::LinSpaced(10, 0.1, 2.0);
  DeepReservoir a(plain);
  DeepReservoir b(normalised);
  // Same seed: same weights; different feature map: different fingerprint.
  EXPECT_EQ(a.input_weights(), b.input_weights());
  EXPECT_NE(a.fingerprint(), b.fingerprint());
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0 + k);
    a.update((u - normalised.input_offset).cwiseProduct(normalised.input_scale));
    b.update(u);
    EXPECT_LE((a.features() - b.features()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(DeepReservoir, ResetAndWashout) {
  ReservoirConfig config;
  config.washout_steps = 2;
  DeepReservoir reservoir(config);
  const Eigen::VectorXd u = Eigen::VectorXd::Ones(10);
  EXPECT_FALSE(reservoir.washed_out());
  reservoir.update(u);
  reservoir.update(u);
  EXPECT_FALSE(reservoir.washed_out());
  reservoir.update(u);
  EXPECT_TRUE(reservoir.washed_out());
  EXPECT_GT(reservoir.features().head(100).norm(), 0.0);
  reservoir.reset();
  EXPECT_EQ(reservoir.updates_since_reset(), 0u);
  EXPECT_EQ(reservoir.features().head(100).norm(), 0.0);
  EXPECT_EQ(reservoir.features()(100), 1.0);
  EXPECT_THROW(reservoir.update(Eigen::VectorXd::Ones(9)), std::invalid_argument);
}

TEST(DeepReservoir, SpectralRadiusHelperMatchesAKnownMatrix) {
  Eigen::Matrix2d rotation_like;
  rotation_like << 0.0, -2.0, 2.0, 0.0;  // eigenvalues +-2i
  EXPECT_NEAR(spectral_radius_of(rotation_like), 2.0, 1e-15);
  EXPECT_THROW(spectral_radius_of(Eigen::MatrixXd(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace tf::esn
