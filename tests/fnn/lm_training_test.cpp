// Levenberg-Marquardt training: fits a known smooth map to tolerance on points it never
// saw, stops early on pure noise (validation error rising), and splits as dividerand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/predictor.hpp"

namespace tf::fnn {
namespace {

Eigen::Vector2d truth(double a, double b) { return {std::sin(a) * std::cos(b), 0.5 * a * a - b}; }

TEST(RandomSplit, SeventyFifteenFifteenAndAPermutation) {
  TrainingOptions o;
  const Split s = random_split(1000, o);
  EXPECT_EQ(s.train.size(), 700u);
  EXPECT_EQ(s.validation.size(), 150u);
  EXPECT_EQ(s.test.size(), 150u);
  std::set<std::size_t> all(s.train.begin(), s.train.end());
  all.insert(s.validation.begin(), s.validation.end());
  all.insert(s.test.begin(), s.test.end());
  EXPECT_EQ(all.size(), 1000u);
  // Seeded: same seed same split, another seed another one.
  EXPECT_EQ(random_split(1000, o).train, s.train);
  o.seed = 2;
  EXPECT_NE(random_split(1000, o).train, s.train);
}

TEST(TrainingOptions, ValidateNamesTheField) {
  TrainingOptions o;
  o.validation_fraction = 0.5;  // sum 1.35
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("validation_fraction"), std::string::npos) << e.what();
  }
}

TEST(LevenbergMarquardt, FitsASmoothFunctionOnUnseenPoints) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const int n = 600;
  Eigen::MatrixXd x(2, n), t(2, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = u(rng);
    x(1, i) = u(rng);
    t.col(i) = truth(x(0, i), x(1, i));
  }
  const CascadeTopology topology{2, 2, 8, 2};
  TrainingOptions o;
  o.max_epochs = 300;
  o.seed = 5;
  const TrainedNetwork net = train_levenberg_marquardt(topology, x, t, o);
  EXPECT_GT(net.report.epochs.size(), 5u);
  // The training MSE fell by orders of magnitude from the initial weights.
  EXPECT_LT(net.report.epochs[static_cast<std::size_t>(net.report.best_epoch)].train_mse,
            1e-3 * net.report.epochs.front().train_mse);

  FnnModel model{topology, {"a", "b"}, {"f", "g"}, net.input_scaler, net.output_scaler, net.parameters, ""};
  Predictor predictor(model);
  // A grid inside the training range, independent of the random samples.
  double sum_sq = 0.0;
  int count = 0;
  Eigen::VectorXd y(2);
  for (double a = -1.9; a <= 1.9; a += 0.1) {
    for (double b = -1.9; b <= 1.9; b += 0.1) {
      predictor.predict(Eigen::Vector2d(a, b), y);
      sum_sq += (y - truth(a, b)).squaredNorm();
      count += 2;
    }
  }
  const double rms = std::sqrt(sum_sq / count);
  EXPECT_LT(rms, 0.02) << "stop: " << net.report.stop_reason << " after " << net.report.epochs.size() << " epochs";
}

TEST(LevenbergMarquardt, EarlyStoppingTriggersOnNoise) {
  // Targets independent of the inputs: whatever the net learns on the training part is
  // overfitting, and the validation error rises.
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 200;
  Eigen::MatrixXd x(3, n), t(1, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) x(j, i) = u(rng);
    t(0, i) = noise(rng);
  }
  const CascadeTopology topology{3, 2, 10, 1};
  TrainingOptions o;
  o.max_epochs = 500;
  const TrainedNetwork net = train_levenberg_marquardt(topology, x, t, o);
  const auto& e = net.report.epochs;
  EXPECT_EQ(net.report.stop_reason, "validation stop");
  ASSERT_GE(e.size(), 7u);
  EXPECT_LT(e.size(), 500u);
  // The last 6 epochs are all worse than the best, and the best one is what we got.
  const auto best = static_cast<std::size_t>(net.report.best_epoch);
  EXPECT_EQ(best + 6 + 1, e.size());
  for (std::size_t i = best + 1; i < e.size(); ++i) EXPECT_GT(e[i].validation_mse, e[best].validation_mse);
  // The training error kept falling after the best validation epoch: overfitting.
  EXPECT_LT(e.back().train_mse, e[best].train_mse);
  // The returned parameters are the best epoch's: recompute its validation MSE.
  Eigen::MatrixXd xn(3, n), tn(1, n);
  for (int i = 0; i < n; ++i) {
    net.input_scaler.apply(x.col(i), xn.col(i));
    net.output_scaler.apply(t.col(i), tn.col(i));
  }
  const Split split = random_split(static_cast<std::size_t>(n), o);
  EXPECT_NEAR(normalised_mse(topology, net.parameters, xn, tn, split.validation), e[best].validation_mse, 1e-12);
}

TEST(LevenbergMarquardt, RefusesMismatchedData) {
  const CascadeTopology topology{2, 1, 3, 1};
  EXPECT_THROW(train_levenberg_marquardt(topology, Eigen::MatrixXd::Zero(3, 50), Eigen::MatrixXd::Zero(1, 50), {}),
               std::invalid_argument);
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(2, 50);
  x(1, 7) = std::nan("");
  EXPECT_THROW(train_levenberg_marquardt(topology, x, Eigen::MatrixXd::Zero(1, 50), {}), std::invalid_argument);
}

}  // namespace
}  // namespace tf::fnn
