// Unit tests of libs/pinn against analytic values: the (3.4) schedule, Algorithm 1's loss
// (including the thesis's own footnote example), CCE angles of a known covariance, the
// linearised model at hover, training progress and seeded reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tf/dynamics/presets.hpp"
#include "tf/pinn/annealing.hpp"
#include "tf/pinn/cce.hpp"
#include "tf/pinn/linearized_model.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/table_3_3.hpp"
#include "tf/pinn/trainer.hpp"

namespace tf::pinn {
namespace {

TEST(LambdaSchedule, ThesisFigure33Values) {
  LambdaSchedule s;  // (M, R, lambda_max, T) = (5, 0.5, 0.1, 300): period ceil(300/5) = 60
  EXPECT_DOUBLE_EQ(s.at(0), 0.1);
  EXPECT_DOUBLE_EQ(s.at(30), 0.1);                       // beta = 0.5 <= R
  EXPECT_NEAR(s.at(45), 0.5 * 0.1, 1e-15);               // beta = 0.75: (1 - 0.75) / 0.5
  EXPECT_NEAR(s.at(59), (1.0 / 60.0) / 0.5 * 0.1, 1e-15);  // end of the first cycle
  EXPECT_DOUBLE_EQ(s.at(60), 0.1);                       // second cycle restarts at lambda_max
  EXPECT_DOUBLE_EQ(s.at(299), s.at(59));
  s.epochs = 7;  // ceil(7/5) = 2: beta alternates 0, 0.5
  EXPECT_DOUBLE_EQ(s.at(1), 0.1);
  s.kind = LambdaSchedule::Kind::kConstant;
  EXPECT_DOUBLE_EQ(s.at(45), 0.1);
}

TEST(LambdaSchedule, ValidateNamesField) {
  LambdaSchedule s;
  s.hold_ratio = 1.0;
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LambdaSchedule.hold_ratio"), std::string::npos);
  }
}

TEST(LocalMonotonicityLoss, ThesisFootnoteExampleInTheSignLimit) {
  // Footnote 1 of Sec. 3.3.2: x = [1..5]; y1 = [1, -2, -3, 4, 5] -> 1.0, y2 = [1, 2, 3,
  // 1.9455, 2.5] -> 0.5. Those values are the sign limit (mean over the N_b - 1 pairs).
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const std::vector<double> y1 = {1, -2, -3, 4, 5};
  const std::vector<double> y2 = {1, 2, 3, 1.9455, 2.5};
  EXPECT_NEAR(local_monotonicity_loss(y1, x, 1e6), 1.0, 1e-9);
  EXPECT_NEAR(local_monotonicity_loss(y2, x, 1e6), 0.5, 1e-9);
}

TEST(LocalMonotonicityLoss, ZeroForMonotonePositiveForNonMonotone) {
  std::vector<double> n, monotone, wiggly;
  for (int i = 0; i < 64; ++i) {
    const double t = 0.1 * i;
    n.push_back(t);
    monotone.push_back(t * t * t + t);
    wiggly.push_back(std::sin(3.0 * t));
  }
  EXPECT_LT(local_monotonicity_loss(monotone, n, 1e4), 1e-9);
  EXPECT_GT(local_monotonicity_loss(wiggly, n, 1e4), 0.5);
  // Thesis sharpness s = 1 on equal steps d: every pair gives 1 - tanh(d)^2 exactly.
  std::vector<double> a = {0.0, 0.3, 0.6, 0.9};
  EXPECT_NEAR(local_monotonicity_loss(a, a, 1.0), 1.0 - std::pow(std::tanh(0.3), 2), 1e-12);
  std::vector<double> reversed = {0.9, 0.6, 0.3, 0.0};
  EXPECT_NEAR(local_monotonicity_loss(reversed, a, 1.0), 1.0 + std::pow(std::tanh(0.3), 2), 1e-12);
}

TEST(ConfidenceEllipse, AngleAndAxesOfAKnownCovariance) {
  // Sigma = R(30 deg) diag(4, 1) R^T: major axis at 30 deg, 3-sigma semi-axes 6 and 3.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const double a = 30.0 * std::numbers::pi / 180.0;
  std::vector<double> x, y;
  for (int i = 0; i < 200000; ++i) {
    const double u = 2.0 * g(rng), v = g(rng);
    x.push_back(1.0 + u * std::cos(a) - v * std::sin(a));
    y.push_back(-2.0 + u * std::sin(a) + v * std::cos(a));
  }
  const auto e = confidence_ellipse(x, y);
  EXPECT_NEAR(e.angle_deg, 30.0, 0.5);
  EXPECT_NEAR(e.semi_major, 6.0, 0.05);
  EXPECT_NEAR(e.semi_minor, 3.0, 0.05);
  EXPECT_NEAR(e.mean_x, 1.0, 0.02);
  // Closed form from the population covariance entries.
  const double sxx = 4 * std::cos(a) * std::cos(a) + std::sin(a) * std::sin(a);
  const double syy = 4 * std::sin(a) * std::sin(a) + std::cos(a) * std::cos(a);
  EXPECT_NEAR(e.pearson, 3 * std::sin(a) * std::cos(a) / std::sqrt(sxx * syy), 0.01);
}

TEST(ConfidenceEllipse, SlopeDifferenceWrapsAt180) {
  ConfidenceEllipse a, b;
  a.angle_deg = 89.0;
  b.angle_deg = -89.0;
  EXPECT_NEAR(slope_difference_deg(a, b), 2.0, 1e-12);
  b.angle_deg = 19.0;
  EXPECT_NEAR(slope_difference_deg(a, b), 70.0, 1e-12);
}

dataset::FeatureTable empty_table(std::size_t rows) {
  dataset::FeatureTable t;
  t.feature_names = dataset::feature_names(false);
  t.label_names = {"u1", "u2", "u3", "u4"};
  t.time_s.assign(rows, 0.0);
  t.features.assign(rows * t.feature_count(), 0.0);
  t.labels.assign(rows * 4, 0.0);
  return t;
}

TEST(LinearizedModel, HoverGivesTheHoverThrustFraction) {
  const auto vehicle = dynamics::presets::airsim_quad();
  auto t = empty_table(1);
  t.features[dataset::column::kCosYaw] = 1.0;
  const auto u = linearized_model_predict(t, vehicle);
  const double expected = vehicle.mass_kg * vehicle.gravity_mps2 /
                          (4.0 * vehicle.rotor.thrust_coefficient_N_per_radps2 * std::pow(vehicle.rotor.max_speed_radps, 2));
  for (double v : u) EXPECT_NEAR(v, expected, 1e-12);
  // A pure roll acceleration raises the rotors with roll sign +1 and lowers the others.
  t.features[dataset::column::kAngularAccelBody] = 2.0;
  const auto r = linearized_model_predict(t, vehicle);
  EXPECT_GT(torque_combination(r, 0), 0.0);
  EXPECT_NEAR(torque_combination(r, 1), 0.0, 1e-12);
}

/// Labels are a smooth monotone map of the angular accelerations and the vertical
/// acceleration, like an inverse model; the other features are noise the network must ignore.
dataset::FeatureTable synthetic_table(std::size_t rows, std::uint64_t seed) {
  auto t = empty_table(rows);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < t.feature_count(); ++c) t.features[r * t.feature_count() + c] = g(rng);
    const double thrust = 0.5 - 0.05 * t.feature(r, 2);
    const std::array<double, 3> w = {t.feature(r, 3), t.feature(r, 4), t.feature(r, 5)};
    const std::array<std::array<double, 4>, 3> s = {{{-1, 1, 1, -1}, {1, -1, 1, -1}, {1, 1, -1, -1}}};
    for (std::size_t j = 0; j < 4; ++j) {
      double u = thrust;
      for (std::size_t a = 0; a < 3; ++a) u += 0.02 * s[a][j] * std::tanh(w[a]);
      t.labels[r * 4 + j] = u;
    }
  }
  return t;
}

