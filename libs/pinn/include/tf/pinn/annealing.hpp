#pragma once
// The weight lambda_LM of the local-monotonicity loss per epoch: the cyclical annealing
// scheduler of thesis (3.4) (an inverse of Fu et al.'s KL schedule [74]) or a constant.
//   beta = mod(k, ceil(T/M)) / ceil(T/M)
//   lambda = lambda_max                      if beta <= R
//          = (1 - beta) / (1 - R) lambda_max if beta > R
// k is the epoch index (0-based), T the number of epochs, M the number of cycles and R
// the share of each cycle spent at lambda_max. Thesis Fig. 3.3: (M, R, lambda_max, T) =
// (5, 0.5, 0.1, 300).
#include <cstdint>

namespace tf::pinn {

struct LambdaSchedule {
  enum class Kind { kCyclical, kConstant };
  Kind kind = Kind::kCyclical;
  std::uint32_t cycles = 5;     ///< M >= 1
  double hold_ratio = 0.5;      ///< R in [0, 1)
  double lambda_max = 0.1;      ///< >= 0
  std::uint32_t epochs = 300;   ///< T >= 1

  /// Throws std::invalid_argument naming the field and the accepted range.
  void validate() const;
  /// lambda_LM at epoch k (k >= T continues the cycles).
  double at(std::uint32_t epoch) const;
};

}  // namespace tf::pinn
