#include "tf/bridge/messages.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace tf::bridge {
namespace {

void put(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}
Eigen::Vector3d get(const double (&in)[3]) { return {in[0], in[1], in[2]}; }

// Hamilton (w, x, y, z) with w >= 0, the convention of docs/conventions.md.
void put_quaternion(const Eigen::Matrix3d& R, double (&out)[4]) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

}  // namespace

trustfly_ControlMode to_message(sim::ControlMode mode) {
  switch (mode) {
    case sim::ControlMode::kPosition: return trustfly_CONTROL_MODE_POSITION;
    case sim::ControlMode::kAttitude: return trustfly_CONTROL_MODE_ATTITUDE;
    case sim::ControlMode::kOpenLoop: return trustfly_CONTROL_MODE_OPEN_LOOP;
    case sim::ControlMode::kFailsafeLevel: return trustfly_CONTROL_MODE_FAILSAFE_LEVEL;
    case sim::ControlMode::kFailsafeDescent: return trustfly_CONTROL_MODE_FAILSAFE_DESCENT;
  }
  throw std::invalid_argument("sim::ControlMode " + std::to_string(static_cast<int>(mode)) + " has no IDL value");
}

sim::ControlMode control_mode(trustfly_ControlMode mode) {
  switch (mode) {
    case trustfly_CONTROL_MODE_POSITION: return sim::ControlMode::kPosition;
    case trustfly_CONTROL_MODE_ATTITUDE: return sim::ControlMode::kAttitude;
    case trustfly_CONTROL_MODE_OPEN_LOOP: return sim::ControlMode::kOpenLoop;
    case trustfly_CONTROL_MODE_FAILSAFE_LEVEL: return sim::ControlMode::kFailsafeLevel;
    case trustfly_CONTROL_MODE_FAILSAFE_DESCENT: return sim::ControlMode::kFailsafeDescent;
  }
  throw std::invalid_argument("ControlMode: " + std::to_string(static_cast<int>(mode)) +
                              " is not one of CONTROL_MODE_POSITION .. CONTROL_MODE_FAILSAFE_DESCENT (0..4)");
}

trustfly_GroundEffectModel to_message(disturbance::GroundEffectModel model) {
  switch (model) {
    case disturbance::GroundEffectModel::kNone: return trustfly_GROUND_EFFECT_NONE;
    case disturbance::GroundEffectModel::kCheesemanBennett: return trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT;
    case disturbance::GroundEffectModel::kConyers: return trustfly_GROUND_EFFECT_CONYERS;
  }
  throw std::invalid_argument("disturbance::GroundEffectModel " + std::to_string(static_cast<int>(model)) +
                              " has no IDL value");
}

disturbance::GroundEffectModel ground_effect_model(trustfly_GroundEffectModel model) {
  switch (model) {
    case trustfly_GROUND_EFFECT_NONE: return disturbance::GroundEffectModel::kNone;
    case trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT: return disturbance::GroundEffectModel::kCheesemanBennett;
    case trustfly_GROUND_EFFECT_CONYERS: return disturbance::GroundEffectModel::kConyers;
  }
  throw std::invalid_argument("GroundEffectModel: " + std::to_string(static_cast<int>(model)) +
                              " is not one of GROUND_EFFECT_NONE, _CHEESEMAN_BENNETT, _CONYERS (0..2)");
}

trustfly_VehicleState to_message(const Stamp& stamp, const dynamics::RigidBodyState& state,
                                 const VehicleStateExtras& extras) {
  trustfly_VehicleState m{};
  write_stamp(stamp, m);
  put(state.position_ned_m, m.position_ned_m);
  put(state.velocity_ned_mps, m.velocity_ned_mps);
  put_quaternion(state.R_ned_from_body, m.q_ned_from_body_wxyz);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.R_ned_from_body_rowmajor[3 * r + c] = state.R_ned_from_body(r, c);
  put(state.angular_velocity_body_radps, m.angular_velocity_body_radps);
  put(extras.acceleration_ned_mps2, m.acceleration_ned_mps2);
  for (int i = 0; i < 4; ++i) m.rotor_speed_radps[i] = extras.rotor_speed_radps[static_cast<std::size_t>(i)];
  m.mass_kg = extras.mass_kg;
  m.on_ground = extras.on_ground;
  return m;
}

dynamics::RigidBodyState rigid_body_state(const trustfly_VehicleState& m) {
  dynamics::RigidBodyState s;
  s.position_ned_m = get(m.position_ned_m);
  s.velocity_ned_mps = get(m.velocity_ned_mps);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.R_ned_from_body(r, c) = m.R_ned_from_body_rowmajor[3 * r + c];
  s.angular_velocity_body_radps = get(m.angular_velocity_body_radps);
  return s;
}

VehicleStateExtras vehicle_state_extras(const trustfly_VehicleState& m) {
  VehicleStateExtras e;
  e.acceleration_ned_mps2 = get(m.acceleration_ned_mps2);
  for (int i = 0; i < 4; ++i) e.rotor_speed_radps[static_cast<std::size_t>(i)] = m.rotor_speed_radps[i];
  e.mass_kg = m.mass_kg;
  e.on_ground = m.on_ground;
  return e;
}

