// The incremental sliding-window readout equals a from-scratch weighted ridge solve
// (Householder QR on the stacked problem) at every step, in both regimes (dual:
// N_b < F, primal: N_b >= F), with and without forgetting.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "ridge_reference.hpp"
#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/sliding_ridge.hpp"

namespace tf::esn {
namespace {

struct Stream {
  std::vector<Eigen::VectorXd> features;
  std::vector<Eigen::VectorXd> labels;
};

/// Real reservoir features (correlated tanh states plus the bias) driven by a smooth
/// random input, with labels that are a noisy nonlinear function of the input.
Stream make_stream(int layers, int units, int steps, std::uint64_t seed) {
  ReservoirConfig rc;
  rc.layer_count = layers;
  rc.units_per_layer = units;
  rc.seed = seed;
  DeepReservoir reservoir(rc);
  std::mt19937_64 rng(seed + 100);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(rc.input_count);
  Stream s;
  for (int k = 0; k < steps; ++k) {
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      u(i) = 0.9 * u(i) + 0.3 * normal(rng);
    }
    reservoir.update(u);
    s.features.push_back(reservoir.features());
    Eigen::VectorXd y(6);
    for (int o = 0; o < 6; ++o) {
      y(o) = std::sin(u(o) + 0.1 * o) * (o + 1) + 0.05 * normal(rng);
    }
    s.labels.push_back(y);
  }
  return s;
}

struct Case {
  const char* name;
  int layers;
  int units;
  int window;
  double beta;
  RidgeFormChoice form;
  RidgeForm expected_form;
};

void expect_matches_reference(const Case& c, int steps) {
  SCOPED_TRACE(c.name);
  const Stream s = make_stream(c.layers, c.units, steps, 7);
  ReadoutConfig config;
  config.window_samples = c.window;
  config.forgetting_factor = c.beta;
  config.form = c.form;
  const int f = c.layers * c.units + 1;
  SlidingRidge ridge(f, 6, config);
  ASSERT_EQ(ridge.form(), c.expected_form);

  double worst = 0.0;
  int trained = 0;
  for (int k = 0; k < steps; ++k) {
    ridge.push(s.features[static_cast<std::size_t>(k)], s.labels[static_cast<std::size_t>(k)],
               static_cast<std::uint64_t>(k));
    const int n = std::min(k + 1, c.window);
    ASSERT_EQ(ridge.ready(), n == c.window) << "k = " << k;
    if (!ridge.ready()) {
      EXPECT_FALSE(ridge.train().solved);
      continue;
    }
    const TrainReport& report = ridge.train();
    ASSERT_TRUE(report.solved);
    ++trained;
    EXPECT_EQ(report.samples, n);
    EXPECT_EQ(report.trained_through_step, static_cast<std::uint64_t>(k));
    // Reference over the last n samples, oldest first, weight beta^age.
    Eigen::MatrixXd X(f, n);
    Eigen::MatrixXd Y(6, n);
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) {
      const int idx = k - n + 1 + i;
      X.col(i) = s.features[static_cast<std::size_t>(idx)];
      Y.col(i) = s.labels[static_cast<std::size_t>(idx)];
      w(i) = std::pow(c.beta, n - 1 - i);
    }
    const ReadoutMatrix expected = test::ridge_by_qr(X, Y, w, config.ridge_lambda);
    const double err = test::relative_error(ridge.weights(), expected);
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-9) << "step " << k;
    // Residual RMS over the window (unweighted) with the reference weights.
    const Eigen::MatrixXd r = expected * X - Y;
    EXPECT_NEAR(report.residual_rms, std::sqrt(r.squaredNorm() / (6.0 * n)), 1e-9 * (1.0 + report.residual_rms));
    for (int o = 0; o < 6; ++o) {
      EXPECT_NEAR(report.residual_rms_per_output(o), std::sqrt(r.row(o).squaredNorm() / n), 1e-9);
    }
  }
  EXPECT_EQ(trained, steps - c.window + 1);
  ::testing::Test::RecordProperty(std::string(c.name) + "_worst_relative_error", std::to_string(worst));
}

