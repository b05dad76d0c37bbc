#include "state_check.hpp"

#include <cmath>
#include <sstream>

namespace tf::foreign {
namespace {

template <std::size_t N>
std::optional<std::string> all_finite(const char* field, const std::array<double, N>& v) {
  for (std::size_t i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return std::string(field) + "[" + std::to_string(i) + "] is not finite";
  return std::nullopt;
}

template <std::size_t N>
double norm(const std::array<double, N>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace

std::optional<std::string> StateChecker::problem(const StateView& s) const {
  if (auto e = all_finite("position_ned_m", s.position_ned_m)) return e;
  if (auto e = all_finite("velocity_ned_mps", s.velocity_ned_mps)) return e;
  if (auto e = all_finite("q_ned_from_body_wxyz", s.q_ned_from_body_wxyz)) return e;
  if (auto e = all_finite("R_ned_from_body_rowmajor", s.R_ned_from_body_rowmajor)) return e;
  if (auto e = all_finite("angular_velocity_body_radps", s.angular_velocity_body_radps)) return e;
  if (auto e = all_finite("rotor_speed_radps", s.rotor_speed_radps)) return e;
  if (!std::isfinite(s.sim_time_s) || s.sim_time_s < 0.0) return "sim_time_s " + number(s.sim_time_s) + " is not a finite time >= 0";
  if (!std::isfinite(s.mass_kg) || !(s.mass_kg > 0.0) || s.mass_kg > limits_.max_mass_kg)
    return "mass_kg " + number(s.mass_kg) + " outside (0, " + number(limits_.max_mass_kg) + "]";
  for (double p : s.position_ned_m)
    if (std::abs(p) > limits_.max_abs_position_m) return "position_ned_m component " + number(p) + " beyond " + number(limits_.max_abs_position_m) + " m";
  if (norm(s.velocity_ned_mps) > limits_.max_speed_mps) return "speed " + number(norm(s.velocity_ned_mps)) + " m/s implausible";
  if (norm(s.angular_velocity_body_radps) > limits_.max_angular_rate_radps)
    return "angular rate " + number(norm(s.angular_velocity_body_radps)) + " rad/s implausible";
  for (double w : s.rotor_speed_radps)
    if (!(std::abs(w) <= limits_.max_rotor_speed_radps)) return "rotor speed " + number(w) + " rad/s implausible";
  if (std::abs(norm(s.q_ned_from_body_wxyz) - 1.0) > limits_.quaternion_norm_tolerance)
    return "quaternion norm " + number(norm(s.q_ned_from_body_wxyz)) + " is not 1";
  // R R^T = I: the exact attitude the controllers use must be a rotation.
  const auto& R = s.R_ned_from_body_rowmajor;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k) dot += R[static_cast<std::size_t>(3 * i + k)] * R[static_cast<std::size_t>(3 * j + k)];
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > limits_.rotation_orthonormality_tolerance)
        return "R_ned_from_body is not orthonormal (row " + std::to_string(i) + " . row " + std::to_string(j) + " = " + number(dot) + ")";
    }
  }
  if (samples_ > 0) {
    if (s.step <= last_step_)
      return "step " + std::to_string(s.step) + " after step " + std::to_string(last_step_) + " (not increasing)";
    if (s.sim_time_s < last_sim_time_s_) return "sim_time_s went back from " + number(last_sim_time_s_) + " to " + number(s.sim_time_s);
  }
  return std::nullopt;
}

std::optional<std::string> StateChecker::check(const StateView& s) {
  auto result = problem(s);
  if (result) {
    ++violations_;
    return result;
  }
  if (samples_ == 0) {
    first_step_ = s.step;
  } else {
    gaps_ += s.step - last_step_ - 1;
  }
  ++samples_;
  last_step_ = s.step;
  last_sim_time_s_ = s.sim_time_s;
  return std::nullopt;
}

}  // namespace tf::foreign