trustfly_ActuatorCommand to_message(const Stamp& stamp, const ActuatorCommand& command) {
  trustfly_ActuatorCommand m{};
  write_stamp(stamp, m);
  m.thrust_N = command.thrust_torque.thrust_N;
  put(command.thrust_torque.torque_body_Nm, m.torque_body_Nm);
  for (int i = 0; i < 4; ++i) m.rotor_speed_cmd_radps[i] = command.rotor_speed_cmd_radps[static_cast<std::size_t>(i)];
  m.mode = to_message(command.mode);
  copy_bounded(command.controller_id, m.controller_id, "ActuatorCommand.controller_id");
  return m;
}

ActuatorCommand actuator_command(const trustfly_ActuatorCommand& m) {
  ActuatorCommand c;
  c.thrust_torque.thrust_N = m.thrust_N;
  c.thrust_torque.torque_body_Nm = get(m.torque_body_Nm);
  for (int i = 0; i < 4; ++i) c.rotor_speed_cmd_radps[static_cast<std::size_t>(i)] = m.rotor_speed_cmd_radps[i];
  c.mode = control_mode(m.mode);
  c.controller_id = m.controller_id;
  return c;
}

trustfly_DisturbanceWrench to_message(const Stamp& stamp, const DisturbanceWrench& wrench,
                                      std::vector<trustfly_WrenchComponent>& storage) {
  constexpr std::size_t kMaxComponents = 8;  // sequence<WrenchComponent, 8>
  if (wrench.components.size() > kMaxComponents) {
    throw std::invalid_argument("DisturbanceWrench.components: " + std::to_string(wrench.components.size()) +
                                " sources, at most 8 travel on the wrench topic");
  }
  trustfly_DisturbanceWrench m{};
  write_stamp(stamp, m);
  put(wrench.total.force_ned_N, m.force_ned_N);
  put(wrench.total.torque_body_Nm, m.torque_body_Nm);
  m.thrust_ratio = wrench.total.thrust_ratio;
  put(wrench.total.wind_velocity_ned_mps, m.wind_velocity_ned_mps);
  m.ground_effect_model = to_message(wrench.ground_effect_model);
  storage.resize(wrench.components.size());
  for (std::size_t i = 0; i < wrench.components.size(); ++i) {
    storage[i] = trustfly_WrenchComponent{};
    copy_bounded(wrench.components[i].source, storage[i].source, "WrenchComponent.source");
    put(wrench.components[i].force_ned_N, storage[i].force_ned_N);
    put(wrench.components[i].torque_body_Nm, storage[i].torque_body_Nm);
  }
  m.components._length = m.components._maximum = static_cast<std::uint32_t>(storage.size());
  m.components._buffer = storage.empty() ? nullptr : storage.data();
  m.components._release = false;
  return m;
}

dynamics::DisturbanceInput disturbance_total(const trustfly_DisturbanceWrench& m) {
  dynamics::DisturbanceInput total;
  total.force_ned_N = get(m.force_ned_N);
  total.torque_body_Nm = get(m.torque_body_Nm);
  total.thrust_ratio = m.thrust_ratio;
  total.wind_velocity_ned_mps = get(m.wind_velocity_ned_mps);
  return total;
}

DisturbanceWrench disturbance_wrench(const trustfly_DisturbanceWrench& m) {
  DisturbanceWrench w;
  w.total = disturbance_total(m);
  w.ground_effect_model = ground_effect_model(m.ground_effect_model);
  for (std::uint32_t i = 0; i < m.components._length; ++i) {
    const auto& c = m.components._buffer[i];
    w.components.push_back({c.source, get(c.force_ned_N), get(c.torque_body_Nm)});
  }
  return w;
}

namespace {
template <std::size_t N>
bool finite(const double (&v)[N]) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

bool all_finite(const trustfly_VehicleState& m) {
  return std::isfinite(m.sim_time_s) && finite(m.position_ned_m) && finite(m.velocity_ned_mps) &&
         finite(m.q_ned_from_body_wxyz) && finite(m.R_ned_from_body_rowmajor) &&
         finite(m.angular_velocity_body_radps) && finite(m.acceleration_ned_mps2) && finite(m.rotor_speed_radps) &&
         std::isfinite(m.mass_kg);
}

bool all_finite(const trustfly_ActuatorCommand& m) {
  return std::isfinite(m.sim_time_s) && std::isfinite(m.thrust_N) && finite(m.torque_body_Nm) &&
         finite(m.rotor_speed_cmd_radps);
}

bool all_finite(const trustfly_DisturbanceWrench& m) {
  return std::isfinite(m.sim_time_s) && finite(m.force_ned_N) && finite(m.torque_body_Nm) &&
         std::isfinite(m.thrust_ratio) && finite(m.wind_velocity_ned_mps);
}

}  // namespace tf::bridge
