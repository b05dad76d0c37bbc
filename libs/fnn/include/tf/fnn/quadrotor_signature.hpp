#pragma once
// The names a quadrotor residual model's inputs and outputs carry in its file: the
// ESN's input encoding u = [p_z, v, eta, w] (thesis 5.12b, tf::esn::encode_input, in
// that order) and the label/prediction y = [f_a (NED); tau_a (body)] (5.5, 5.12b). A
// model trained on anything else is refused at load time.
#include <string>
#include <vector>

namespace tf::fnn {

inline const std::vector<std::string>& quadrotor_input_names() {
  static const std::vector<std::string> names{
      "position_d_ned_m",           "velocity_n_ned_mps",         "velocity_e_ned_mps",  "velocity_d_ned_mps",
      "roll_rad",                   "pitch_rad",                  "yaw_rad",             "angular_velocity_x_body_radps",
      "angular_velocity_y_body_radps", "angular_velocity_z_body_radps"};
  return names;
}

inline const std::vector<std::string>& quadrotor_output_names() {
  static const std::vector<std::string> names{"force_n_ned_N",    "force_e_ned_N",    "force_d_ned_N",
                                              "torque_x_body_Nm", "torque_y_body_Nm", "torque_z_body_Nm"};
  return names;
}

}  // namespace tf::fnn