TEST(SlidingRidge, DualFormMatchesFromScratchSolve) {
  // Table 5.1 reservoir (F = 101) with the thesis window N_b = 20 < F.
  expect_matches_reference({"dual", 5, 20, 20, 1.0, RidgeFormChoice::kAuto, RidgeForm::kDual}, 400);
}

TEST(SlidingRidge, DualFormWithForgettingMatchesFromScratchSolve) {
  expect_matches_reference({"dual_forgetting", 5, 20, 20, 0.95, RidgeFormChoice::kAuto, RidgeForm::kDual}, 400);
}

TEST(SlidingRidge, PrimalFormMatchesFromScratchSolve) {
  // F = 41 <= N_b = 120; many pushes so the rank-one adds/removes and the periodic
  // rebuild are both exercised.
  expect_matches_reference({"primal", 2, 20, 120, 1.0, RidgeFormChoice::kAuto, RidgeForm::kPrimal}, 700);
}

TEST(SlidingRidge, PrimalFormWithForgettingMatchesFromScratchSolve) {
  expect_matches_reference({"primal_forgetting", 2, 20, 120, 0.97, RidgeFormChoice::kAuto, RidgeForm::kPrimal}, 700);
}

TEST(SlidingRidge, ForcedFormsAgreeInTheOtherRegime) {
  // The dual form where the primal would be chosen and vice versa: still exact.
  expect_matches_reference({"forced_dual", 2, 20, 60, 0.98, RidgeFormChoice::kDual, RidgeForm::kDual}, 200);
  expect_matches_reference({"forced_primal", 5, 20, 20, 0.98, RidgeFormChoice::kPrimal, RidgeForm::kPrimal}, 200);
}

TEST(SlidingRidge, PrimalWithoutRefreshStaysExactOverManyPushes) {
  // Without the periodic rebuild the rank-one adds/removes still stay far inside the
  // 1e-9 tolerance over thousands of pushes (the rebuild only bounds the drift).
  const Stream s = make_stream(1, 30, 3000, 11);
  ReadoutConfig config;
  config.window_samples = 50;
  config.forgetting_factor = 0.99;
  config.primal_refresh_period = 1000000000;
  SlidingRidge ridge(31, 6, config);
  ASSERT_EQ(ridge.form(), RidgeForm::kPrimal);
  for (int k = 0; k < 3000; ++k) {
    ridge.push(s.features[static_cast<std::size_t>(k)], s.labels[static_cast<std::size_t>(k)],
               static_cast<std::uint64_t>(k));
  }
  ASSERT_TRUE(ridge.train().solved);
  Eigen::MatrixXd X(31, 50);
  Eigen::MatrixXd Y(6, 50);
  Eigen::VectorXd w(50);
  for (int i = 0; i < 50; ++i) {
    X.col(i) = s.features[static_cast<std::size_t>(2950 + i)];
    Y.col(i) = s.labels[static_cast<std::size_t>(2950 + i)];
    w(i) = std::pow(0.99, 49 - i);
  }
  EXPECT_LE(test::relative_error(ridge.weights(), test::ridge_by_qr(X, Y, w, 0.1)), 1e-9);
}

TEST(SlidingRidge, LargeSystemsSpanningSeveralTilesAreExact) {
  // Systems of 550 (dual) and 601 (primal) unknowns: the blocked Cholesky runs over
  // several 256-row tiles, off-diagonal trailing updates and chunked panel solves.
  const Stream s = make_stream(3, 200, 700, 13);
  for (const int window : {550, 650}) {
    SCOPED_TRACE(window);
    ReadoutConfig config;
    config.window_samples = window;
    config.forgetting_factor = 0.995;
    SlidingRidge ridge(601, 6, config);
    EXPECT_EQ(ridge.form(), window < 601 ? RidgeForm::kDual : RidgeForm::kPrimal);
    for (int k = 0; k < 700; ++k) {
      ridge.push(s.features[static_cast<std::size_t>(k)], s.labels[static_cast<std::size_t>(k)],
                 static_cast<std::uint64_t>(k));
    }
    ASSERT_TRUE(ridge.train().solved);
    Eigen::MatrixXd X(601, window);
    Eigen::MatrixXd Y(6, window);
    Eigen::VectorXd w(window);
    for (int i = 0; i < window; ++i) {
      X.col(i) = s.features[static_cast<std::size_t>(700 - window + i)];
      Y.col(i) = s.labels[static_cast<std::size_t>(700 - window + i)];
      w(i) = std::pow(0.995, window - 1 - i);
    }
    EXPECT_LE(test::relative_error(ridge.weights(), test::ridge_by_qr(X, Y, w, 0.1)), 1e-9);
  }
}

