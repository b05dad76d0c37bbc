#include "tf/bridge/received_inputs.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tf/bridge/messages.hpp"
#include "tf/dynamics/motor_lag.hpp"

namespace tf::bridge {

namespace {

double norm3(const double (&v)[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

bool is_rotation(const double (&r)[9], double tolerance) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = 0.0;  // column i . column j of R
      for (int k = 0; k < 3; ++k) dot += r[3 * k + i] * r[3 * k + j];
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > tolerance) return false;
    }
  }
  // A reflection is orthonormal too.
  const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                     r[2] * (r[3] * r[7] - r[4] * r[6]);
  return det > 0.0;
}

}  // namespace

const char* to_string(InputReject reason) {
  switch (reason) {
    case InputReject::kNone: return "accepted";
    case InputReject::kWrongVehicle: return "wrong vehicle";
    case InputReject::kNotFinite: return "not finite";
    case InputReject::kOutOfRange: return "out of range";
    case InputReject::kStepTime: return "step/time mismatch";
    case InputReject::kOutOfOrder: return "out of order";
    case InputReject::kStepJump: return "step jump";
  }
  return "unknown";
}

ReceivedInputs::ReceivedInputs(std::uint32_t vehicle_id, double control_period_s, std::uint64_t last_step,
                               const dynamics::RotorParams& rotor, bool lockstep, const ReceivedInputLimits& limits)
    : vehicle_id_(vehicle_id),
      control_period_s_(control_period_s),
      last_step_(last_step),
      rotor_(rotor),
      limits_(limits),
      max_step_jump_(lockstep ? limits.max_step_jump_lockstep : limits.max_step_jump_realtime) {
  if (!(control_period_s > 0.0)) throw std::invalid_argument("ReceivedInputs: control_period_s must be > 0");
}

InputReject ReceivedInputs::count(InputCounts& counts, InputReject reason) {
  if (reason != InputReject::kNone) {
    ++counts.refused;
    ++counts.by_reason[static_cast<std::size_t>(reason)];
  }
  return reason;
}

InputReject ReceivedInputs::accept(const trustfly_VehicleState& m) { return count(states_, check_state(m)); }

InputReject ReceivedInputs::accept(const trustfly_ActuatorCommand& m) {
  return count(commands_, check_command(m));
}

InputReject ReceivedInputs::check_state(const trustfly_VehicleState& m) {
  using R = InputReject;
  if (m.vehicle_id != vehicle_id_) return R::kWrongVehicle;
  if (!bridge::all_finite(m)) return R::kNotFinite;
  for (const double p : m.position_ned_m)
    if (std::abs(p) > limits_.position_max_m) return R::kOutOfRange;
  if (norm3(m.velocity_ned_mps) > limits_.speed_max_mps ||
      norm3(m.angular_velocity_body_radps) > limits_.angular_rate_max_radps ||
      norm3(m.acceleration_ned_mps2) > limits_.acceleration_max_mps2 ||
      !is_rotation(m.R_ned_from_body_rowmajor, limits_.rotation_tolerance) || !(m.mass_kg > 0.0) ||
      m.mass_kg > limits_.mass_max_kg)
    return R::kOutOfRange;
  // Actual rotor speeds: from rest (0) up to the limit.
  const double slack_radps = 1e-9 * rotor_.max_speed_radps;
  for (const double w : m.rotor_speed_radps)
    if (w < -slack_radps || w > rotor_.max_speed_radps + slack_radps) return R::kOutOfRange;
  if (m.step > last_step_ ||
      std::abs(m.sim_time_s - static_cast<double>(m.step) * control_period_s_) > 0.5 * control_period_s_)
    return R::kStepTime;
  if (any_state_ && m.step <= newest_step_) return R::kOutOfOrder;
  if (any_state_ && m.step - newest_step_ > max_step_jump_) {
    jump_run_ = (jump_run_ > 0 && m.step == jump_next_step_) ? jump_run_ + 1 : 1;
    jump_next_step_ = m.step + 1;
    if (jump_run_ < limits_.resync_states) return R::kStepJump;
  }
  jump_run_ = 0;
  any_state_ = true;
  newest_step_ = m.step;
  return R::kNone;
}

InputReject ReceivedInputs::check_command(const trustfly_ActuatorCommand& m) const {
  using R = InputReject;
  if (m.vehicle_id != vehicle_id_) return R::kWrongVehicle;
  if (!bridge::all_finite(m)) return R::kNotFinite;
  const dynamics::RotorSpeeds w{m.rotor_speed_cmd_radps[0], m.rotor_speed_cmd_radps[1], m.rotor_speed_cmd_radps[2],
                                m.rotor_speed_cmd_radps[3]};
  if (!dynamics::rotor_command_in_range(rotor_, w)) return R::kOutOfRange;
  if (m.step > last_step_ ||
      std::abs(m.sim_time_s - static_cast<double>(m.step) * control_period_s_) > 0.5 * control_period_s_)
    return R::kStepTime;
  if (any_state_ && m.step + limits_.command_lag_max_steps < newest_step_) return R::kOutOfOrder;
  if (any_state_ && m.step > newest_step_ + limits_.command_lead_max_steps) return R::kStepJump;
  return R::kNone;
}

namespace {

// Appends "<what> N (reason n, ...)" to out at `used`; returns the new length.
std::size_t append_counts(std::span<char> out, std::size_t used, const char* what, const InputCounts& c) {
  auto put = [&](const char* fmt, auto... args) {
    if (used + 1 >= out.size()) return;
    const int n = std::snprintf(out.data() + used, out.size() - used, fmt, args...);
    if (n > 0) used = std::min(out.size() - 1, used + static_cast<std::size_t>(n));
  };
  put("%s %llu (", what, static_cast<unsigned long long>(c.refused));
  bool first = true;
  for (std::size_t r = 1; r < c.by_reason.size(); ++r) {
    if (c.by_reason[r] == 0) continue;
    put("%s%s %llu", first ? "" : ", ", to_string(static_cast<InputReject>(r)),
        static_cast<unsigned long long>(c.by_reason[r]));
    first = false;
  }
  put(")");
  return used;
}

}  // namespace

void ReceivedInputs::describe(std::span<char> out) const {
  if (out.empty()) return;
  out[0] = '\0';
  if (refused() == 0) return;
  std::size_t used = 0;
  const int n = std::snprintf(out.data(), out.size(), "refused ");
  if (n > 0) used = std::min(out.size() - 1, static_cast<std::size_t>(n));
  if (states_.refused > 0) used = append_counts(out, used, "states", states_);
  if (states_.refused > 0 && commands_.refused > 0 && used + 2 < out.size()) {
    out[used++] = ',';
    out[used++] = ' ';
    out[used] = '\0';
  }
  if (commands_.refused > 0) append_counts(out, used, "commands", commands_);
}

}  // namespace tf::bridge
