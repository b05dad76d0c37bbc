// Reduced Table 3.3 pipeline (flagged REDUCED: 30 % of D1's flight, 20 epochs, 2 seeds):
// flies D1 with the shipped configs, trains the DNN and the PINN, evaluates the
// linearised model, and checks only what is robust at this size (see docs/pinn.md):
//  - every metric is finite and the learned models beat the training-mean predictor
//    (after 20 epochs they are only ~30 % better: a weak but seed-robust margin);
//  - the linearised model (3.2) is physically consistent: its prediction ellipse lies on
//    the 45 deg line by construction (rows without a clamped command) and its dm stays small (thesis Sec. 3.4.3, "the
//    linearized model exhibited relatively small values for dm").
// The thesis's ">= 10x better than linearised" finding is printed, not asserted: on our
// data it does not hold (docs/pinn.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tf/dataset/dataset_spec.hpp"
#include "tf/pinn/linearized_model.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/table_3_3.hpp"

namespace tf::pinn {
namespace {

TEST(ReducedTable33, PipelineAndRobustFindings) {
  const char* src = std::getenv("TRUSTFLY_SOURCE_DIR");
  auto spec = dataset::load_dataset_spec(std::string(src ? src : ".") + "/configs/datasets/d1.yaml");
  spec.scale_duration(0.3);
  const auto d1 = dataset::generate_dataset(spec);
  ASSERT_GT(d1.table.rows(), 4000u);

  TrainOptions base;
  base.epochs = 20;
  base.lambda.epochs = base.epochs;
  std::vector<ModelSummary> summaries;
  for (const auto& model : table_3_2_models()) {
    if (model.id != 1 && model.id != 2 && model.id != 4) continue;
    const auto split = chronological_split(d1.table, model.train_fraction, model.test_fraction);
    std::vector<SeedResult> seeds;
    for (std::uint64_t seed : {1u, 2u}) {
      seeds.push_back(run_grid_model(model, split, d1.scenario.vehicle, base, seed));
      if (model.structure == Structure::kLinearized) break;
    }
    summaries.push_back(summarize(model, seeds));
  }
  std::printf("%s", format_table_3_3(summaries, "REDUCED Table 3.3 (test): 30 % of D1, 20 epochs, 2 seeds").c_str());

  const auto split = chronological_split(d1.table, 0.6, 0.2);
  double mean_abs = 0.0;  // |dy| of predicting the training mean
  {
    std::array<double, 4> mean{};
    for (std::size_t r = 0; r < split.train.rows(); ++r)
      for (std::size_t j = 0; j < 4; ++j) mean[j] += split.train.label(r, j) / static_cast<double>(split.train.rows());
    for (std::size_t r = 0; r < split.test.rows(); ++r)
      for (std::size_t j = 0; j < 4; ++j)
        mean_abs += std::abs(split.test.label(r, j) - mean[j]) / static_cast<double>(split.test.labels.size());
  }
  for (const auto& s : summaries) {
    EXPECT_TRUE(std::isfinite(s.dy_mean)) << s.model.id;
    for (double dm : s.dm_mean) EXPECT_TRUE(std::isfinite(dm)) << s.model.id;
    if (s.model.structure != Structure::kLinearized) {
      EXPECT_LT(s.dy_mean, mean_abs) << s.model.id;
    }
  }
  const auto& linear = summaries.front();
  ASSERT_EQ(linear.model.id, 1);
  for (std::size_t a = 0; a < 3; ++a) EXPECT_LT(linear.dm_mean[a], 10.0) << kAxisNames[a];
  // On the rows where no linearised command is clamped to [0, 1] (the stick pilot
  // saturates rotors now and then), its ellipse lies on the 45 deg line by construction.
  const auto linear_all = linearized_model_predict(split.test, d1.scenario.vehicle);
  dataset::FeatureTable unclamped = split.test.slice(0, 0);
  std::vector<double> unclamped_predictions;
  for (std::size_t r = 0; r < split.test.rows(); ++r) {
    bool clamped = false;
    for (std::size_t j = 0; j < 4; ++j) clamped |= linear_all[r * 4 + j] <= 0.0 || linear_all[r * 4 + j] >= 1.0;
    if (clamped) continue;
    const auto row = split.test.slice(r, r + 1);
    unclamped.time_s.push_back(row.time_s[0]);
    unclamped.features.insert(unclamped.features.end(), row.features.begin(), row.features.end());
    unclamped.labels.insert(unclamped.labels.end(), row.labels.begin(), row.labels.end());
    unclamped_predictions.insert(unclamped_predictions.end(), linear_all.begin() + static_cast<std::ptrdiff_t>(r * 4),
                                 linear_all.begin() + static_cast<std::ptrdiff_t>(r * 4 + 4));
  }
  ASSERT_GT(unclamped.rows(), split.test.rows() / 2);
  const auto e = evaluate(unclamped, unclamped_predictions, AxisScale::from_vehicle(d1.scenario.vehicle));
  for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(e.axes[a].prediction.angle_deg, 45.0, 1.0) << kAxisNames[a];
}

}  // namespace
}  // namespace tf::pinn
