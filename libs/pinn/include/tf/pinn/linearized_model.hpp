#pragma once
// The linearised quadrotor model (3.2) as an inverse model, "Model 1" of Table 3.3:
//   v_dot_z = -T/m + g      =>  T   = m (g - v_dot_z)      (NED, hover linearisation)
//   w_dot_i = tau_i / J_ii  =>  tau = diag(J) w_dot
// then the exact inverse mixer (2.4) gives squared rotor speeds and
// u_j = w_j^2 / w_max^2 (clamped to [0, 1]) the normalised commands. The horizontal rows
// of (3.2) only fix the attitude, which is an input here, so they carry no information
// about u.
#include <vector>

#include "tf/dataset/feature_table.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::pinn {

/// Predictions, row-major rows x 4.
std::vector<double> linearized_model_predict(const dataset::FeatureTable& table, const dynamics::VehicleParams& vehicle);

}  // namespace tf::pinn
