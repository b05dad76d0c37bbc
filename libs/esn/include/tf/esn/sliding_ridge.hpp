#pragma once
// Sliding-window ridge regression for the ESN readout (thesis (5.3), Algorithm 2
// TrainESN), retrained from the whole window every step and exact (no recursive
// least-squares approximation).
//
// With the window's features X (F x n, one column per sample), labels Y (N_y x n), the
// sample weights Om = diag(beta^age) (age 0 = newest; beta = 1 gives (5.3) as printed)
// and lambda > 0, the readout minimises
//     sum_i beta^age_i |W x_i - y_i|^2 + lambda |W|_F^2,
// whose solution has two equal closed forms (push-through identity, D = Om^(1/2)):
//     primal  W^T = (X Om X^T + lambda I_F)^-1 X Om Y^T            (F x F system)
//     dual    W^T = X D (D X^T X D + lambda I_n)^-1 D Y^T          (n x n system)
// The dual is used when the window is shorter than the feature vector (N_b < F, e.g.
// Table 5.1 with N_b = 20 < 101), the primal otherwise; both systems are symmetric
// positive definite (>= lambda I) and are solved by a blocked Cholesky factorisation
// whose Eigen calls are tiled so that no size needs heap scratch space.
//
// Incremental state:
//  - dual: the raw Gram matrix G = X^T X, slot-indexed. A new sample only changes its
//    own row and column, computed exactly as n dot products; G is never accumulated, so
//    there is no drift. Forgetting enters only through D, applied when the system
//    D G D + lambda I is assembled for each solve (ages change every step, so the
//    scaled system is rebuilt; n^2 work next to the n^3/3 of the factorisation).
//  - primal: A = X Om X^T and C = Y Om X^T, updated by rank-one terms: on each push
//    A <- beta A + x x^T - beta^N_b x_old x_old^T (the evicted sample, when full), and
//    likewise C. Because those adds and removes round, A and C are rebuilt from the
//    window every primal_refresh_period pushes.
// The residual reported per retrain uses, in the dual form, W X = Y - lambda Z^T D^-1
// (from K Z = D Y^T), which costs O(n N_y).
// push() and train() allocate nothing.
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "tf/esn/readout_config.hpp"
#include "tf/esn/sample_window.hpp"
#include "tf/esn/types.hpp"

namespace tf::esn {

enum class RidgeForm { kPrimal, kDual };

/// Largest output count of a readout (fixed so reports need no heap).
inline constexpr int kMaxOutputs = 16;
using OutputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxOutputs, 1>;

/// What one retrain found. Timing is the caller's business (this library has no clock).
struct TrainReport {
  /// False if the factorisation failed (only possible with non-finite data); the
  /// previous weights are then kept.
  bool solved = false;
  RidgeForm form = RidgeForm::kDual;
  int samples = 0;
  /// Step of the newest sample in the window.
  std::uint64_t trained_through_step = 0;
  /// sqrt(mean over the window and the outputs of (W x_i - y_i)^2), unweighted (no
  /// forgetting weights), with the new weights. Mixes N and N m when used on the
  /// quadrotor outputs; the per-output values separate them.
  double residual_rms = std::numeric_limits<double>::quiet_NaN();
  OutputVector residual_rms_per_output;
  /// 2-norm condition number of the regularised matrix actually factorised (primal
  /// A + lambda I or dual D G D + lambda I), estimated by condition_iterations power
  /// iterations for the largest eigenvalue and inverse iterations (with the Cholesky
  /// factor) for the smallest. Both Rayleigh quotients converge from inside the
  /// spectrum, so the estimate is a lower bound of the true value; the smallest
  /// eigenvalue is >= lambda, so the true value is <= largest_eigenvalue / lambda.
  double condition_number = std::numeric_limits<double>::quiet_NaN();
  double largest_eigenvalue = std::numeric_limits<double>::quiet_NaN();
  double smallest_eigenvalue = std::numeric_limits<double>::quiet_NaN();
};

class SlidingRidge {
 public:
  /// Validates `config` and the sizes (1 <= output_count <= kMaxOutputs) and
  /// preallocates everything.
  SlidingRidge(int feature_count, int output_count, const ReadoutConfig& config);

  /// Adds one (features, label) pair for `step`, evicting the oldest when full.
  void push(const Eigen::Ref<const Eigen::VectorXd>& features, const Eigen::Ref<const Eigen::VectorXd>& label,
            std::uint64_t step);
  /// True once the window holds at least config.effective_min_train_samples() pairs.
  bool ready() const { return window_.size() >= min_train_samples_; }
  /// Solves (5.3) over the current window. If !ready() nothing is solved and the
  /// returned report has solved == false.
  const TrainReport& train();
  /// Empties the window and zeroes the weights.
  void clear();

  RidgeForm form() const { return form_; }
  int feature_count() const { return feature_count_; }
  int output_count() const { return output_count_; }
  const ReadoutConfig& config() const { return config_; }
  /// output_count x feature_count, row-major; zero until the first successful train().
  const ReadoutMatrix& weights() const { return weights_; }
  const SampleWindow& window() const { return window_; }
  const TrainReport& last_report() const { return report_; }
  /// beta^age of the pair in `slot` (1 without forgetting).
  double sample_weight(int slot) const { return beta_pow_(window_.age(slot)); }

 private:
  void rebuild_primal();
  void solve_dual(int n);
  void solve_primal();
  /// Power iterations on the lower triangle of system_(0:m, 0:m): Rayleigh quotient.
  double largest_eigenvalue(int m);
  void residuals(int n);

  ReadoutConfig config_;
  int feature_count_;
  int output_count_;
  int min_train_samples_;
  RidgeForm form_;
  SampleWindow window_;
  Eigen::VectorXd beta_pow_;       // beta^a, a = 0..N_b
  Eigen::VectorXd sqrt_beta_pow_;  // beta^(a/2), a = 0..N_b
  // Dual: raw Gram matrix (N_b x N_b) and per-slot sqrt weights.
  Eigen::MatrixXd gram_;
  Eigen::VectorXd gram_column_;
  Eigen::VectorXd slot_scale_;
  // Primal: A = X Om X^T (lower triangle used) and C = Y Om X^T.
  Eigen::MatrixXd primal_xx_;
  ReadoutMatrix primal_yx_;
  int pushes_since_refresh_ = 0;
  // Solve workspace: the regularised system (factorised in place), its right-hand
  // sides, and two vectors for the condition estimate.
  Eigen::MatrixXd system_;
  Eigen::MatrixXd rhs_;
  Eigen::VectorXd probe_start_;
  Eigen::VectorXd probe_v_;
  Eigen::VectorXd probe_w_;
  OutputVector prediction_;
  ReadoutMatrix weights_;
  TrainReport report_;
};

}  // namespace tf::esn
