#include "tf/sim/run_record.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "tf/math/so3.hpp"
#include "tf/sim/tracking_accumulator.hpp"

namespace tf::sim {

TrackingMetrics tracking_metrics(const std::vector<StepRecord>& rows) {
  // The running form's sums are exact, so this equals what a service accumulates step by step.
  TrackingAccumulator acc;
  for (const auto& r : rows) acc.add(r);
  return acc.metrics();
}

namespace {
void put(std::ostream& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  out << buf;
}
void put3(std::ostream& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) put(out, v[i]);
}
}  // namespace

void write_csv(std::ostream& out, const std::vector<StepRecord>& rows) {
  out << "step,time_s"
         ",p_n_m,p_e_m,p_d_m,v_n_mps,v_e_mps,v_d_mps,roll_rad,pitch_rad,yaw_rad,w_x_radps,w_y_radps,w_z_radps"
         ",meas_p_n_m,meas_p_e_m,meas_p_d_m"
         ",ref_p_n_m,ref_p_e_m,ref_p_d_m,ref_yaw_rad"
         ",err_n_m,err_e_m,err_d_m"
         ",thrust_N,tau_x_Nm,tau_y_Nm,tau_z_Nm,cmd_w1_radps,cmd_w2_radps,cmd_w3_radps,cmd_w4_radps"
         ",w1_radps,w2_radps,w3_radps,w4_radps"
         ",dist_f_n_N,dist_f_e_N,dist_f_d_N,dist_tau_x_Nm,dist_tau_y_Nm,dist_tau_z_Nm,thrust_ratio"
         ",wind_n_mps,wind_e_mps,wind_d_mps"
         ",mass_est_kg,J_est_xx_kgm2,J_est_yy_kgm2,J_est_zz_kgm2,true_mass_kg,att_err_rad"
         ",comp_f_n_N,comp_f_e_N,comp_f_d_N,comp_tau_x_Nm,comp_tau_y_Nm,comp_tau_z_Nm"
         ",esn_pred_f_n_N,esn_pred_f_e_N,esn_pred_f_d_N,esn_pred_tau_x_Nm,esn_pred_tau_y_Nm,esn_pred_tau_z_Nm"
         ",esn_label_valid,esn_label_f_n_N,esn_label_f_e_N,esn_label_f_d_N"
         ",esn_label_tau_x_Nm,esn_label_tau_y_Nm,esn_label_tau_z_Nm,esn_version\n";
  for (const auto& r : rows) {
    out << r.step;
    put(out, r.time_s);
    put3(out, r.truth.position_ned_m);
    put3(out, r.truth.velocity_ned_mps);
    put3(out, math::euler_zyx_from_rotation(r.truth.R_ned_from_body));
    put3(out, r.truth.angular_velocity_body_radps);
    put3(out, r.measured.position_ned_m);
    put3(out, r.reference_position_ned_m);
    put(out, r.reference_yaw_rad);
    put3(out, r.truth.position_ned_m - r.reference_position_ned_m);
    put(out, r.command.thrust_torque.thrust_N);
    put3(out, r.command.thrust_torque.torque_body_Nm);
    for (double w : r.command.rotor_speed_cmd_radps) put(out, w);
    for (double w : r.rotor_speed_radps) put(out, w);
    put3(out, r.disturbance.force_ned_N);
    put3(out, r.disturbance.torque_body_Nm);
    put(out, r.disturbance.thrust_ratio);
    put3(out, r.disturbance.wind_velocity_ned_mps);
    put(out, r.mass_estimate_kg);
    put3(out, r.inertia_estimate_diag_kgm2);
    put(out, r.true_mass_kg);
    put(out, r.attitude_error_angle_rad);
    put3(out, r.compensation_force_ned_N);
    put3(out, r.compensation_torque_body_Nm);
    put3(out, r.esn_prediction_force_ned_N);
    put3(out, r.esn_prediction_torque_body_Nm);
    out << ',' << (r.esn_label_valid ? 1 : 0);
    put3(out, r.esn_label_force_ned_N);
    put3(out, r.esn_label_torque_body_Nm);
    out << ',' << r.esn_version;
    out << '\n';
  }
}

