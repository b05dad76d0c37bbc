#include "tf/bridge/reference.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace tf::bridge {
namespace {
void put(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}
Eigen::Vector3d get(const double (&in)[3]) { return {in[0], in[1], in[2]}; }

template <std::size_t N>
bool all_finite(const double (&v)[N]) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

trustfly_ReferenceSetpoint to_message(const Stamp& stamp, const trajectory::ReferencePoint& r) {
  trustfly_ReferenceSetpoint m{};
  write_stamp(stamp, m);
  m.mode = r.mode == trajectory::ReferenceMode::kAttitude ? trustfly_CONTROL_MODE_ATTITUDE : trustfly_CONTROL_MODE_POSITION;
  put(r.position_ned_m, m.position_ned_m);
  put(r.velocity_ned_mps, m.velocity_ned_mps);
  put(r.acceleration_ned_mps2, m.acceleration_ned_mps2);
  put(r.jerk_ned_mps3, m.jerk_ned_mps3);
  put(r.snap_ned_mps4, m.snap_ned_mps4);
  m.yaw_rad = r.yaw_rad;
  m.yaw_rate_radps = r.yaw_rate_radps;
  m.yaw_accel_radps2 = r.yaw_acceleration_radps2;
  Eigen::Quaterniond q(r.attitude.R_ned_from_desired);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  m.q_ned_from_desired_wxyz[0] = q.w();
  m.q_ned_from_desired_wxyz[1] = q.x();
  m.q_ned_from_desired_wxyz[2] = q.y();
  m.q_ned_from_desired_wxyz[3] = q.z();
  put(r.attitude.angular_velocity_desired_radps, m.angular_velocity_desired_radps);
  put(r.attitude.angular_acceleration_desired_radps2, m.angular_accel_desired_radps2);
  // thrust_N <= 0 means "hover thrust" (the optional is unset).
  m.thrust_N = r.attitude.thrust_N.value_or(0.0);
  return m;
}

trajectory::ReferencePoint reference_point(const trustfly_ReferenceSetpoint& m) {
  trajectory::ReferencePoint r;
  if (m.mode == trustfly_CONTROL_MODE_POSITION) {
    r.mode = trajectory::ReferenceMode::kPosition;
  } else if (m.mode == trustfly_CONTROL_MODE_ATTITUDE) {
    r.mode = trajectory::ReferenceMode::kAttitude;
  } else {
    throw std::invalid_argument("ReferenceSetpoint.mode: expected CONTROL_MODE_POSITION or CONTROL_MODE_ATTITUDE");
  }
  r.position_ned_m = get(m.position_ned_m);
  r.velocity_ned_mps = get(m.velocity_ned_mps);
  r.acceleration_ned_mps2 = get(m.acceleration_ned_mps2);
  r.jerk_ned_mps3 = get(m.jerk_ned_mps3);
  r.snap_ned_mps4 = get(m.snap_ned_mps4);
  r.yaw_rad = m.yaw_rad;
  r.yaw_rate_radps = m.yaw_rate_radps;
  r.yaw_acceleration_radps2 = m.yaw_accel_radps2;
  Eigen::Quaterniond q(m.q_ned_from_desired_wxyz[0], m.q_ned_from_desired_wxyz[1], m.q_ned_from_desired_wxyz[2],
                       m.q_ned_from_desired_wxyz[3]);
  if (q.norm() > 0) r.attitude.R_ned_from_desired = q.normalized().toRotationMatrix();
  r.attitude.angular_velocity_desired_radps = get(m.angular_velocity_desired_radps);
  r.attitude.angular_acceleration_desired_radps2 = get(m.angular_accel_desired_radps2);
  if (m.thrust_N > 0) r.attitude.thrust_N = m.thrust_N;
  return r;
}

control::SetpointVerdict check_setpoint_message(const trustfly_ReferenceSetpoint& m) {
  if (m.mode != trustfly_CONTROL_MODE_POSITION && m.mode != trustfly_CONTROL_MODE_ATTITUDE)
    return {control::SetpointReject::kUnknownMode, "mode", static_cast<double>(m.mode), 0.0};
  struct Field {
    const char* name;
    bool finite;
  };
  const Field fields[] = {
      {"sim_time_s", std::isfinite(m.sim_time_s)},
      {"position_ned_m", all_finite(m.position_ned_m)},
      {"velocity_ned_mps", all_finite(m.velocity_ned_mps)},
      {"acceleration_ned_mps2", all_finite(m.acceleration_ned_mps2)},
      {"jerk_ned_mps3", all_finite(m.jerk_ned_mps3)},
      {"snap_ned_mps4", all_finite(m.snap_ned_mps4)},
      {"yaw_rad", std::isfinite(m.yaw_rad)},
      {"yaw_rate_radps", std::isfinite(m.yaw_rate_radps)},
      {"yaw_accel_radps2", std::isfinite(m.yaw_accel_radps2)},
      {"q_ned_from_desired_wxyz", all_finite(m.q_ned_from_desired_wxyz)},
      {"angular_velocity_desired_radps", all_finite(m.angular_velocity_desired_radps)},
      {"angular_accel_desired_radps2", all_finite(m.angular_accel_desired_radps2)},
      {"thrust_N", std::isfinite(m.thrust_N)},
  };
  for (const auto& f : fields)
    if (!f.finite) return {control::SetpointReject::kNotFinite, f.name, 0.0, 0.0};
  if (m.mode == trustfly_CONTROL_MODE_ATTITUDE) {
    const auto& q = m.q_ned_from_desired_wxyz;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(norm - 1.0) <= 1e-3)) return {control::SetpointReject::kBadQuaternion, "q_ned_from_desired_wxyz", norm, 1.0};
  }
  return {};
}

sim::ReceivedSetpoint received_setpoint(const trustfly_ReferenceSetpoint& m) {
  sim::ReceivedSetpoint r;
  r.vehicle_id = m.vehicle_id;
  r.step = m.step;
  r.message_check = check_setpoint_message(m);
  if (r.message_check.accepted()) r.reference = reference_point(m);  // the mode is known
  return r;
}

}  // namespace tf::bridge
