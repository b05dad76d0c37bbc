#pragma once
// Training of the vanilla DNN and the PINN of thesis Ch. 3 (libtorch, CPU). This header
// is torch-free so that only one translation unit (src/torch_trainer.cpp) pays for the
// torch headers.
//
// Network (3.1): N_l hidden layers of width w with ReLU (10 x 25 in Sec. 3.4.2), optional
// batch normalisation before each ReLU, Xavier-uniform weights and zero biases, drawn from
// a std::mt19937_64 seeded with TrainOptions::seed (no global torch generator is used, so
// concurrent trainings stay reproducible). Adam with (L2) weight decay, batch 64, shuffled
// batches from the same seed. Inputs and labels are standardised with the training-set
// mean and deviation (the thesis is silent; without it tanh in Algorithm 1 would see
// differences of 1e-2 and be flat).
//
// Loss (3.3): L = MSE + sum_i lambda_LM(k) L_LM^i over the roll, pitch and yaw axes, with
// Algorithm 1's local monotonicity loss between consecutive samples of a batch
//   L_LM(m, n) = 1/(N_b - 1) sum_j (1 - tanh(s dm_j) tanh(s dn_j)),
//   dm_j = m[j+1] - m[j],  dn_j = n[j+1] - n[j],
// with m = tau_i(y_hat) (metrics.hpp: the signed rotor combination of axis i, divided by
// its training deviation) and n = w_dot_i (standardised). s = 1 is the thesis; s -> inf
// gives the sign version of its footnote example. The DNN is the same with lambda = 0.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tf/dataset/feature_table.hpp"
#include "tf/pinn/annealing.hpp"

namespace tf::pinn {

enum class ModelKind { kDnn, kPinn };
const char* model_kind_name(ModelKind kind);

struct NetworkOptions {
  std::uint32_t hidden_layers = 10;  ///< N_l in [1, 100]
  std::uint32_t width = 25;          ///< neurons per hidden layer in [1, 4096]
  bool batch_norm = false;
  void validate() const;
};

/// Learning rate over the epochs: constant (the thesis says only "Adam"), or cosine
/// decay lr_k = lr (1 + cos(pi k / T)) / 2, which lets Adam settle into a minimum instead of
/// hovering around it at the step size of a constant rate.
enum class LearningRateSchedule { kConstant, kCosine };

struct TrainOptions {
  ModelKind kind = ModelKind::kDnn;
  NetworkOptions network;
  std::uint32_t epochs = 300;        ///< T
  std::uint32_t batch_size = 64;     ///< N_b >= 2
  double learning_rate = 1e-3;
  LearningRateSchedule learning_rate_schedule = LearningRateSchedule::kConstant;
  double weight_decay = 1e-5;        ///< Adam's L2 term ("Adam with weight decay")
  std::uint64_t seed = 1;
  LambdaSchedule lambda;             ///< PINN only; lambda.epochs should equal epochs
  double lm_sharpness = 1.0;         ///< s in tanh(s d)
  /// Learning curve: every monitor_every epochs (0: never) the model is evaluated (eval
  /// mode) on the training table and on *monitor (if set), EpochLog::*_mean_abs_error.
  std::uint32_t monitor_every = 0;
  const dataset::FeatureTable* monitor = nullptr;
  void validate() const;
};

/// One epoch of training as measured.
struct EpochLog {
  std::uint32_t epoch = 0;
  double lambda = 0.0;
  double mse = 0.0;                  ///< mean batch MSE (standardised labels)
  std::array<double, 3> lm{};        ///< mean batch L_LM per axis
  double seconds = 0.0;              ///< wall time of the epoch (for benchmarks only)
  /// CPU time of the training thread in the epoch (torch runs single-threaded inline, so
  /// this is the epoch's compute cost even when other processes share the cores).
  double cpu_seconds = 0.0;
  double learning_rate = 0.0;        ///< Adam's rate in this epoch
  /// mean |y - y_hat| (label units) after this epoch on the training table and on
  /// TrainOptions::monitor; NaN in epochs without an evaluation.
  double train_mean_abs_error = std::numeric_limits<double>::quiet_NaN();
  double monitor_mean_abs_error = std::numeric_limits<double>::quiet_NaN();
};

/// Feature/label standardisation fitted on a training table.
struct Standardizer {
  std::vector<double> feature_mean, feature_sd, label_mean, label_sd;
  std::array<double, 3> torque_sd{};  ///< sd of tau_i(y) on the training labels
  static Standardizer fit(const dataset::FeatureTable& table);
};

/// A trained network (pimpl over the torch module).
class TrainedModel {
 public:
  TrainedModel();
  ~TrainedModel();
  TrainedModel(TrainedModel&&) noexcept;
  TrainedModel& operator=(TrainedModel&&) noexcept;

  /// Predictions in label units, row-major rows x 4 (eval mode: BN running statistics).
  std::vector<double> predict(const dataset::FeatureTable& table) const;
  /// Every parameter and buffer, flattened in a fixed order (for reproducibility tests).
  std::vector<float> flat_parameters() const;
  const std::vector<EpochLog>& log() const;
  const Standardizer& standardizer() const;

  struct Impl;
 private:
  std::unique_ptr<Impl> impl_;
  friend TrainedModel train_model(const dataset::FeatureTable&, const TrainOptions&);
};

/// Trains on `train` (rows in time order; batches are shuffled). Throws
/// std::invalid_argument on bad options or a table with fewer rows than a batch.
TrainedModel train_model(const dataset::FeatureTable& train, const TrainOptions& options);

/// Algorithm 1's LocalMonotonicityLoss on two series (the same torch code the trainer
/// runs), for tests and examples.
double local_monotonicity_loss(std::span<const double> m, std::span<const double> n, double sharpness = 1.0);

}  // namespace tf::pinn
