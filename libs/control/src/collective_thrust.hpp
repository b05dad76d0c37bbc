#pragma once
// The parts of a geometric control law that do not depend on the law (private header):
// the attitude-mode reference taken as it is, the collective's limits and their check.
// Shared by the nominal (Ch. 5) and the adaptive (Ch. 4) controllers.
#include <stdexcept>
#include <string>

#include "tf/control/controller.hpp"
#include "tf/control/desired_attitude.hpp"
#include "tf/params/checks.hpp"
#include "tf/trajectory/reference_point.hpp"

namespace tf::control::detail {

/// Attitude mode (position loop off, thesis 4.6.2): the reference is the desired
/// attitude itself and its collective is the reference's, else the hover thrust.
struct AttitudeModeCommand {
  DesiredAttitude desired;
  double thrust_N = 0.0;
};

inline AttitudeModeCommand attitude_mode_command(const trajectory::AttitudeReference& a, double hover_thrust_N) {
  AttitudeModeCommand c;
  c.desired.R_ned_from_desired = a.R_ned_from_desired;
  c.desired.angular_velocity_desired_radps = a.angular_velocity_desired_radps;
  c.desired.angular_acceleration_desired_radps2 = a.angular_acceleration_desired_radps2;
  c.thrust_N = a.thrust_N.value_or(hover_thrust_N);
  return c;
}

/// The collective clamped to [min_thrust_N, max_thrust_N], with the limit it hit flagged.
inline double clamp_collective_thrust_N(double thrust_N, double min_thrust_N, double max_thrust_N,
                                        SaturationFlags& saturation) {
  if (thrust_N < min_thrust_N) {
    saturation.thrust_at_min = true;
    return min_thrust_N;
  }
  if (thrust_N > max_thrust_N) {
    saturation.thrust_at_max = true;
    return max_thrust_N;
  }
  return thrust_N;
}

/// min_thrust_N finite >= 0, max_thrust_N above it (+infinity allowed), else
/// std::invalid_argument naming the field under `prefix`.
inline void require_thrust_limits(double min_thrust_N, double max_thrust_N, const std::string& prefix) {
  params::require_non_negative(prefix + "min_thrust_N", min_thrust_N);
  if (!(max_thrust_N > min_thrust_N))
    params::fail_range(prefix + "max_thrust_N", "> min_thrust_N (may be +infinity)", max_thrust_N);
}

}  // namespace tf::control::detail
