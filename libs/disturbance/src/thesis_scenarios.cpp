#include "tf/disturbance/thesis_scenarios.hpp"

#include <memory>

namespace tf::disturbance {

PeriodicWindParams thesis_periodic_wind_fig_3_6() {
  PeriodicWindParams p;
  p.direction_ned = Eigen::Vector3d::UnitX();
  p.mean_speed_mps = 2.5;
  p.amplitude_mps = 2.5;
  p.frequency_hz = 0.1;  // sin(pi t / 5) = sin(2 pi 0.1 t)
  p.phase_rad = 0.0;
  return p;
}

ConstantWrenchParams thesis_scenario_a_force() {
  ConstantWrenchParams p;
  p.force_ned_N = Eigen::Vector3d(5.0, 3.0, 0.0);
  return p;
}

SinusoidalWrenchParams thesis_scenario_a_torque() {
  SinusoidalWrenchParams p;
  p.torque_body_Nm.amplitude = Eigen::Vector3d(2.0, -2.0, 0.0);
  p.torque_body_Nm.frequency_hz = Eigen::Vector3d(1.0, 1.0, 0.0);
  return p;
}

GaussianForceParams thesis_scenario_b_force() {
  GaussianForceParams p;
  p.pulses_ned[0] = {{35.0, 3.0, 10.0}, {20.0, 5.0, 5.0}};
  p.pulses_ned[1] = {{20.0, 10.0, 5.0}, {30.0, 35.0, 4.0}};
  return p;
}

DisturbanceSet make_thesis_scenario_a() {
  DisturbanceSet set;
  set.add("force", std::make_unique<ConstantWrench>(thesis_scenario_a_force()));
  set.add("torque", std::make_unique<SinusoidalWrench>(thesis_scenario_a_torque()));
  return set;
}

DisturbanceSet make_thesis_scenario_b() {
  DisturbanceSet set;
  set.add("wind_force", std::make_unique<GaussianForce>(thesis_scenario_b_force()));
  return set;
}

}  // namespace tf::disturbance
