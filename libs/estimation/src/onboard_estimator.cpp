#include "tf/estimation/onboard_estimator.hpp"

namespace tf::estimation {

OnboardEstimator::OnboardEstimator(const sensors::SensorSuiteParams& suite, double gravity_mps2,
                                   const dynamics::RigidBodyState& truth,
                                   const Eigen::Vector3d& specific_force_body_mps2, std::uint64_t suite_seed,
                                   std::uint64_t filter_seed, const InitialUncertainty& initial)
    : suite_(suite, suite_seed), estimator_(suite, gravity_mps2, truth, filter_seed, initial) {
  suite_.sample(0, truth, specific_force_body_mps2);
  feed();
}

void OnboardEstimator::tick(const dynamics::RigidBodyState& truth, const Eigen::Vector3d& specific_force_body_mps2) {
  ++tick_;
  suite_.sample(tick_, truth, specific_force_body_mps2);
  feed();
}

void OnboardEstimator::feed() {
  estimator_.on_imu(suite_.imu());
  for (const auto& z : suite_.delivered()) estimator_.on_aiding(z);
}

}  // namespace tf::estimation