TEST(SlidingRidge, TrainsWhileFillingWhenAllowed) {
  // min_train_samples < N_b: the dual system grows from 5 to 30 samples.
  const Stream s = make_stream(5, 20, 60, 3);
  ReadoutConfig config;
  config.window_samples = 30;
  config.min_train_samples = 5;
  SlidingRidge ridge(101, 6, config);
  for (int k = 0; k < 60; ++k) {
    ridge.push(s.features[static_cast<std::size_t>(k)], s.labels[static_cast<std::size_t>(k)],
               static_cast<std::uint64_t>(k));
    const int n = std::min(k + 1, 30);
    ASSERT_EQ(ridge.ready(), n >= 5);
    if (!ridge.ready()) {
      continue;
    }
    ASSERT_TRUE(ridge.train().solved);
    Eigen::MatrixXd X(101, n);
    Eigen::MatrixXd Y(6, n);
    for (int i = 0; i < n; ++i) {
      X.col(i) = s.features[static_cast<std::size_t>(k - n + 1 + i)];
      Y.col(i) = s.labels[static_cast<std::size_t>(k - n + 1 + i)];
    }
    ASSERT_LE(test::relative_error(ridge.weights(), test::ridge_by_qr(X, Y, Eigen::VectorXd::Ones(n), 0.1)), 1e-9)
        << "k = " << k;
  }
}

TEST(SlidingRidge, ConditionEstimateBracketsTheTrueValue) {
  for (const bool dual : {true, false}) {
    SCOPED_TRACE(dual ? "dual" : "primal");
    const int layers = dual ? 5 : 1;
    const int window = dual ? 20 : 80;
    const int f = layers * 20 + 1;
    const Stream s = make_stream(layers, 20, 100, 5);
    ReadoutConfig config;
    config.window_samples = window;
    config.condition_iterations = 30;
    SlidingRidge ridge(f, 6, config);
    for (int k = 0; k < 100; ++k) {
      ridge.push(s.features[static_cast<std::size_t>(k)], s.labels[static_cast<std::size_t>(k)],
                 static_cast<std::uint64_t>(k));
    }
    const TrainReport& report = ridge.train();
    ASSERT_TRUE(report.solved);
    Eigen::MatrixXd X(f, window);
    for (int i = 0; i < window; ++i) {
      X.col(i) = s.features[static_cast<std::size_t>(100 - window + i)];
    }
    const Eigen::MatrixXd system = dual ? Eigen::MatrixXd(X.transpose() * X + 0.1 * Eigen::MatrixXd::Identity(window, window))
                                        : Eigen::MatrixXd(X * X.transpose() + 0.1 * Eigen::MatrixXd::Identity(f, f));
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(system).eigenvalues();
    const double exact = eig.maxCoeff() / eig.minCoeff();
    // Rayleigh quotients approach from inside the spectrum: a lower bound, and with 30
    // iterations close to the true value.
    EXPECT_LE(report.condition_number, exact * (1.0 + 1e-9));
    EXPECT_GE(report.condition_number, 0.5 * exact);
    EXPECT_NEAR(report.largest_eigenvalue, eig.maxCoeff(), 1e-6 * eig.maxCoeff());
    EXPECT_GE(report.smallest_eigenvalue, 0.1 * (1.0 - 1e-12));  // >= lambda
  }
}

