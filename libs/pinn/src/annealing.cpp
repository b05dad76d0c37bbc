#include "tf/pinn/annealing.hpp"

#include "tf/params/checks.hpp"

namespace tf::pinn {

void LambdaSchedule::validate() const {
  params::require_int("LambdaSchedule.cycles", cycles, 1, 1000000);
  if (!(hold_ratio >= 0.0 && hold_ratio < 1.0)) params::fail_range("LambdaSchedule.hold_ratio", "[0, 1)", hold_ratio);
  params::require_closed("LambdaSchedule.lambda_max", lambda_max, 0.0, 1e6);
  params::require_int("LambdaSchedule.epochs", epochs, 1, 100000000);
}

double LambdaSchedule::at(std::uint32_t epoch) const {
  if (kind == Kind::kConstant) return lambda_max;
  // ceil(T / M) in integers.
  const std::uint32_t period = (epochs + cycles - 1) / cycles;
  const double beta = static_cast<double>(epoch % period) / static_cast<double>(period);
  return beta > hold_ratio ? (1.0 - beta) / (1.0 - hold_ratio) * lambda_max : lambda_max;
}

}  // namespace tf::pinn
