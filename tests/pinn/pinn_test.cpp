// Unit tests of libs/pinn against analytic values: the (3.4) schedule, Algorithm 1's loss
// (including the thesis's own footnote example), CCE angles of a known covariance, the
// linearised model at hover, training progress and seeded reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numbers>
#include <random>

#include <unistd.h>

#include "tf/dynamics/presets.hpp"
#include "tf/pinn/annealing.hpp"
#include "tf/pinn/cce.hpp"
#include "tf/pinn/linearized_model.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/paired_test.hpp"
#include "tf/pinn/seeds_csv.hpp"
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

TEST(PairedTest, StudentQuantilesMatchTheIncompleteBeta) {
  // The known answers: t with P(T <= t) = 0.975 and 0.95, solved from
  // P(T <= t) = 1 - I_{df/(df+t^2)}(df/2, 1/2) / 2 with mpmath (python3, 30 digits).
  const std::pair<std::size_t, double> t975[] = {{1, 12.7062}, {2, 4.3027}, {4, 2.7764}, {9, 2.2622},
                                                 {11, 2.2010}, {19, 2.0930}, {30, 2.0423}};
  const std::pair<std::size_t, double> t95[] = {{1, 6.3138}, {2, 2.9200}, {4, 2.1318}, {9, 1.8331},
                                                {11, 1.7959}, {19, 1.7291}, {30, 1.6973}};
  for (auto [df, t] : t975) EXPECT_NEAR(student_t_975(df), t, 6e-4) << df;
  for (auto [df, t] : t95) EXPECT_NEAR(student_t_95(df), t, 6e-4) << df;
  // Beyond the table the df = 30 value, larger than the true quantile: conservative.
  EXPECT_DOUBLE_EQ(student_t_975(200), student_t_975(30));
  EXPECT_GT(student_t_95(200), 1.6449);  // the normal quantile, df -> infinity
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

TEST(PairedTest, TTestAndTostAgainstHandComputedValues) {
  // d = 1, 2, -1, 3, 0: mean 1, sd sqrt(10 / 4) = 1.58114, se = sd / sqrt 5 = 0.707107,
  // t = 1.41421 < t(4; 0.975) = 2.776: no difference shown. TOST with margin 3:
  // (1 + 3) / se = 5.65685 > 2.132 and (1 - 3) / se = -2.82843 < -2.132: equivalent;
  // 90 % CI 1 -+ 2.132 se = [-0.507552, 2.507552] (python3 statistics.stdev).
  const std::vector<double> d = {1, 2, -1, 3, 0};
  auto r = paired_test(d, 3.0);
  EXPECT_EQ(r.n, 5u);
  EXPECT_NEAR(r.mean, 1.0, 1e-15);
  EXPECT_NEAR(r.sd, 1.58113883008, 1e-10);
  EXPECT_NEAR(r.standard_error, 0.707106781187, 1e-11);
  EXPECT_NEAR(r.t, 1.41421356237, 1e-10);
  EXPECT_DOUBLE_EQ(r.t_critical_two_sided, 2.776);
  EXPECT_DOUBLE_EQ(r.t_critical_one_sided, 2.132);
  EXPECT_FALSE(r.different);
  EXPECT_NEAR(r.t_lower, 5.65685424949, 1e-10);
  EXPECT_NEAR(r.t_upper, -2.82842712475, 1e-10);
  EXPECT_NEAR(r.ci90_low, -0.50755165749, 1e-10);
  EXPECT_NEAR(r.ci90_high, 2.50755165749, 1e-10);
  EXPECT_TRUE(r.equivalent);
  EXPECT_TRUE(r.decided());
  // Margin 2.6: (1 - 2.6) / se = -2.26274 < -2.132 (one-sided 5 %; it would not be below
  // the two-sided -2.776): equivalent, the CI's 2.5076 is inside 2.6.
  r = paired_test(d, 2.6);
  EXPECT_NEAR(r.t_upper, -2.26274169980, 1e-10);
  EXPECT_TRUE(r.equivalent);
  // Margin 2: (1 - 2) / se = -1.41421 > -2.132, the CI reaches 2.51 > 2: not shown.
  r = paired_test(d, 2.0);
  EXPECT_FALSE(r.equivalent);
  EXPECT_FALSE(r.decided());
  // No margin: no TOST.
  r = paired_test(d, kNotApplicable);
  EXPECT_TRUE(std::isnan(r.margin));
  EXPECT_FALSE(r.equivalent);
  // d = 1.0, 1.1, 0.9, 1.0, 1.05: mean 1.01, sd 0.0741620, t = 30.4526: different; and with
  // margin 2 also equivalent (t = 90.7549 and -29.8496): a real but small difference.
  r = paired_test(std::vector<double>{1.0, 1.1, 0.9, 1.0, 1.05}, 2.0);
  EXPECT_NEAR(r.t, 30.4526458024, 1e-8);
  EXPECT_NEAR(r.t_upper, -29.8496231132, 1e-8);
  EXPECT_TRUE(r.different);
  EXPECT_TRUE(r.equivalent);
  // Identical differences: se = 0.
  r = paired_test(std::vector<double>{0.5, 0.5, 0.5}, 1.0);
  EXPECT_TRUE(r.different);
  EXPECT_TRUE(r.equivalent);
  r = paired_test(std::vector<double>{0.0, 0.0}, kNotApplicable);
  EXPECT_FALSE(r.different);
  // One difference decides nothing.
  r = paired_test(std::vector<double>{-5.0}, 1.0);
  EXPECT_FALSE(r.decided());
}

namespace {

ModelSummary seed_summary(int id, std::vector<std::pair<std::uint64_t, double>> dy, double dm = 0.0) {
  GridModel model;
  for (const auto& m : table_3_2_models())
    if (m.id == id) model = m;
  std::vector<SeedResult> seeds;
  for (auto [seed, v] : dy) {
    SeedResult r;
    r.seed = seed;
    r.evaluation.mean_abs_error = v;
    for (auto& a : r.evaluation.axes) a.dm_deg = dm + 0.1 * static_cast<double>(seed);
    seeds.push_back(r);
  }
  return summarize(model, seeds);
}

}  // namespace

TEST(PairedComparison, EquivalenceWithinFivePercentOfTheDnn) {
  // DNN 0.030 on every seed; PINN - DNN = +-1e-4 alternating on 12 seeds: mean 0, sd
  // 1.04447e-4, se 3.01511e-5, 90 % CI +-1.796 se = +-5.4151e-5, inside the margin
  // 0.05 x 0.030 = 1.5e-3: equivalent, so "PINN beats DNN" is decided and does not hold.
  std::vector<std::pair<std::uint64_t, double>> dnn, pinn;
  for (std::uint64_t k = 1; k <= 12; ++k) {
    dnn.emplace_back(k, 0.030);
    pinn.emplace_back(k, 0.030 + (k % 2 ? 1e-4 : -1e-4));
  }
  const auto d = seed_summary(7, dnn, 20.0);
  const auto p = seed_summary(8, pinn, 5.0);
  const auto c = paired_comparison(d, p);
  EXPECT_EQ(c.pairs, 12u);
  EXPECT_NEAR(c.dnn_mean, 0.030, 1e-15);
  EXPECT_NEAR(c.test.margin, 1.5e-3, 1e-15);
  EXPECT_NEAR(c.test.ci90_high, 1.796 * 1.04446593573e-4 / std::sqrt(12.0), 1e-12);
  EXPECT_EQ(c.verdict(), PairedComparison::Verdict::kEquivalent);
  EXPECT_NE(c.describe().find("equivalent within the margin"), std::string::npos) << c.describe();
  // The dm comparison: PINN 15 deg lower on every seed (identical differences): decided.
  EXPECT_EQ(paired_dm_comparison(d, p).verdict(), PairedComparison::Verdict::kPinnBetter);
  const auto findings = check_findings({d, p});
  ASSERT_EQ(findings.size(), 2u);
  EXPECT_FALSE(findings[0].holds);
  EXPECT_FALSE(findings[0].undecided);
  EXPECT_TRUE(findings[1].holds);
  // Margin 1.5e-3 but a spread the seeds cannot pin down: undecided, printed as such.
  std::vector<std::pair<std::uint64_t, double>> noisy;
  for (std::uint64_t k = 1; k <= 4; ++k) noisy.emplace_back(k, 0.030 + (k % 2 ? 4e-3 : -3e-3));
  const auto f = check_findings({d, seed_summary(8, noisy, 5.0)});
  EXPECT_TRUE(f[0].undecided);
  EXPECT_NE(format_table_3_3({d, seed_summary(8, noisy, 5.0)}, "h").find("[undecided] PINN (model 8) beats DNN (model 7) in |dy|"),
            std::string::npos);
}

TEST(SeedsCsv, RoundTripAndErrorsNameFileLineAndColumn) {
  const auto dir = std::filesystem::temp_directory_path() / ("pinn-seeds-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto d = seed_summary(7, {{1, 0.031}, {2, 0.029}}, 20.0);
  auto p = seed_summary(8, {{1, 0.030}, {2, 0.0305}}, 5.0);
  d.train_rows = p.train_rows = 3032;
  d.test_rows = p.test_rows = 6064;
  const auto first = (dir / "a.csv").string(), second = (dir / "b.csv").string();
  {
    std::ofstream out(first);
    write_seeds_csv(out, {d, p});
  }
  {
    auto d3 = seed_summary(7, {{3, 0.032}}, 20.0);
    d3.train_rows = 3032;
    d3.test_rows = 6064;
    std::ofstream out(second);
    write_seeds_csv(out, {d3});
  }
  const auto back = read_seeds_csv({first, second});
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].model.id, 7);
  ASSERT_EQ(back[0].seeds.size(), 3u);
  EXPECT_EQ(back[0].seeds[2].seed, 3u);
  EXPECT_NEAR(back[0].dy_mean, (0.031 + 0.029 + 0.032) / 3.0, 1e-12);
  EXPECT_NEAR(back[1].dm_mean[0], p.dm_mean[0], 1e-9);
  EXPECT_EQ(back[1].train_rows, 3032u);
  const auto expect_error = [](const std::vector<std::string>& files, const std::string& part) {
    try {
      read_seeds_csv(files);
      ADD_FAILURE() << "no error, expected one with " << part;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error({first, first}, first + ":2: seed 1 of model 7 is also at " + first + ":2");
  const auto write = [&](const std::string& row) {
    std::ofstream(dir / "bad.csv") << kSeedsCsvHeader << "\n" << row << "\n";
    return (dir / "bad.csv").string();
  };
  expect_error({write("7,d1,dnn+bn 20%,1,3032,6064,abc,0,0,0,0,0,0,0")}, "bad.csv:2: column dy: expected a number, got 'abc'");
  expect_error({write("7,d2,dnn+bn 20%,1,3032,6064,0.1,0,0,0,0,0,0,0")}, "column dataset: model 7 is trained on d1, not d2");
  expect_error({write("15,d1,x,1,3032,6064,0.1,0,0,0,0,0,0,0")}, "column model: no model 15");
  expect_error({first, write("7,d1,dnn+bn 20%,4,9096,3032,0.1,0,0,0,0,0,0,0")}, "runs on different data");
  expect_error({write("7,d1,1")}, "expected 14 comma-separated fields, got 3");
  std::filesystem::remove_all(dir);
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