TEST(Training, ReducesTheLossAndBeatsTheMeanPredictor) {
  const auto train = synthetic_table(2000, 1);
  const auto test = synthetic_table(500, 2);
  TrainOptions o;
  o.network.hidden_layers = 3;
  o.network.width = 16;
  o.epochs = 20;
  o.lambda.epochs = o.epochs;
  for (ModelKind kind : {ModelKind::kDnn, ModelKind::kPinn}) {
    o.kind = kind;
    const auto model = train_model(train, o);
    ASSERT_EQ(model.log().size(), 20u);
    EXPECT_LT(model.log().back().mse, 0.2 * model.log().front().mse) << model_kind_name(kind);
    // Predicting the training mean gives |dy| = E|y - mean|; the network must do far better.
    std::vector<double> mean_prediction;
    for (std::size_t r = 0; r < test.rows(); ++r)
      for (std::size_t j = 0; j < 4; ++j) mean_prediction.push_back(model.standardizer().label_mean[j]);
    const double baseline = evaluate(test, mean_prediction, AxisScale{}).mean_abs_error;
    const auto e = evaluate(test, model.predict(test), AxisScale{});
    EXPECT_LT(e.mean_abs_error, 0.25 * baseline) << model_kind_name(kind);
  }
}

TEST(Training, SameSeedSameWeightsOtherSeedOtherWeights) {
  const auto train = synthetic_table(400, 3);
  TrainOptions o;
  o.kind = ModelKind::kPinn;
  o.network.hidden_layers = 2;
  o.network.width = 8;
  o.network.batch_norm = true;
  o.epochs = 3;
  o.lambda.epochs = 3;
  o.seed = 7;
  const auto a = train_model(train, o).flat_parameters();
  const auto b = train_model(train, o).flat_parameters();
  o.seed = 8;
  const auto c = train_model(train, o).flat_parameters();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Training, CosineScheduleAndLearningCurve) {
  const auto train = synthetic_table(300, 4);
  const auto test = synthetic_table(200, 5);
  TrainOptions o;
  o.network.hidden_layers = 2;
  o.network.width = 8;
  o.epochs = 8;
  o.learning_rate = 2e-3;
  o.learning_rate_schedule = LearningRateSchedule::kCosine;
  o.monitor_every = 3;
  o.monitor = &test;
  const auto model = train_model(train, o);
  const auto& log = model.log();
  ASSERT_EQ(log.size(), 8u);
  // lr_k = lr (1 + cos(pi k / T)) / 2
  EXPECT_DOUBLE_EQ(log[0].learning_rate, 2e-3);
  EXPECT_NEAR(log[4].learning_rate, 1e-3, 1e-15);
  EXPECT_NEAR(log[7].learning_rate, 1e-3 * (1.0 + std::cos(std::numbers::pi * 7.0 / 8.0)), 1e-15);
  // Evaluated after epochs 3, 6 and the last; the last equals evaluate() on the final model.
  for (std::size_t k = 0; k < log.size(); ++k) {
    const bool due = k == 2 || k == 5 || k == 7;
    EXPECT_EQ(std::isnan(log[k].monitor_mean_abs_error), !due) << k;
    EXPECT_EQ(std::isnan(log[k].train_mean_abs_error), !due) << k;
  }
  EXPECT_NEAR(log[7].monitor_mean_abs_error, evaluate(test, model.predict(test), AxisScale{}).mean_abs_error, 1e-12);
  EXPECT_NEAR(log[7].train_mean_abs_error, evaluate(train, model.predict(train), AxisScale{}).mean_abs_error, 1e-12);
}

