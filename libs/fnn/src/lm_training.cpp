#include "tf/fnn/lm_training.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "tf/params/checks.hpp"

namespace tf::fnn {

void TrainingOptions::validate() const {
  params::require_closed("training.train_fraction", train_fraction, 1e-9, 1.0);
  params::require_closed("training.validation_fraction", validation_fraction, 0.0, 1.0);
  params::require_closed("training.test_fraction", test_fraction, 0.0, 1.0);
  const double sum = train_fraction + validation_fraction + test_fraction;
  if (std::abs(sum - 1.0) > 1e-9) {
    params::fail_range("training.train_fraction + validation_fraction + test_fraction", "1", sum);
  }
  params::require_int("training.max_epochs", max_epochs, 1, 1000000);
  params::require_int("training.max_fail", max_fail, 1, 1000000);
  params::require_closed("training.min_gradient", min_gradient, 0.0, 1.0);
  params::require_open_closed("training.initial_mu", initial_mu, 0.0, 1e10);
  params::require_int("training.threads", threads, 1, 256);
}

namespace {

// A uniform double in [lo, hi) from the top 53 bits: the same numbers on every standard
// library (std::uniform_real_distribution is implementation-defined).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

std::vector<double> initial_parameters(const CascadeTopology& topology, std::uint64_t seed) {
  topology.validate();
  std::mt19937_64 rng(seed);
  std::vector<double> p(topology.parameter_count(), 0.0);
  const int nh = topology.units_per_layer;
  for (int l = 0; l < topology.hidden_layer_count; ++l) {
    const int fan_in = topology.fan_in(l);
    double* w = p.data() + topology.layer_offset(l);
    double* b = w + static_cast<std::size_t>(nh) * static_cast<std::size_t>(fan_in);
    // Nguyen-Widrow: the active regions of the units tile the input hypercube.
    const double beta = 0.7 * std::pow(static_cast<double>(nh), 1.0 / static_cast<double>(fan_in));
    for (int u = 0; u < nh; ++u) {
      Eigen::Map<Eigen::RowVectorXd> row(w + static_cast<std::size_t>(u) * static_cast<std::size_t>(fan_in), fan_in);
      for (int j = 0; j < fan_in; ++j) row[j] = uniform(rng, -1.0, 1.0);
      row *= beta / std::max(row.norm(), 1e-12);
      const double spread = nh == 1 ? 0.0 : -1.0 + 2.0 * u / (nh - 1.0);
      b[u] = beta * spread * (row[0] >= 0.0 ? 1.0 : -1.0);
    }
  }
  const int fan_in = topology.output_fan_in();
  double* w = p.data() + topology.output_offset();
  const double limit = 1.0 / std::sqrt(static_cast<double>(fan_in));
  for (std::size_t j = 0; j < static_cast<std::size_t>(topology.output_count) * static_cast<std::size_t>(fan_in); ++j)
    w[j] = uniform(rng, -limit, limit);
  return p;
}

Split random_split(std::size_t count, const TrainingOptions& options) {
  options.validate();
  std::vector<std::size_t> order(count);
  for (std::size_t i = 0; i < count; ++i) order[i] = i;
  // Fisher-Yates with our own draws, so a seed gives the same split everywhere.
  std::mt19937_64 rng(options.seed ^ 0x9E3779B97F4A7C15ULL);
  for (std::size_t i = count; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  const auto n_train = static_cast<std::size_t>(std::llround(options.train_fraction * static_cast<double>(count)));
  const auto n_val = std::min(count - n_train, static_cast<std::size_t>(std::llround(
                                                   options.validation_fraction * static_cast<double>(count))));
  Split s;
  s.train.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n_train));
  s.validation.assign(order.begin() + static_cast<std::ptrdiff_t>(n_train),
                      order.begin() + static_cast<std::ptrdiff_t>(n_train + n_val));
  s.test.assign(order.begin() + static_cast<std::ptrdiff_t>(n_train + n_val), order.end());
  return s;
}

double normalised_mse(const CascadeTopology& topology, const std::vector<double>& parameters,
                      const Eigen::MatrixXd& inputs_normalised, const Eigen::MatrixXd& targets_normalised,
                      const std::vector<std::size_t>& indices) {
  if (indices.empty()) return std::numeric_limits<double>::quiet_NaN();
  CascadeEvaluator net(topology);
  Eigen::VectorXd y(topology.output_count);
  double sum = 0.0;
  for (const std::size_t i : indices) {
    net.forward(parameters, inputs_normalised.col(static_cast<Eigen::Index>(i)), y);
    sum += (y - targets_normalised.col(static_cast<Eigen::Index>(i))).squaredNorm();
  }
  return sum / (static_cast<double>(indices.size()) * topology.output_count);
}

namespace {

/// The parameter vector cut into Ceres parameter blocks: one per weight row (a unit's
/// incoming weights) and one per bias vector, in layout order. Small blocks keep Ceres's
/// block-Jacobi preconditioner (CG steps) small; the exact step does not care.
struct ParameterBlocks {
  std::vector<std::size_t> offsets, sizes;
};

ParameterBlocks parameter_blocks(const CascadeTopology& t) {
  ParameterBlocks b;
  const auto add = [&](std::size_t offset, int size, int count) {
    for (int i = 0; i < count; ++i) {
      b.offsets.push_back(offset + static_cast<std::size_t>(i) * static_cast<std::size_t>(size));
      b.sizes.push_back(static_cast<std::size_t>(size));
    }
  };
  for (int l = 0; l <= t.hidden_layer_count; ++l) {
    const bool output = l == t.hidden_layer_count;
    const int units = output ? t.output_count : t.units_per_layer;
    const int fan_in = output ? t.output_fan_in() : t.fan_in(l);
    const std::size_t offset = t.layer_offset(l);
    add(offset, fan_in, units);                                                             // W rows
    add(offset + static_cast<std::size_t>(units) * static_cast<std::size_t>(fan_in), units, 1);  // bias
  }
  return b;
}

/// The residuals of one training sample: net(x) - t, in normalised units. Each block
/// owns its evaluator and scratch, so Ceres may evaluate blocks on several threads.
/// Ceres passes the parameter blocks, which all point into one contiguous vector.
class SampleResidual final : public ceres::CostFunction {
 public:
  SampleResidual(const CascadeTopology& topology, const ParameterBlocks& blocks, Eigen::VectorXd x, Eigen::VectorXd t)
      : net_(topology), blocks_(blocks), x_(std::move(x)), t_(std::move(t)), y_(topology.output_count),
        parameter_count_(topology.parameter_count()) {
    set_num_residuals(topology.output_count);
    for (const std::size_t size : blocks_.sizes) mutable_parameter_block_sizes()->push_back(static_cast<std::int32_t>(size));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    // Block 0 starts the contiguous parameter vector (checked when the problem is built).
    const std::span<const double> p(parameters[0], parameter_count_);
    if (jacobians != nullptr) {
      full_.resize(static_cast<std::size_t>(y_.size()) * parameter_count_);
      net_.forward_with_jacobian(p, x_, y_, full_.data());
      for (std::size_t b = 0; b < blocks_.sizes.size(); ++b) {
        if (jacobians[b] == nullptr) continue;
        for (Eigen::Index i = 0; i < y_.size(); ++i) {
          const double* from = full_.data() + static_cast<std::size_t>(i) * parameter_count_ + blocks_.offsets[b];
          std::copy(from, from + blocks_.sizes[b], jacobians[b] + static_cast<std::size_t>(i) * blocks_.sizes[b]);
        }
      }
    } else {
      net_.forward(p, x_, y_);
    }
    Eigen::Map<Eigen::VectorXd>(residuals, y_.size()) = y_ - t_;
    return y_.allFinite();
  }

