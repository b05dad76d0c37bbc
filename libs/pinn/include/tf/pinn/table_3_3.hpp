#pragma once
// The comparison and ablation grid of thesis Table 3.2 and the published Table 3.3.
// Splits are chronological, as the shaded partitions of Figs. 3.5/3.6: full data = the
// first 60 % for training and the last 20 % for testing; reduced data (models 7-10) = the
// first 20 % for training, tested on the last 40 % (models 7, 8) or the last 80 % (models
// 9, 10), the "evaluated on 40 % and 80 % of the data" of Fig. 3.7.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "tf/dataset/feature_table.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/pinn/annealing.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/paired_test.hpp"
#include "tf/pinn/trainer.hpp"

namespace tf::pinn {

enum class Structure { kLinearized, kDnn, kPinn };
const char* structure_name(Structure s);

struct GridModel {
  int id = 0;
  Structure structure = Structure::kDnn;
  bool batch_norm = false;
  LambdaSchedule::Kind lambda = LambdaSchedule::Kind::kCyclical;  ///< PINN only
  std::string dataset = "d1";
  double train_fraction = 0.6;  ///< leading share of the rows used for training
  double test_fraction = 0.2;   ///< trailing share of the rows used for testing
  std::string describe() const;
};

/// Models 1-14 of Table 3.2.
std::vector<GridModel> table_3_2_models();

inline constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

struct PublishedRow {
  int id;
  const char* dataset;
  double dy, dy_sd;
  std::array<double, 3> dm, dm_sd;
};
/// Table 3.3 as printed (NaN = n/a).
std::span<const PublishedRow> table_3_3_published();

struct Split {
  dataset::FeatureTable train;
  dataset::FeatureTable test;
};
/// Throws std::invalid_argument if the fractions overlap or leave fewer than 2 rows.
Split chronological_split(const dataset::FeatureTable& table, double train_fraction, double test_fraction);

struct SeedResult {
  std::uint64_t seed = 0;
  Evaluation evaluation;
  double seconds_per_epoch = 0.0;  ///< mean thread CPU time per epoch (0 for the linearised model)
  double wall_seconds_per_epoch = 0.0;
  double final_mse = 0.0;          ///< training MSE of the last epoch (standardised labels)
  std::vector<double> test_predictions;  ///< rows x 4, for the CCE plots
};

struct ModelSummary {
  GridModel model;
  std::vector<SeedResult> seeds;
  double dy_mean = 0.0, dy_sd = 0.0;
  std::array<double, 3> dm_mean{}, dm_sd{};
  double seconds_per_epoch = 0.0;
  std::size_t train_rows = 0, test_rows = 0;
};

/// Mean and (sample, n-1) standard deviation over seeds; sd is NaN for one seed.
ModelSummary summarize(const GridModel& model, std::vector<SeedResult> seeds);

/// Trains (or, for the linearised model, evaluates) one grid model for one seed.
SeedResult run_grid_model(const GridModel& model, const Split& split, const dynamics::VehicleParams& vehicle,
                          const TrainOptions& base, std::uint64_t seed);

/// The table: our rows (mean, sd over seeds) beside the thesis's, plus the checks of the
/// thesis's findings (learned >= 10x better than linearised; PINN beats DNN with 20 %).
std::string format_table_3_3(const std::vector<ModelSummary>& ours, const std::string& heading);

struct Finding {
  std::string claim;
  bool holds = false;
  bool undecided = false;  ///< the paired seeds neither show a difference nor equivalence
  std::string detail;
};
std::vector<Finding> check_findings(const std::vector<ModelSummary>& ours);

/// The equivalence margin of the PINN-versus-DNN |dy| comparison: 5 % of the DNN's mean
/// |dy| over the paired seeds. Declared before the seeds it decides were run: the thesis's
/// PINN-versus-DNN |dy| differences that it reports as findings are 5-22 % (models 14 vs
/// 13: 5.2 %, 4 vs 2: 9.7 %, 8 vs 7: 22 %), so a difference shown to be inside +-5 % is
/// smaller than any of them, and 5 % is about the seed-to-seed sd of |dy| in our grids.
inline constexpr double kDyEquivalenceFraction = 0.05;

/// A PINN against its DNN over the seeds both ran (same seed: same initial weights and
/// batch order): the paired differences PINN - DNN, a two-sided paired t-test at 5 % and,
/// for |dy|, a TOST against kDyEquivalenceFraction (tf/pinn/paired_test.hpp).
struct PairedComparison {
  enum class Verdict { kPinnBetter, kDnnBetter, kEquivalent, kUndecided };
  std::size_t pairs = 0;
  std::size_t pinn_better = 0;
  double mean_difference = 0.0;  ///< mean of metric_PINN - metric_DNN
  double t_statistic = kNotApplicable;
  double t_critical = kNotApplicable;  ///< two-sided 5 %
  bool decided = false;                ///< a difference or the equivalence is shown
  PairedTest test;
  double dnn_mean = kNotApplicable;    ///< the DNN's mean metric over the paired seeds
  std::string unit;                    ///< "" for |dy|, " deg" for dm
  Verdict verdict() const;
  std::string describe() const;
};
/// |dy|, with the TOST margin kDyEquivalenceFraction x the DNN's mean |dy|.
PairedComparison paired_comparison(const ModelSummary& dnn, const ModelSummary& pinn);
/// The mean of dm over the three axes, per seed; t-test only (no margin declared).
PairedComparison paired_dm_comparison(const ModelSummary& dnn, const ModelSummary& pinn);

}  // namespace tf::pinn