TEST(PairedComparison, PairsBySeedAndDecidesOnlyBeyondTheNoise) {
  auto summary = [](std::vector<std::pair<std::uint64_t, double>> dy) {
    std::vector<SeedResult> seeds;
    for (auto [seed, v] : dy) {
      SeedResult r;
      r.seed = seed;
      r.evaluation.mean_abs_error = v;
      seeds.push_back(r);
    }
    return summarize(GridModel{}, seeds);
  };
  // Seed 9 has no partner and is ignored. Differences -1, -2, -3 (e-3): mean -2e-3, sd 1e-3,
  // t = -2e-3 / (1e-3 / sqrt 3) = -3.46, inside t(2) = 4.303: undecided with 3 pairs.
  const auto dnn = summary({{1, 0.010}, {2, 0.011}, {3, 0.012}, {9, 0.5}});
  const auto pinn = summary({{3, 0.009}, {1, 0.009}, {2, 0.009}});
  auto c = paired_comparison(dnn, pinn);
  EXPECT_EQ(c.pairs, 3u);
  EXPECT_EQ(c.pinn_better, 3u);
  EXPECT_NEAR(c.mean_difference, -2e-3, 1e-15);
  EXPECT_NEAR(c.t_statistic, -2.0 * std::sqrt(3.0), 1e-9);
  EXPECT_DOUBLE_EQ(c.t_critical, 4.303);
  EXPECT_FALSE(c.decided);
  // Five pairs with a consistent difference: decided for the PINN.
  const auto dnn5 = summary({{1, 0.010}, {2, 0.011}, {3, 0.012}, {4, 0.010}, {5, 0.011}});
  const auto pinn5 = summary({{1, 0.008}, {2, 0.0095}, {3, 0.0098}, {4, 0.0085}, {5, 0.009}});
  c = paired_comparison(dnn5, pinn5);
  EXPECT_EQ(c.pairs, 5u);
  EXPECT_TRUE(c.decided);
  EXPECT_NE(c.describe().find("PINN better"), std::string::npos);
  // And the other way round.
  c = paired_comparison(pinn5, dnn5);
  EXPECT_TRUE(c.decided);
  EXPECT_NE(c.describe().find("DNN better"), std::string::npos);
}

TEST(Training, RejectsBadOptionsWithTheFieldName) {
  const auto train = synthetic_table(100, 3);
  TrainOptions o;
  o.batch_size = 1;
  try {
    train_model(train, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("TrainOptions.batch_size"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::pinn
