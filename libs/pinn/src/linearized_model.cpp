#include "tf/pinn/linearized_model.hpp"

#include <algorithm>

#include "tf/dynamics/mixer.hpp"

namespace tf::pinn {

std::vector<double> linearized_model_predict(const dataset::FeatureTable& table, const dynamics::VehicleParams& vehicle) {
  namespace col = dataset::column;
  const dynamics::Mixer mixer(vehicle);
  const double w_max_sq = vehicle.rotor.max_speed_radps * vehicle.rotor.max_speed_radps;
  std::vector<double> out;
  out.reserve(table.rows() * 4);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    dynamics::ThrustTorque wrench;
    wrench.thrust_N = vehicle.mass_kg * (vehicle.gravity_mps2 - table.feature(r, col::kAccelerationNed + 2));
    for (int i = 0; i < 3; ++i)
      wrench.torque_body_Nm[i] =
          vehicle.inertia_kgm2(i, i) * table.feature(r, col::kAngularAccelBody + static_cast<std::size_t>(i));
    const auto w2 = mixer.speeds_squared(wrench);
    for (double s : w2) out.push_back(std::clamp(s / w_max_sq, 0.0, 1.0));
  }
  return out;
}

}  // namespace tf::pinn
