#include "tf/control/reference_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "tf/params/checks.hpp"

namespace tf::control {

void ReferenceEnvelopeParams::validate() const {
  using namespace tf::params;
  check_fields<ReferenceEnvelopeParams>(*this, kReferenceEnvelopeFields, "reference_envelope.");
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (!(flight_volume_max_ned_m(i) > flight_volume_min_ned_m(i)))
      fail_range("reference_envelope.flight_volume_max_ned_m[" + std::to_string(i) + "]",
                 "> flight_volume_min_ned_m[" + std::to_string(i) + "] (" +
                     std::to_string(flight_volume_min_ned_m(i)) + ")",
                 flight_volume_max_ned_m(i));
  }
  require_open_closed("reference_envelope.approach_speed_mps", approach_speed_mps, 0.0, speed_max_mps);
  require_open_closed("reference_envelope.approach_acceleration_mps2", approach_acceleration_mps2, 0.0,
                      acceleration_max_mps2);
}

const char* to_string(SetpointReject reason) {
  switch (reason) {
    case SetpointReject::kNone: return "accepted";
    case SetpointReject::kWrongVehicle: return "wrong vehicle id";
    case SetpointReject::kStale: return "stale step";
    case SetpointReject::kOutOfOrder: return "older than the last accepted";
    case SetpointReject::kUnknownMode: return "unknown mode";
    case SetpointReject::kNotFinite: return "not finite";
    case SetpointReject::kBadQuaternion: return "not a unit quaternion";
    case SetpointReject::kOutsideVolume: return "outside the flight volume";
    case SetpointReject::kSpeed: return "speed";
    case SetpointReject::kAcceleration: return "acceleration";
    case SetpointReject::kJerk: return "jerk";
    case SetpointReject::kSnap: return "snap";
    case SetpointReject::kYawRate: return "yaw rate";
    case SetpointReject::kYawAcceleration: return "yaw acceleration";
    case SetpointReject::kTilt: return "tilt";
    case SetpointReject::kAngularRate: return "angular rate";
    case SetpointReject::kAngularAcceleration: return "angular acceleration";
    case SetpointReject::kThrust: return "thrust";
  }
  return "?";
}

namespace {

SetpointVerdict reject(SetpointReject reason, const char* field, double value = 0.0, double limit = 0.0) {
  return {reason, field, value, limit};
}

}  // namespace

SetpointVerdict check_reference(const trajectory::ReferencePoint& r, const ReferenceEnvelopeParams& p) {
  using R = SetpointReject;
  struct Vector {
    const char* field;
    const Eigen::Vector3d& value;
  };
  const Vector vectors[] = {{"position_ned_m", r.position_ned_m},
                            {"velocity_ned_mps", r.velocity_ned_mps},
                            {"acceleration_ned_mps2", r.acceleration_ned_mps2},
                            {"jerk_ned_mps3", r.jerk_ned_mps3},
                            {"snap_ned_mps4", r.snap_ned_mps4},
                            {"angular_velocity_desired_radps", r.attitude.angular_velocity_desired_radps},
                            {"angular_accel_desired_radps2", r.attitude.angular_acceleration_desired_radps2}};
  for (const auto& v : vectors)
    if (!v.value.allFinite()) return reject(R::kNotFinite, v.field);
  if (!std::isfinite(r.yaw_rad)) return reject(R::kNotFinite, "yaw_rad");
  if (!std::isfinite(r.yaw_rate_radps)) return reject(R::kNotFinite, "yaw_rate_radps");
  if (!std::isfinite(r.yaw_acceleration_radps2)) return reject(R::kNotFinite, "yaw_accel_radps2");
  if (!r.attitude.R_ned_from_desired.allFinite()) return reject(R::kNotFinite, "q_ned_from_desired_wxyz");
  if (r.attitude.thrust_N && !std::isfinite(*r.attitude.thrust_N)) return reject(R::kNotFinite, "thrust_N");

  for (Eigen::Index i = 0; i < 3; ++i) {
    const double x = r.position_ned_m(i);
    if (x < p.flight_volume_min_ned_m(i))
      return reject(R::kOutsideVolume, "position_ned_m", x, p.flight_volume_min_ned_m(i));
    if (x > p.flight_volume_max_ned_m(i))
      return reject(R::kOutsideVolume, "position_ned_m", x, p.flight_volume_max_ned_m(i));
  }
  struct Bound {
    R reason;
    const char* field;
    double value, limit;
  };
  if (r.mode == trajectory::ReferenceMode::kPosition) {
    const Bound bounds[] = {
        {R::kSpeed, "velocity_ned_mps", r.velocity_ned_mps.norm(), p.speed_max_mps},
        {R::kAcceleration, "acceleration_ned_mps2", r.acceleration_ned_mps2.norm(), p.acceleration_max_mps2},
        {R::kJerk, "jerk_ned_mps3", r.jerk_ned_mps3.norm(), p.jerk_max_mps3},
        {R::kSnap, "snap_ned_mps4", r.snap_ned_mps4.norm(), p.snap_max_mps4},
        {R::kYawRate, "yaw_rate_radps", std::abs(r.yaw_rate_radps), p.yaw_rate_max_radps},
        {R::kYawAcceleration, "yaw_accel_radps2", std::abs(r.yaw_acceleration_radps2), p.yaw_acceleration_max_radps2},
    };
    for (const auto& b : bounds)
      if (b.value > b.limit) return reject(b.reason, b.field, b.value, b.limit);
    return {};
  }
  // Attitude mode: cos(tilt) = e3 . R_d e3 = R_d(2, 2).
  const double tilt_rad = std::acos(std::clamp(r.attitude.R_ned_from_desired(2, 2), -1.0, 1.0));
  const Bound bounds[] = {
      {R::kTilt, "q_ned_from_desired_wxyz", tilt_rad, p.tilt_max_rad},
      {R::kAngularRate, "angular_velocity_desired_radps", r.attitude.angular_velocity_desired_radps.norm(),
       p.angular_rate_max_radps},
      {R::kAngularAcceleration, "angular_accel_desired_radps2",
       r.attitude.angular_acceleration_desired_radps2.norm(), p.angular_acceleration_max_radps2},
      {R::kThrust, "thrust_N", r.attitude.thrust_N.value_or(0.0), p.thrust_max_N},
  };
  for (const auto& b : bounds)
    if (b.value > b.limit) return reject(b.reason, b.field, b.value, b.limit);
  return {};
}

void describe(const SetpointVerdict& v, std::span<char> out) {
  if (out.empty()) return;
  const char* name = to_string(v.reason);
  int n = 0;
  if (v.reason == SetpointReject::kOutsideVolume) {
    n = std::snprintf(out.data(), out.size(), "%s: %s %.4g beyond %.4g", name, v.field, v.value, v.limit);
  } else if (v.limit != 0.0 || v.value != 0.0) {
    n = std::snprintf(out.data(), out.size(), "%s: %s %.4g > %.4g", name, v.field, v.value, v.limit);
  } else if (*v.field != '\0') {
    n = std::snprintf(out.data(), out.size(), "%s: %s", name, v.field);
  } else {
    n = std::snprintf(out.data(), out.size(), "%s", name);
  }
  (void)n;  // snprintf truncates and terminates
}

}  // namespace tf::control
