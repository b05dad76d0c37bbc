#include "mission.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tf::foreign {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected, double value) {
  std::ostringstream msg;
  msg << field << ": expected " << expected << ", got " << value;
  throw std::invalid_argument(msg.str());
}

double distance(const Vec3& a, const Vec3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

void MissionParams::validate() const {
  if (waypoints_ned_m.empty()) fail("waypoints_ned_m", "at least one waypoint", 0.0);
  for (std::size_t i = 0; i < waypoints_ned_m.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double v = waypoints_ned_m[i][static_cast<std::size_t>(k)];
      if (!std::isfinite(v) || std::abs(v) > 1000.0)
        fail("waypoints_ned_m[" + std::to_string(i) + "][" + std::to_string(k) + "]",
             "a finite coordinate in [-1000, 1000] m", v);
    }
  }
  if (!std::isfinite(tolerance_m) || !(tolerance_m > 0.0) || tolerance_m > 10.0)
    fail("tolerance_m", "a value in (0, 10] m", tolerance_m);
  if (!std::isfinite(cruise_speed_mps) || !(cruise_speed_mps > 0.0) || cruise_speed_mps > 20.0)
    fail("cruise_speed_mps", "a value in (0, 20] m/s", cruise_speed_mps);
  if (!std::isfinite(min_leg_duration_s) || !(min_leg_duration_s > 0.0) || min_leg_duration_s > 600.0)
    fail("min_leg_duration_s", "a value in (0, 600] s", min_leg_duration_s);
  if (!std::isfinite(yaw_rad) || std::abs(yaw_rad) > 2.0 * M_PI) fail("yaw_rad", "a value in [-2 pi, 2 pi]", yaw_rad);
}

WaypointMission::WaypointMission(MissionParams params) : params_(std::move(params)) { params_.validate(); }

double WaypointMission::leg_duration_s(double distance_m) const {
  return std::max(params_.min_leg_duration_s, 1.875 * distance_m / params_.cruise_speed_mps);
}

void WaypointMission::start_leg(double sim_time_s, const Vec3& from_ned_m) {
  leg_from_ned_m_ = from_ned_m;
  leg_start_s_ = sim_time_s;
  leg_duration_s_ = leg_duration_s(distance(from_ned_m, params_.waypoints_ned_m[current_index()]));
}

MissionSetpoint WaypointMission::reference_at(double sim_time_s) const {
  MissionSetpoint s;
  s.yaw_rad = params_.yaw_rad;
  if (done()) {
    s.position_ned_m = params_.waypoints_ned_m.back();
    return s;
  }
  const Vec3& to = params_.waypoints_ned_m[current_index()];
  const double T = leg_duration_s_;
  const double tau = std::clamp((sim_time_s - leg_start_s_) / T, 0.0, 1.0);
  // Minimum-jerk profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in
  // time (d/dt = (1/T) d/dtau). It starts and ends at rest with zero acceleration.
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
  const bool moving = tau < 1.0;
  const double p = 10 * t3 - 15 * t4 + 6 * t5;
  const double v = moving ? (30 * t2 - 60 * t3 + 30 * t4) / T : 0.0;
  const double a = moving ? (60 * tau - 180 * t2 + 120 * t3) / (T * T) : 0.0;
  const double j = moving ? (60 - 360 * tau + 360 * t2) / (T * T * T) : 0.0;
  const double sn = moving ? (-360 + 720 * tau) / (T * T * T * T) : 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double d = to[k] - leg_from_ned_m_[k];
    s.position_ned_m[k] = leg_from_ned_m_[k] + p * d;
    s.velocity_ned_mps[k] = v * d;
    s.acceleration_ned_mps2[k] = a * d;
    s.jerk_ned_mps3[k] = j * d;
    s.snap_ned_mps4[k] = sn * d;
  }
  return s;
}

MissionSetpoint WaypointMission::update(double sim_time_s, const Vec3& position_ned_m) {
  if (!started_) {
    started_ = true;
    start_leg(sim_time_s, position_ned_m);
  }
  if (!done()) {
    const Vec3& to = params_.waypoints_ned_m[current_index()];
    const bool reference_arrived = sim_time_s >= leg_start_s_ + leg_duration_s_;
    const double error_m = distance(position_ned_m, to);
    if (reference_arrived && error_m < params_.tolerance_m) {
      reached_.push_back({current_index(), sim_time_s, error_m});
      // The next leg starts at the waypoint (where the reference is), so the reference
      // stays continuous.
      if (!done()) start_leg(sim_time_s, to);
    }
  }
  return reference_at(sim_time_s);
}

std::vector<Vec3> parse_waypoints(const std::string& text) {
  std::vector<Vec3> out;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream one(item);
    Vec3 p{};
    std::string number;
    std::size_t k = 0;
    while (std::getline(one, number, ',')) {
      if (k == 3) throw std::invalid_argument("waypoint '" + item + "': expected three numbers x,y,z");
      std::size_t used = 0;
      try {
        p[k] = std::stod(number, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || number.find_first_not_of(" \t", used) != std::string::npos)
        throw std::invalid_argument("waypoint '" + item + "': '" + number + "' is not a number");
      ++k;
    }
    if (k != 3) throw std::invalid_argument("waypoint '" + item + "': expected three numbers x,y,z");
    out.push_back(p);
  }
  if (out.empty()) throw std::invalid_argument("waypoints: expected 'x,y,z;x,y,z;...', got '" + text + "'");
  return out;
}

}  // namespace tf::foreign
