#pragma once
// Offline training of the cascade-forward network by Levenberg-Marquardt with early
// stopping, as MATLAB's train() with trainlm does by default (the thesis's 5.6.4
// baseline: "trained ... using the Levenberg-Marquardt (LM) algorithm, and early
// stopping was used to prevent overfitting"):
//
//   - inputs and targets mapped to [-1, 1] by mapminmax, fitted on the data given;
//   - the samples split at random (dividerand) 70 / 15 / 15 % into training,
//     validation and test parts (seeded, std::mt19937_64);
//   - LM minimises the mean squared error of the normalised outputs on the training
//     part (Ceres Solver's LM trust region, dense normal equations, analytic Jacobian
//     by backpropagation);
//   - after each accepted LM step (an epoch) the validation MSE is computed; training
//     stops when it has not improved for max_fail = 6 epochs in a row, and the
//     parameters of the best validation epoch are returned;
//   - the test part is never trained on; its MSE is reported.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tf/fnn/cascade_network.hpp"
#include "tf/fnn/min_max_scaler.hpp"

namespace tf::fnn {

struct TrainingOptions {
  /// dividerand defaults (trainRatio, valRatio, testRatio); each in [0, 1], sum 1,
  /// training > 0. validation 0 switches early stopping off.
  double train_fraction = 0.70;
  double validation_fraction = 0.15;
  double test_fraction = 0.15;
  /// trainlm's epochs (1000) and max_fail (6).
  int max_epochs = 1000;
  int max_fail = 6;
  /// trainlm's min_grad (1e-7), as Ceres's gradient tolerance (max-norm of the gradient
  /// of 1/2 sum r^2 in normalised units).
  double min_gradient = 1e-7;
  /// trainlm's mu = 0.001 as Ceres's initial trust region radius 1/mu.
  double initial_mu = 1e-3;
  /// Seeds the split and the initial weights.
  std::uint64_t seed = 1;
  /// Ceres evaluation threads.
  int threads = 1;
  /// How each LM step (J^T J + mu D) dx = -J^T r is solved: kExact forms and factors the
  /// normal equations (Cholesky, as trainlm), O(n_p^2 N) per step; kConjugateGradient
  /// solves them inexactly by CG on J and J^T products (Ceres CGNR, Jacobi
  /// preconditioner), O(n_p N) per CG iteration.
  enum class StepSolver { kExact, kConjugateGradient };
  StepSolver step_solver = StepSolver::kExact;
  /// Ceres's per-iteration progress on stdout.
  bool verbose = false;

  /// Throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

/// One epoch: MSE of the normalised outputs on each part (NaN for an empty part).
struct EpochRecord {
  int epoch = 0;
  double train_mse = 0.0;
  double validation_mse = 0.0;
  double test_mse = 0.0;
};

struct TrainingReport {
  std::vector<EpochRecord> epochs;  ///< epoch 0 = the initial weights
  int best_epoch = 0;               ///< the epoch whose parameters are returned
  /// "validation stop", "max epochs", "minimum gradient", or Ceres's own message.
  std::string stop_reason;
  std::size_t train_count = 0, validation_count = 0, test_count = 0;
  std::size_t parameter_count = 0;
  double wall_time_s = 0.0;
  int linear_solves = 0;  ///< Ceres iterations (accepted and rejected steps)
};

struct TrainedNetwork {
  CascadeTopology topology;
  MinMaxScaler input_scaler;
  MinMaxScaler output_scaler;
  std::vector<double> parameters;
  TrainingReport report;
};

/// Nguyen-Widrow initial weights (MATLAB's initnw) for the tanh layers, whose inputs
/// are in [-1, 1]: rows of W_l uniform then scaled to norm 0.7 n_h^(1/fan_in), biases
/// spread over [-that, that]; output layer uniform in +-1/sqrt(fan_in), bias 0.
std::vector<double> initial_parameters(const CascadeTopology& topology, std::uint64_t seed);

/// `inputs` is n_x x N, `targets` n_y x N (one column per sample, raw units). Throws
/// std::invalid_argument on mismatched sizes, non-finite values or too few samples
/// (each non-empty part gets at least one).
TrainedNetwork train_levenberg_marquardt(const CascadeTopology& topology, const Eigen::MatrixXd& inputs,
                                         const Eigen::MatrixXd& targets, const TrainingOptions& options);

/// MSE of the network over the columns `indices` of normalised inputs / targets.
double normalised_mse(const CascadeTopology& topology, const std::vector<double>& parameters,
                      const Eigen::MatrixXd& inputs_normalised, const Eigen::MatrixXd& targets_normalised,
                      const std::vector<std::size_t>& indices);

/// dividerand: a seeded permutation of 0..count-1 cut into parts of
/// round(train count), round(validation count) and the rest.
struct Split {
  std::vector<std::size_t> train, validation, test;
};
Split random_split(std::size_t count, const TrainingOptions& options);

}  // namespace tf::fnn
