#include "tf/esn/sliding_ridge.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "dense_kernels.hpp"
#include "validation.hpp"

namespace tf::esn {
namespace {

RidgeForm choose_form(const ReadoutConfig& config, int feature_count) {
  switch (config.form) {
    case RidgeFormChoice::kPrimal:
      return RidgeForm::kPrimal;
    case RidgeFormChoice::kDual:
      return RidgeForm::kDual;
    case RidgeFormChoice::kAuto:
      break;
  }
  return config.window_samples < feature_count ? RidgeForm::kDual : RidgeForm::kPrimal;
}

/// Validates before any member is sized from the configuration.
const ReadoutConfig& validated(const ReadoutConfig& config) {
  config.validate();
  return config;
}

}  // namespace

SlidingRidge::SlidingRidge(int feature_count, int output_count, const ReadoutConfig& config)
    : config_(validated(config)),
      feature_count_(feature_count),
      output_count_(output_count),
      min_train_samples_(config.effective_min_train_samples()),
      form_(choose_form(config, feature_count)),
      window_(feature_count, output_count, config.window_samples) {
  detail::require_int("SlidingRidge output_count", output_count, 1, kMaxOutputs);
  const int nb = config_.window_samples;
  beta_pow_.resize(nb + 1);
  sqrt_beta_pow_.resize(nb + 1);
  for (int a = 0; a <= nb; ++a) {
    beta_pow_(a) = std::pow(config_.forgetting_factor, a);
    sqrt_beta_pow_(a) = std::pow(config_.forgetting_factor, 0.5 * a);
  }
  const int system_size = form_ == RidgeForm::kDual ? nb : feature_count;
  if (form_ == RidgeForm::kDual) {
    gram_ = Eigen::MatrixXd::Zero(nb, nb);
    gram_column_ = Eigen::VectorXd::Zero(nb);
    slot_scale_ = Eigen::VectorXd::Ones(nb);
  } else {
    primal_xx_ = Eigen::MatrixXd::Zero(feature_count, feature_count);
    primal_yx_ = ReadoutMatrix::Zero(output_count, feature_count);
  }
  system_ = Eigen::MatrixXd::Zero(system_size, system_size);
  rhs_ = Eigen::MatrixXd::Zero(system_size, output_count);
  // Fixed pseudo-random start vector for the eigenvalue probes: a deterministic vector
  // with no structure is unlikely to be orthogonal to the extreme eigenvectors.
  std::mt19937_64 rng(0x5eed5eedULL);
  probe_start_.resize(system_size);
  for (Eigen::Index i = 0; i < probe_start_.size(); ++i) {
    probe_start_(i) = 0.5 + static_cast<double>(rng() >> 11) * 0x1.0p-53;
  }
  probe_v_ = Eigen::VectorXd::Zero(system_size);
  probe_w_ = Eigen::VectorXd::Zero(system_size);
  prediction_.setZero(output_count);
  weights_ = ReadoutMatrix::Zero(output_count, feature_count);
  report_.residual_rms_per_output.setConstant(output_count, std::numeric_limits<double>::quiet_NaN());
  report_.form = form_;
}

void SlidingRidge::clear() {
  window_.clear();
  weights_.setZero();
  if (form_ == RidgeForm::kPrimal) {
    primal_xx_.setZero();
    primal_yx_.setZero();
    pushes_since_refresh_ = 0;
  }
  report_ = TrainReport{};
  report_.form = form_;
  report_.residual_rms_per_output.setConstant(output_count_, std::numeric_limits<double>::quiet_NaN());
}

void SlidingRidge::push(const Eigen::Ref<const Eigen::VectorXd>& features, const Eigen::Ref<const Eigen::VectorXd>& label,
                        std::uint64_t step) {
  if (features.size() != feature_count_ || label.size() != output_count_) {
    throw std::invalid_argument("SlidingRidge::push: feature or label size differs from the readout's");
  }
  const bool forgetting = config_.forgetting_factor < 1.0;
  if (form_ == RidgeForm::kPrimal) {
    // Age every stored sample by one step, then remove the evicted one (its weight has
    // become beta^N_b) and add the new one with weight 1.
    if (forgetting) {
      primal_xx_.triangularView<Eigen::Lower>() *= config_.forgetting_factor;
      primal_yx_ *= config_.forgetting_factor;
    }
    if (window_.full()) {
      const int old = window_.next_slot();
      const double w_old = beta_pow_(config_.window_samples);
      const auto x_old = window_.features().col(old);
      primal_xx_.selfadjointView<Eigen::Lower>().rankUpdate(x_old, -w_old);
      for (int o = 0; o < output_count_; ++o) {
        primal_yx_.row(o) -= (w_old * window_.labels()(o, old)) * x_old.transpose();
      }
    }
  }
  const int slot = window_.push(features, label, step);
  const auto x = window_.features().col(slot);
  if (form_ == RidgeForm::kPrimal) {
    if (++pushes_since_refresh_ >= config_.primal_refresh_period) {
      rebuild_primal();
    } else {
      primal_xx_.selfadjointView<Eigen::Lower>().rankUpdate(x, 1.0);
      for (int o = 0; o < output_count_; ++o) {
        primal_yx_.row(o) += label(o) * x.transpose();
      }
    }
  } else {
    // Only the new sample's row/column of G = X^T X changes: n fresh dot products.
    const int n = window_.size();
    gram_column_.head(n).noalias() = window_.features().leftCols(n).transpose() * x;
    gram_.col(slot).head(n) = gram_column_.head(n);
    gram_.row(slot).head(n) = gram_column_.head(n).transpose();
  }
}

void SlidingRidge::rebuild_primal() {
  primal_xx_.setZero();
  primal_yx_.setZero();
  for (int slot = 0; slot < window_.size(); ++slot) {
    const double w = sample_weight(slot);
    const auto x = window_.features().col(slot);
    primal_xx_.selfadjointView<Eigen::Lower>().rankUpdate(x, w);
    for (int o = 0; o < output_count_; ++o) {
      primal_yx_.row(o) += (w * window_.labels()(o, slot)) * x.transpose();
    }
  }
  pushes_since_refresh_ = 0;
}

const TrainReport& SlidingRidge::train() {
  report_.solved = false;
  if (!ready()) {
    return report_;
  }
  const int n = window_.size();
  if (form_ == RidgeForm::kDual) {
    solve_dual(n);
  } else {
    solve_primal();
  }
  if (report_.solved) {
    report_.samples = n;
    report_.trained_through_step = window_.newest_step();
    residuals(n);
  }
  return report_;
}

double SlidingRidge::largest_eigenvalue(int m) {
  if (config_.condition_iterations == 0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const auto system = system_.topLeftCorner(m, m);
  auto v = probe_v_.head(m);
  auto w = probe_w_.head(m);
  v = probe_start_.head(m);  // (normalized() would return a heap temporary)
  v /= v.norm();
  double rayleigh = 0.0;
  for (int it = 0; it < config_.condition_iterations; ++it) {
    w.noalias() = system.selfadjointView<Eigen::Lower>() * v;
    rayleigh = v.dot(w);
    v = w / w.norm();
  }
  return rayleigh;
}

void SlidingRidge::solve_dual(int n) {
  const double lambda = config_.ridge_lambda;
  for (int slot = 0; slot < n; ++slot) {
    slot_scale_(slot) = sqrt_beta_pow_(window_.age(slot));
  }
  // Lower triangle of K = D G D + lambda I, and the right-hand sides D Y^T.
  for (int j = 0; j < n; ++j) {
    const int len = n - j;
    system_.col(j).segment(j, len) =
        (slot_scale_(j) * slot_scale_.segment(j, len).array() * gram_.col(j).segment(j, len).array()).matrix();
    system_(j, j) += lambda;
    for (int o = 0; o < output_count_; ++o) {
      rhs_(j, o) = slot_scale_(j) * window_.labels()(o, j);
    }
  }
  const double lambda_max = largest_eigenvalue(n);

  auto factor = system_.topLeftCorner(n, n);
  if (!detail::cholesky_in_place(factor)) {
    return;
  }
  for (int o = 0; o < output_count_; ++o) {
    detail::cholesky_solve_in_place(factor, rhs_.col(o).head(n));  // Z = K^-1 D Y^T
  }
  // W^T = X (D Z), an (F x n)(n x N_y) product.
  for (int i = 0; i < n; ++i) {
    rhs_.row(i) *= slot_scale_(i);
  }
  weights_.setZero();
  detail::add_product_tiled(weights_.transpose(), window_.features().leftCols(n), rhs_.topRows(n), 1.0);
  report_.solved = true;
  report_.form = RidgeForm::kDual;
  report_.largest_eigenvalue = lambda_max;
  // Inverse iterations with the factor for the smallest eigenvalue.
  if (config_.condition_iterations > 0) {
    auto v = probe_v_.head(n);
    auto w = probe_w_.head(n);
    v = probe_start_.head(n);
    v /= v.norm();
    double rayleigh_inverse = 0.0;
    for (int it = 0; it < config_.condition_iterations; ++it) {
      w = v;
      detail::cholesky_solve_in_place(factor, w);
      rayleigh_inverse = v.dot(w);
      v = w / w.norm();
    }
    report_.smallest_eigenvalue = 1.0 / rayleigh_inverse;
    report_.condition_number = lambda_max * rayleigh_inverse;
  }
}

void SlidingRidge::solve_primal() {
  const int f = feature_count_;
  system_.triangularView<Eigen::Lower>() = primal_xx_.triangularView<Eigen::Lower>();
  system_.diagonal().array() += config_.ridge_lambda;
  for (int o = 0; o < output_count_; ++o) {
    rhs_.col(o) = primal_yx_.row(o).transpose();
  }
  const double lambda_max = largest_eigenvalue(f);

  if (!detail::cholesky_in_place(system_)) {
    return;
  }
  for (int o = 0; o < output_count_; ++o) {
    detail::cholesky_solve_in_place(system_, rhs_.col(o));
    weights_.row(o) = rhs_.col(o).transpose();
  }
  report_.solved = true;
  report_.form = RidgeForm::kPrimal;
  report_.largest_eigenvalue = lambda_max;
  if (config_.condition_iterations > 0) {
    auto& v = probe_v_;
    auto& w = probe_w_;
    v = probe_start_;
    v /= v.norm();
    double rayleigh_inverse = 0.0;
    for (int it = 0; it < config_.condition_iterations; ++it) {
      w = v;
      detail::cholesky_solve_in_place(system_, w);
      rayleigh_inverse = v.dot(w);
      v = w / w.norm();
    }
    report_.smallest_eigenvalue = 1.0 / rayleigh_inverse;
    report_.condition_number = lambda_max * rayleigh_inverse;
  }
}

void SlidingRidge::residuals(int n) {
  auto& sum_sq = report_.residual_rms_per_output;
  sum_sq.setZero(output_count_);
  if (form_ == RidgeForm::kDual) {
    // From (D G D + lambda I) Z = D Y^T: G D Z = Y^T - lambda D^-1 Z, and G D Z holds the
    // window predictions (W X)^T, so the residual of sample i is -lambda z_i / d_i
    // (rhs_ holds d_i z_i): O(n N_y) instead of O(n^2 N_y).
    const double lambda = config_.ridge_lambda;
    for (int i = 0; i < n; ++i) {
      const double scale = -lambda / (slot_scale_(i) * slot_scale_(i));
      for (int o = 0; o < output_count_; ++o) {
        const double r = scale * rhs_(i, o);
        sum_sq(o) += r * r;
      }
    }
  } else {
    for (int i = 0; i < n; ++i) {
      prediction_.noalias() = weights_ * window_.features().col(i);
      for (int o = 0; o < output_count_; ++o) {
        const double r = prediction_(o) - window_.labels()(o, i);
        sum_sq(o) += r * r;
      }
    }
  }
  report_.residual_rms = std::sqrt(sum_sq.sum() / (static_cast<double>(n) * output_count_));
  sum_sq = (sum_sq / static_cast<double>(n)).cwiseSqrt();
}

}  // namespace tf::esn