namespace {
void put_hex(std::ostream& out, const double* v, std::size_t n) {
  char buf[40];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, " %a", v[i]);
    out << buf;
  }
}
void put_state_hex(std::ostream& out, const dynamics::RigidBodyState& s) {
  put_hex(out, s.position_ned_m.data(), 3);
  put_hex(out, s.velocity_ned_mps.data(), 3);
  put_hex(out, s.R_ned_from_body.data(), 9);
  put_hex(out, s.angular_velocity_body_radps.data(), 3);
}
}  // namespace

void write_exact_trace_header(std::ostream& out) {
  out << "# step time | truth p v R w | measured p v R w | thrust torque rotor_cmd | force torque ratio wind\n";
}

void write_exact_trace_row(std::ostream& out, const StepRecord& r) {
  out << r.step;
  put_hex(out, &r.time_s, 1);
  out << " |";
  put_state_hex(out, r.truth);
  out << " |";
  put_state_hex(out, r.measured);
  out << " |";
  put_hex(out, &r.command.thrust_torque.thrust_N, 1);
  put_hex(out, r.command.thrust_torque.torque_body_Nm.data(), 3);
  put_hex(out, r.command.rotor_speed_cmd_radps.data(), 4);
  out << " |";
  put_hex(out, r.disturbance.force_ned_N.data(), 3);
  put_hex(out, r.disturbance.torque_body_Nm.data(), 3);
  put_hex(out, &r.disturbance.thrust_ratio, 1);
  put_hex(out, r.disturbance.wind_velocity_ned_mps.data(), 3);
  out << '\n';
}

void write_exact_trace(std::ostream& out, const std::vector<StepRecord>& rows) {
  write_exact_trace_header(out);
  for (const auto& r : rows) write_exact_trace_row(out, r);
}

namespace {
bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }
bool same_state(const dynamics::RigidBodyState& a, const dynamics::RigidBodyState& b) {
  return same_bits(a.position_ned_m.data(), b.position_ned_m.data(), 3) &&
         same_bits(a.velocity_ned_mps.data(), b.velocity_ned_mps.data(), 3) &&
         same_bits(a.R_ned_from_body.data(), b.R_ned_from_body.data(), 9) &&
         same_bits(a.angular_velocity_body_radps.data(), b.angular_velocity_body_radps.data(), 3);
}
}  // namespace

bool identical(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b, std::string* first_difference) {
  auto differ = [&](const std::string& what) {
    if (first_difference) *first_difference = what;
    return false;
  };
  if (a.size() != b.size()) return differ("row count " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto& x = a[i];
    const auto& y = b[i];
    const std::string at = "step " + std::to_string(x.step) + ": ";
    if (x.step != y.step || std::memcmp(&x.time_s, &y.time_s, sizeof(double)) != 0) return differ(at + "time");
    if (!same_state(x.truth, y.truth)) return differ(at + "true state");
    if (!same_state(x.measured, y.measured)) return differ(at + "measured state");
    if (!same_bits(&x.command.thrust_torque.thrust_N, &y.command.thrust_torque.thrust_N, 1) ||
        !same_bits(x.command.thrust_torque.torque_body_Nm.data(), y.command.thrust_torque.torque_body_Nm.data(), 3) ||
        !same_bits(x.command.rotor_speed_cmd_radps.data(), y.command.rotor_speed_cmd_radps.data(), 4))
      return differ(at + "command");
    if (!same_bits(x.disturbance.force_ned_N.data(), y.disturbance.force_ned_N.data(), 3) ||
        !same_bits(x.disturbance.torque_body_Nm.data(), y.disturbance.torque_body_Nm.data(), 3) ||
        !same_bits(&x.disturbance.thrust_ratio, &y.disturbance.thrust_ratio, 1) ||
        !same_bits(x.disturbance.wind_velocity_ned_mps.data(), y.disturbance.wind_velocity_ned_mps.data(), 3))
      return differ(at + "disturbance");
  }
  return true;
}

}  // namespace tf::sim