TEST(SlidingRidge, ConditionEstimateCanBeDisabled) {
  ReadoutConfig config;
  config.window_samples = 3;
  config.condition_iterations = 0;
  SlidingRidge ridge(4, 1, config);
  for (int k = 0; k < 3; ++k) {
    ridge.push(Eigen::Vector4d(1.0, k, k * k, 1.0), Eigen::VectorXd::Constant(1, k), static_cast<std::uint64_t>(k));
  }
  const TrainReport& report = ridge.train();
  ASSERT_TRUE(report.solved);
  EXPECT_TRUE(std::isnan(report.condition_number));
}

TEST(SlidingRidge, HandComputedOneFeatureCase) {
  // F = 1, N_y = 1, window 2 (primal since N_b >= F): w = sum(x y) / (sum(x^2) + lambda).
  ReadoutConfig config;
  config.window_samples = 2;
  config.ridge_lambda = 0.5;
  SlidingRidge ridge(1, 1, config);
  ASSERT_EQ(ridge.form(), RidgeForm::kPrimal);
  const auto v = [](double a) { return Eigen::VectorXd::Constant(1, a); };
  ridge.push(v(1.0), v(2.0), 0);
  ridge.push(v(2.0), v(3.0), 1);
  ASSERT_TRUE(ridge.train().solved);
  EXPECT_NEAR(ridge.weights()(0, 0), (2.0 + 6.0) / (1.0 + 4.0 + 0.5), 1e-15);
  ridge.push(v(3.0), v(-1.0), 2);  // evicts (1, 2)
  ASSERT_TRUE(ridge.train().solved);
  EXPECT_NEAR(ridge.weights()(0, 0), (6.0 - 3.0) / (4.0 + 9.0 + 0.5), 1e-15);
}

TEST(SlidingRidge, ClearEmptiesTheWindow) {
  ReadoutConfig config;
  config.window_samples = 2;
  SlidingRidge ridge(3, 2, config);
  ridge.push(Eigen::Vector3d(1, 2, 3), Eigen::Vector2d(1, 1), 0);
  ridge.push(Eigen::Vector3d(1, 0, 3), Eigen::Vector2d(1, 2), 1);
  ASSERT_TRUE(ridge.train().solved);
  EXPECT_GT(ridge.weights().norm(), 0.0);
  ridge.clear();
  EXPECT_EQ(ridge.window().size(), 0);
  EXPECT_FALSE(ridge.ready());
  EXPECT_EQ(ridge.weights().norm(), 0.0);
}

TEST(SlidingRidge, RejectsWrongSizes) {
  ReadoutConfig config;
  SlidingRidge ridge(3, 2, config);
  EXPECT_THROW(ridge.push(Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 1), 0), std::invalid_argument);
  EXPECT_THROW(ridge.push(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 1, 1), 0), std::invalid_argument);
  EXPECT_THROW(SlidingRidge(3, kMaxOutputs + 1, config), std::invalid_argument);
}

TEST(SampleWindow, AgesAndEviction) {
  SampleWindow window(1, 1, 3);
  const auto v = [](double a) { return Eigen::VectorXd::Constant(1, a); };
  EXPECT_EQ(window.push(v(0), v(0), 10), 0);
  EXPECT_EQ(window.push(v(1), v(1), 11), 1);
  EXPECT_EQ(window.age(0), 1);
  EXPECT_EQ(window.age(1), 0);
  EXPECT_EQ(window.push(v(2), v(2), 12), 2);
  EXPECT_TRUE(window.full());
  EXPECT_EQ(window.next_slot(), 0);
  EXPECT_EQ(window.push(v(3), v(3), 13), 0);  // overwrites the oldest (step 10)
  EXPECT_EQ(window.age(0), 0);
  EXPECT_EQ(window.age(1), 2);
  EXPECT_EQ(window.slot_of_age(2), 1);
  EXPECT_EQ(window.newest_step(), 13u);
  EXPECT_EQ(window.features()(0, 0), 3.0);
  EXPECT_EQ(window.size(), 3);
}

}  // namespace
}  // namespace tf::esn
