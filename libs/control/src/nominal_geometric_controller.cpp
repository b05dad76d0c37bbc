// Nominal geometric controller, thesis (5.6)-(5.11).
#include "tf/control/nominal_geometric_controller.hpp"

#include <cmath>
#include <string>

#include "tf/control/desired_attitude.hpp"
#include "tf/math/so3.hpp"
#include "collective_thrust.hpp"
#include "tf/params/checks.hpp"

namespace tf::control {
namespace {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace

void NominalGeometricParams::validate() const {
  const std::string p = "NominalGeometricParams.";
  params::require_closed(p + "gravity_mps2", gravity_mps2, 0.0, 100.0);
  params::require_positive(p + "mass_kg", mass_kg);
  params::require_spd(p + "inertia_kgm2", inertia_kgm2);
  params::require_spd(p + "Kp_N_per_m", Kp_N_per_m);
  params::require_spd(p + "Kv_N_per_mps", Kv_N_per_mps);
  params::require_spd(p + "Kr_Nm_per_rad", Kr_Nm_per_rad);
  params::require_spd(p + "Kw_Nms_per_rad", Kw_Nms_per_rad);
  detail::require_thrust_limits(min_thrust_N, max_thrust_N, p);
  params::require_positive(p + "min_force_N", min_force_N);
  params::check_fields<NominalGeometricParams>(*this, kNominalFields, p);
}

void NominalGainDesign::validate() const {
  params::check_fields<NominalGainDesign>(*this, kNominalGainDesignFields, "NominalGainDesign.");
}

NominalGeometricParams NominalGeometricParams::for_vehicle(double mass_kg, const Mat3& inertia_kgm2,
                                                           double position_bandwidth_radps,
                                                           double attitude_bandwidth_radps) {
  NominalGeometricParams p;
  p.mass_kg = mass_kg;
  p.inertia_kgm2 = inertia_kgm2;
  const double wp = position_bandwidth_radps;
  const double wa = attitude_bandwidth_radps;
  p.Kp_N_per_m = mass_kg * wp * wp * Mat3::Identity();
  p.Kv_N_per_mps = 2.0 * 1.0 * mass_kg * wp * Mat3::Identity();
  p.Kr_Nm_per_rad = wa * wa * inertia_kgm2;
  p.Kw_Nms_per_rad = 2.0 * 0.9 * wa * inertia_kgm2;
  return p;
}

NominalGeometricParams NominalGeometricParams::thesis_ch5() {
  const double m = 2.95;
  NominalGeometricParams p = for_vehicle(m, 0.5 * Mat3::Identity(), std::sqrt(10.0 / m), 10.0);
  // The thesis gives no gains. K_p sets the steady offsets under scenario A's [5, 3, 0] N
  // (f / K_p), hence the nominal MAE: 10.7 N/m puts it near the thesis's 0.495 / 0.297 m
  // (docs/results.md). K_v = 9.5 N s/m (zeta 0.85 instead of 1)
  // damps the 1 m initial error of the figure-8 faster, which is what bounds the
  // compensated (ESN) error in x. Both laws fly the same gains.
  p.Kp_N_per_m = 10.7 * Mat3::Identity();
  p.Kv_N_per_mps = 9.5 * Mat3::Identity();
  return p;
}

NominalGeometricController::NominalGeometricController(const NominalGeometricParams& params)
    : params_(params) {
  params_.validate();
  reset();
}

void NominalGeometricController::reset() {
  compensation_ = DisturbanceCompensation{};
  status_ = ControllerStatus{};
  status_.mass_estimate_kg = params_.mass_kg;
  status_.inertia_estimate_kgm2 = params_.inertia_kgm2;
  has_previous_compensation_ = false;
  previous_compensation_force_ned_N_.setZero();
  compensation_rate_ned_Nps_.setZero();
}

dynamics::ThrustTorque NominalGeometricController::update(const dynamics::RigidBodyState& state,
                                                          const ReferencePoint& ref, double dt_s) {
  params::require_non_negative("NominalGeometricController::update dt_s", dt_s);
  const NominalGeometricParams& P = params_;
  const Mat3& R = state.R_ned_from_body;
  const Vec3& w = state.angular_velocity_body_radps;
  const double m = P.mass_kg;
  const Vec3 ge3(0.0, 0.0, P.gravity_mps2);

  ControllerStatus& s = status_;
  s.mode = ref.mode;
  s.saturation = SaturationFlags{};
  const Vec3 e_p = state.position_ned_m - ref.position_ned_m;  // (5.8a)
  const Vec3 e_v = state.velocity_ned_mps - ref.velocity_ned_mps;  // (5.8b)
  s.position_error_ned_m = e_p;
  s.velocity_error_ned_mps = e_v;

  DesiredAttitude desired;
  double thrust_N = 0.0;
  if (ref.mode == ReferenceMode::kPosition) {
    const Mat3& Kp = P.Kp_N_per_m;
    const Mat3& Kv = P.Kv_N_per_mps;
    ThrustVectorDerivatives f;
    f.force_ned_N = -Kp * e_p - Kv * e_v - m * ge3 + m * ref.acceleration_ned_mps2  // (5.6)
                    - compensation_.force_ned_N;                                   // (5.10)
    // Flatness feed-forward from the reference (Mellinger & Kumar [105]): f' ~ m j_ref,
    // f'' ~ m s_ref; see the adaptive controller and libs/control/README.md.
    f.force_rate_ned_Nps = m * ref.jerk_ned_mps3;
    f.force_acceleration_ned_Nps2 = m * ref.snap_ned_mps4;
    if (P.feed_forward_compensation_rate) {
      // d/dt of the -f_a_hat term of f_u: the compensation's own rate (file comment).
      const Vec3& c = compensation_.force_ned_N;
      if (has_previous_compensation_) {
        const Vec3 raw = (c - previous_compensation_force_ned_N_) / dt_s;
        const double a = dt_s / (P.compensation_rate_filter_s + dt_s);
        compensation_rate_ned_Nps_ += a * (raw - compensation_rate_ned_Nps_);
      }
      previous_compensation_force_ned_N_ = c;
      has_previous_compensation_ = true;
      f.force_rate_ned_Nps -= compensation_rate_ned_Nps_;
    }
    desired = desired_attitude_from_thrust(f, ref.yaw_rad, ref.yaw_rate_radps,
                                           ref.yaw_acceleration_radps2, R.col(2), P.min_force_N);
    thrust_N = -f.force_ned_N.dot(R.col(2));  // Mellinger: project on the current thrust axis
    s.thrust_vector_ned_N = f.force_ned_N;
  } else {
    const auto command = detail::attitude_mode_command(ref.attitude, m * P.gravity_mps2);
    desired = command.desired;
    thrust_N = command.thrust_N;
    s.thrust_vector_ned_N = -thrust_N * desired.R_ned_from_desired.col(2);
  }
  s.saturation.thrust_direction_degenerate = desired.degenerate;
  thrust_N = detail::clamp_collective_thrust_N(thrust_N, P.min_thrust_N, P.max_thrust_N, s.saturation);

  const Mat3& R_ref = desired.R_ned_from_desired;
  const Vec3 r = 0.5 * math::vee(R_ref.transpose() * R - R.transpose() * R_ref);  // (5.8c)
  const Vec3 w_err = w - R.transpose() * (R_ref * desired.angular_velocity_desired_radps);  // (5.8d)
  const Vec3 torque = -P.Kr_Nm_per_rad * r - P.Kw_Nms_per_rad * w_err   // (5.7)
                      - compensation_.torque_body_Nm;                    // (5.11)

  s.attitude_error_rad = r;
  s.angular_velocity_error_body_radps = w_err;
  s.attitude_error_angle_rad = math::rotation_angle_between(R, R_ref);
  s.R_ned_from_desired = R_ref;
  s.angular_velocity_desired_radps = desired.angular_velocity_desired_radps;
  s.angular_acceleration_desired_radps2 = desired.angular_acceleration_desired_radps2;
  ++s.update_count;

  dynamics::ThrustTorque out;
  out.thrust_N = thrust_N;
  out.torque_body_Nm = torque;
  return out;
}

}  // namespace tf::control
