#pragma once
// Synthetic flights for the ESN tests: a rigid body stepped with the exact discrete
// scheme the labels (5.5) assume (force, torque and therefore v' and w' held constant
// over each sample interval), flown by a small geometric controller along the thesis'
// figure-8 (5.6.3) and pushed by a known disturbance. Because the accelerations are
// constant over each step, the finite differences of (5.5) recover the disturbance to
// rounding error.
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "tf/esn/label_maker.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/math/so3.hpp"

namespace tf::esn::test {

/// f_a(t) = force_constant + force_amplitude sin(2 pi force_frequency t), likewise tau_a.
struct KnownDisturbance {
  Eigen::Vector3d force_constant_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_amplitude_ned_N = Eigen::Vector3d::Zero();
  double force_frequency_hz = 0.0;
  Eigen::Vector3d torque_constant_body_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_amplitude_body_Nm = Eigen::Vector3d::Zero();
  double torque_frequency_hz = 0.0;

  Wrench6 at(double t_s) const {
    Wrench6 w;
    w.head<3>() = force_constant_ned_N + force_amplitude_ned_N * std::sin(2.0 * std::numbers::pi * force_frequency_hz * t_s);
    w.tail<3>() =
        torque_constant_body_Nm + torque_amplitude_body_Nm * std::sin(2.0 * std::numbers::pi * torque_frequency_hz * t_s);
    return w;
  }
};

/// Thesis 5.6.3: f_a = [5, 3, 0] N, tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m.
inline KnownDisturbance thesis_scenario_a() {
  KnownDisturbance d;
  d.force_constant_ned_N = Eigen::Vector3d(5.0, 3.0, 0.0);
  d.torque_amplitude_body_Nm = Eigen::Vector3d(2.0, -2.0, 0.0);
  d.torque_frequency_hz = 1.0;
  return d;
}

/// Thesis 5.6.3 vehicle: m = 2.95 kg, J = diag(0.5, 0.5, 0.5), T_s = 0.02 s.
inline NominalModel thesis_vehicle() {
  NominalModel m;
  m.mass_kg = 2.95;
  m.inertia_kgm2 = Eigen::Vector3d(0.5, 0.5, 0.5).asDiagonal();
  m.gravity_mps2 = 9.81;
  m.sample_time_s = 0.02;
  return m;
}

struct FlightLog {
  /// states[k] at t = k T_s, step = k.
  std::vector<StateSample> states;
  /// wrenches[k] is held over [k, k+1]; the learner receives it with states[k+1].
  std::vector<AppliedWrench> wrenches;
  /// The true disturbance held over [k, k+1].
  std::vector<Wrench6> disturbances;
};

/// Flies `steps` samples of the figure-8 p_ref(t) = [cos(0.5 t), sin(t), -5] from
/// p(0) = [1, 0, -5] (on the curve) with the true model `plant` and the disturbance.
inline FlightLog fly_figure_eight(const NominalModel& plant, const KnownDisturbance& disturbance, int steps) {
  const double m = plant.mass_kg;
  const Eigen::Matrix3d& J = plant.inertia_kgm2;
  const double ts = plant.sample_time_s;
  const double g = plant.gravity_mps2;
  const Eigen::Vector3d e3(0.0, 0.0, 1.0);
  // Gains: position loop ~1.2 rad/s, attitude loop ~6 rad/s at J = 0.5.
  const double kp = 4.0 * m;
  const double kv = 4.0 * m;
  const double kr = 18.0;
  const double kw = 6.0;

  FlightLog log;
  StateSample s;
  s.step = 0;
  s.position_ned_m = Eigen::Vector3d(1.0, 0.0, -5.0);
  s.velocity_ned_mps = Eigen::Vector3d(0.0, 1.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double t = k * ts;
    const Eigen::Vector3d p_ref(std::cos(0.5 * t), std::sin(t), -5.0);
    const Eigen::Vector3d v_ref(-0.5 * std::sin(0.5 * t), std::cos(t), 0.0);
    const Eigen::Vector3d a_ref(-0.25 * std::cos(0.5 * t), -std::sin(t), 0.0);
    // Nominal geometric law (5.6)-(5.9), no compensation: thrust vector in NED.
    const Eigen::Vector3d f_des =
        -kp * (s.position_ned_m - p_ref) - kv * (s.velocity_ned_mps - v_ref) - m * g * e3 + m * a_ref;
    const Eigen::Vector3d b3 = s.R_ned_from_body.col(2);
    AppliedWrench u;
    u.thrust_N = std::max(0.0, -f_des.dot(b3));
    const Eigen::Vector3d k_des = -f_des.normalized();
    const Eigen::Vector3d j_c(0.0, 1.0, 0.0);  // yaw reference 0
    const Eigen::Vector3d i_des = j_c.cross(k_des).normalized();
    Eigen::Matrix3d R_des;
    R_des << i_des, k_des.cross(i_des), k_des;
    const Eigen::Matrix3d& R = s.R_ned_from_body;
    const Eigen::Vector3d e_r = 0.5 * math::vee(R_des.transpose() * R - R.transpose() * R_des);
    const Eigen::Vector3d& w = s.angular_velocity_body_radps;
    u.torque_body_Nm = -kr * e_r - kw * w + w.cross(J * w);

    const Wrench6 d = disturbance.at(t);
    log.states.push_back(s);
    log.wrenches.push_back(u);
    log.disturbances.push_back(d);

    // Exact constant-acceleration step: the scheme (5.5) describes.
    const Eigen::Vector3d a = g * e3 + (R * Eigen::Vector3d(0.0, 0.0, -u.thrust_N) + d.head<3>()) / m;
    const Eigen::Vector3d alpha = J.ldlt().solve(-w.cross(J * w) + u.torque_body_Nm + d.tail<3>());
    StateSample next;
    next.step = s.step + 1;
    next.position_ned_m = s.position_ned_m + ts * s.velocity_ned_mps + 0.5 * ts * ts * a;
    next.velocity_ned_mps = s.velocity_ned_mps + ts * a;
    next.R_ned_from_body = math::project_to_so3(R * math::so3_exp(ts * (w + 0.5 * ts * alpha)));
    next.angular_velocity_body_radps = w + ts * alpha;
    s = next;
  }
  return log;
}

}  // namespace tf::esn::test
