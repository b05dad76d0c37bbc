#include "truth_model.hpp"

#include <cmath>

namespace tf::estimation::testing {

std::vector<TruthTick> wander_truth(double imu_rate_hz, std::uint64_t ticks) {
  const double dt = 1.0 / imu_rate_hz;
  std::vector<TruthTick> out;
  out.reserve(ticks + 1);
  NavState x;
  x.position_ned_m = Eigen::Vector3d(0, 0, -5);
  for (std::uint64_t k = 0; k <= ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Eigen::Vector3d w(0.4 * std::sin(0.7 * t), 0.3 * std::cos(0.5 * t), 0.2 * std::sin(0.23 * t) + 0.05);
    // A bounded acceleration that also pulls back towards the start (spring), in NED.
    const Eigen::Vector3d a_ned = Eigen::Vector3d(0.8 * std::sin(0.9 * t), 0.6 * std::cos(0.6 * t), 0.3 * std::sin(1.1 * t)) -
                                  0.2 * (x.position_ned_m - Eigen::Vector3d(0, 0, -5)) - 0.6 * x.velocity_ned_mps;
    TruthTick tick;
    tick.state.position_ned_m = x.position_ned_m;
    tick.state.velocity_ned_mps = x.velocity_ned_mps;
    tick.state.R_ned_from_body = x.R_ned_from_body;
    tick.state.angular_velocity_body_radps = w;
    tick.specific_force_body_mps2 = x.R_ned_from_body.transpose() * (a_ned - Eigen::Vector3d(0, 0, kGravity_mps2));
    out.push_back(tick);
    sensors::ImuSample u;
    u.angular_velocity_body_radps = w;
    u.specific_force_body_mps2 = tick.specific_force_body_mps2;
    x = propagate_nominal(x, u, dt, kGravity_mps2);
  }
  return out;
}

sensors::SensorSuiteParams test_suite() {
  return sensors::outdoor_rtk_suite();
}

}  // namespace tf::estimation::testing