 private:
  mutable CascadeEvaluator net_;
  const ParameterBlocks& blocks_;
  Eigen::VectorXd x_, t_;
  mutable Eigen::VectorXd y_;
  mutable std::vector<double> full_;
  std::size_t parameter_count_;
};

/// Early stopping (trainlm's validation check) after each accepted step.
class EarlyStopping final : public ceres::IterationCallback {
 public:
  EarlyStopping(const CascadeTopology& topology, const std::vector<double>& live_parameters,
                const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, const Split& split, int max_fail,
                TrainingReport& report)
      : topology_(topology), live_(live_parameters), x_(x), t_(t), split_(split), max_fail_(max_fail),
        report_(report) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    EpochRecord e;
    e.epoch = static_cast<int>(report_.epochs.size());
    // Ceres's cost is 1/2 sum r^2 over the training residuals.
    e.train_mse = 2.0 * summary.cost /
                  (static_cast<double>(split_.train.size()) * static_cast<double>(topology_.output_count));
    e.validation_mse = normalised_mse(topology_, live_, x_, t_, split_.validation);
    e.test_mse = normalised_mse(topology_, live_, x_, t_, split_.test);
    report_.epochs.push_back(e);
    if (split_.validation.empty()) {
      best_ = live_;
      report_.best_epoch = e.epoch;
      return ceres::SOLVER_CONTINUE;
    }
    if (best_.empty() || e.validation_mse < best_validation_mse_) {
      best_validation_mse_ = e.validation_mse;
      best_ = live_;
      report_.best_epoch = e.epoch;
      fails_ = 0;
    } else if (e.validation_mse > best_validation_mse_) {
      ++fails_;  // equal is neither better nor a failure, as in trainlm
    }
    if (fails_ >= max_fail_) {
      stopped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

  bool stopped() const { return stopped_; }
  const std::vector<double>& best() const { return best_; }

 private:
  const CascadeTopology& topology_;
  const std::vector<double>& live_;
  const Eigen::MatrixXd& x_;
  const Eigen::MatrixXd& t_;
  const Split& split_;
  int max_fail_;
  TrainingReport& report_;
  std::vector<double> best_;
  double best_validation_mse_ = std::numeric_limits<double>::infinity();
  int fails_ = 0;
  bool stopped_ = false;
};

Eigen::MatrixXd normalised(const MinMaxScaler& scaler, const Eigen::MatrixXd& raw) {
  Eigen::MatrixXd out(raw.rows(), raw.cols());
  for (Eigen::Index c = 0; c < raw.cols(); ++c) scaler.apply(raw.col(c), out.col(c));
  return out;
}

}  // namespace

TrainedNetwork train_levenberg_marquardt(const CascadeTopology& topology, const Eigen::MatrixXd& inputs,
                                         const Eigen::MatrixXd& targets, const TrainingOptions& options) {
  topology.validate();
  options.validate();
  if (inputs.rows() != topology.input_count) {
    params::fail_range("inputs rows", "topology.input_count = " + std::to_string(topology.input_count),
                       inputs.rows());
  }
  if (targets.rows() != topology.output_count) {
    params::fail_range("targets rows", "topology.output_count = " + std::to_string(topology.output_count),
                       targets.rows());
  }
  if (targets.cols() != inputs.cols()) {
    params::fail_range("targets columns", "the inputs' sample count " + std::to_string(inputs.cols()),
                       targets.cols());
  }
  if (!inputs.allFinite() || !targets.allFinite()) {
    throw std::invalid_argument("training data: inputs and targets must be finite");
  }
  const auto count = static_cast<std::size_t>(inputs.cols());
  const Split split = random_split(count, options);
  if (split.train.empty() || (options.validation_fraction > 0 && split.validation.empty())) {
    params::fail_range("training data samples", "enough for a non-empty training and validation part",
                       count);
  }
  const auto started = std::chrono::steady_clock::now();

  TrainedNetwork out;
  out.topology = topology;
  out.input_scaler = MinMaxScaler::fit(inputs);
  out.output_scaler = MinMaxScaler::fit(targets);
  const Eigen::MatrixXd x = normalised(out.input_scaler, inputs);
  const Eigen::MatrixXd t = normalised(out.output_scaler, targets);
  std::vector<double> parameters = initial_parameters(topology, options.seed);

  ceres::Problem problem;
  const ParameterBlocks blocks = parameter_blocks(topology);
  if (blocks.offsets.front() != 0 || blocks.offsets.back() + blocks.sizes.back() != parameters.size()) {
    throw std::logic_error("parameter blocks do not tile the parameter vector");
  }
  std::vector<double*> block_pointers;
  for (const std::size_t offset : blocks.offsets) block_pointers.push_back(parameters.data() + offset);
  for (const std::size_t i : split.train) {
    const auto c = static_cast<Eigen::Index>(i);
    problem.AddResidualBlock(new SampleResidual(topology, blocks, x.col(c), t.col(c)), nullptr, block_pointers);
  }

  TrainingReport& report = out.report;
  report.train_count = split.train.size();
  report.validation_count = split.validation.size();
  report.test_count = split.test.size();
  report.parameter_count = parameters.size();
  EarlyStopping stopping(topology, parameters, x, t, split, options.max_fail, report);

  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // One dense parameter block: the normal equations (n_p x n_p) are the cheapest exact
  // LM step; Cholesky through LAPACK.
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver.dense_linear_algebra_library_type = ceres::LAPACK;
  if (options.step_solver == TrainingOptions::StepSolver::kConjugateGradient) {
    solver.linear_solver_type = ceres::CGNR;
    solver.preconditioner_type = ceres::JACOBI;
    // Closer to the exact step than Ceres's defaults (eta 0.1, from 0 iterations): at
    // least 10 and at most 100 CG iterations, relative residual 1e-2.
    solver.min_linear_solver_iterations = 10;
    solver.max_linear_solver_iterations = 100;
    solver.eta = 1e-2;
  }
  solver.initial_trust_region_radius = 1.0 / options.initial_mu;
  solver.max_num_iterations = options.max_epochs;
  solver.gradient_tolerance = options.min_gradient;
  // trainlm has no relative-decrease stop (goal 0): only epochs, min_grad, max_fail.
  solver.function_tolerance = 0.0;
  solver.parameter_tolerance = 0.0;
  solver.num_threads = options.threads;
  solver.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  solver.minimizer_progress_to_stdout = options.verbose;
  solver.update_state_every_iteration = true;
  solver.callbacks.push_back(&stopping);

  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  report.linear_solves = static_cast<int>(summary.iterations.size());
  if (stopping.stopped()) {
    report.stop_reason = "validation stop";
  } else if (summary.termination_type == ceres::NO_CONVERGENCE) {
    report.stop_reason = "max epochs";
  } else if (summary.termination_type == ceres::CONVERGENCE && summary.message.find("Gradient") != std::string::npos) {
    report.stop_reason = "minimum gradient";
  } else {
    report.stop_reason = summary.message;
  }
  if (summary.termination_type == ceres::FAILURE || stopping.best().empty()) {
    throw std::runtime_error("Levenberg-Marquardt training failed: " + summary.message);
  }
  out.parameters = stopping.best();
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace tf::fnn
