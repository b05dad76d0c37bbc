// Robust adaptive geometric controller on SE(3), thesis Ch. 4. Equation numbers refer
// to the thesis; the derivation of the inertia law (4.18) is in libs/control/README.md.
#include "tf/control/adaptive_geometric_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tf/control/desired_attitude.hpp"
#include "tf/control/gain_condition.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/math/so3.hpp"
#include "collective_thrust.hpp"
#include "tf/params/checks.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

bool is_diagonal(const Mat3& m) { return (m - Mat3(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0; }

/// Gains per unit inertia of the scheduled law: k_i = K(i, i) / J_bar0(i, i).
Vec3 gains_per_inertia(const Mat3& K, const Mat3& J0) { return K.diagonal().cwiseQuotient(J0.diagonal()); }

/// (4.19) for the scheduled gains at a diagonal true inertia J: K = diag(k) J.
void check_scheduled_gain_condition(const AdaptiveGeometricParams& P, const Vec3& J_diag, const char* where) {
  GainConditionInputs g;
  g.Kr = gains_per_inertia(P.Kr_Nm_per_rad, P.initial_inertia_kgm2).cwiseProduct(J_diag).asDiagonal();
  g.Kw = gains_per_inertia(P.Kw_Nms_per_rad, P.initial_inertia_kgm2).cwiseProduct(J_diag).asDiagonal();
  g.inertia_min_eigenvalue_kgm2 = J_diag.minCoeff();
  g.inertia_max_eigenvalue_kgm2 = J_diag.maxCoeff();
  g.c = P.c_per_s;
  check_gain_condition(g, where);
}

}  // namespace

double AdaptiveGeometricController::thrust_axis_error_scale(double theta_rad, double start_rad, double end_rad) {
  if (theta_rad <= start_rad) return 1.0;
  if (theta_rad >= end_rad) return 0.0;
  // Raised cosine: C^1 at both ends, monotone.
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (theta_rad - start_rad) / (end_rad - start_rad)));
}

void AdaptiveGeometricParams::validate() const {
  const std::string p = "AdaptiveGeometricParams.";
  params::require_closed(p + "gravity_mps2", gravity_mps2, 0.0, 100.0);
  params::require_positive(p + "initial_mass_kg", initial_mass_kg);
  params::require_spd(p + "initial_inertia_kgm2", initial_inertia_kgm2);
  params::require_spd(p + "Kp_per_s", Kp_per_s);
  params::require_spd(p + "Kv_per_s", Kv_per_s);
  params::require_spd(p + "Kr_Nm_per_rad", Kr_Nm_per_rad);
  params::require_spd(p + "Kw_Nms_per_rad", Kw_Nms_per_rad);
  params::check_fields<AdaptiveGeometricParams>(*this, kAdaptiveFields, p);
  params::require_positive(p + "mass_projection_center_kg", mass_projection_center_kg);
  mass_projection.validate((p + "mass_projection").c_str());
  const double mass_lower = mass_projection_center_kg - mass_projection.radius - mass_projection.epsilon;
  if (!(mass_lower > 0.0)) {
    throw std::invalid_argument(p + "mass_projection: centre - radius - epsilon must be > 0 so "
                                    "that m_bar stays positive, got " + std::to_string(mass_lower));
  }
  if (std::abs(initial_mass_kg - mass_projection_center_kg) > mass_projection.radius) {
    throw std::invalid_argument(p + "initial_mass_kg: expected within mass_projection.radius of "
                                    "mass_projection_center_kg (h(m_bar(0)) <= 0, Prop. 4.4.1)");
  }
  if (!inertia_projection_center_kgm2.allFinite()) {
    throw std::invalid_argument(p + "inertia_projection_center_kgm2: expected finite entries");
  }
  for (int i = 0; i < 3; ++i) {
    const std::string name = p + "inertia_projection[" + std::to_string(i) + "]";
    const BallProjectionParams& ball = inertia_projection[static_cast<std::size_t>(i)];
    ball.validate(name.c_str());
    // The outer ball (h = 1, Prop. 4.5.2) must exclude J_bar_ii <= 0: a non-positive
    // diagonal entry is no inertia and turns the feed-forward of (4.17) against the loop.
    const double diagonal_lower = inertia_projection_center_kgm2(i, i) - ball.radius - ball.epsilon;
    if (!(diagonal_lower > 0.0)) {
      throw std::invalid_argument(name + ": inertia_projection_center_kgm2(" + std::to_string(i) + ", " +
                                  std::to_string(i) + ") - radius - epsilon must be > 0 so that J_bar(" +
                                  std::to_string(i) + ", " + std::to_string(i) + ") stays positive, got " +
                                  std::to_string(diagonal_lower));
    }
    const double dist = (initial_inertia_kgm2.col(i) - inertia_projection_center_kgm2.col(i)).norm();
    if (dist > inertia_projection[static_cast<std::size_t>(i)].radius) {
      throw std::invalid_argument(p + "initial_inertia_kgm2: column " + std::to_string(i) +
                                  " must lie within " + name + ".radius of the centre (Prop. 4.5.2)");
    }
  }
  params::require_positive(p + "gain_check_inertia_min_eigenvalue_kgm2", gain_check_inertia_min_eigenvalue_kgm2);
  params::require_positive(p + "gain_check_inertia_max_eigenvalue_kgm2", gain_check_inertia_max_eigenvalue_kgm2);
  if (gain_check_inertia_max_eigenvalue_kgm2 < gain_check_inertia_min_eigenvalue_kgm2) {
    throw std::invalid_argument(p + "gain_check_inertia_max_eigenvalue_kgm2: expected >= the minimum");
  }
  detail::require_thrust_limits(min_thrust_N, max_thrust_N, p);
  params::require_positive(p + "min_force_N", min_force_N);
  if (!(thrust_axis_error_blend_start_rad > 0.0) ||
      !(thrust_axis_error_blend_end_rad > thrust_axis_error_blend_start_rad) ||
      !(thrust_axis_error_blend_end_rad <= std::numbers::pi)) {
    throw std::invalid_argument(p + "thrust_axis_error_blend_start_rad / thrust_axis_error_blend_end_rad: expected "
                                    "0 < start < end <= pi, got " + std::to_string(thrust_axis_error_blend_start_rad) +
                                " / " + std::to_string(thrust_axis_error_blend_end_rad));
  }
  if (scale_attitude_gains_with_inertia_estimate) {
    if (!is_diagonal(Kr_Nm_per_rad) || !is_diagonal(Kw_Nms_per_rad)) {
      throw std::invalid_argument(p + "Kr_Nm_per_rad, Kw_Nms_per_rad: expected diagonal matrices when "
                                      "scale_attitude_gains_with_inertia_estimate is on (per-axis scheduling)");
    }
  }
}

void AdaptiveGainDesign::validate() const {
  params::check_fields<AdaptiveGainDesign>(*this, kAdaptiveGainDesignFields, "AdaptiveGainDesign.");
}

AdaptiveGeometricParams AdaptiveGeometricParams::for_vehicle(double mass_kg, const Mat3& inertia_kgm2,
                                                             double mass_min_kg, double mass_max_kg,
                                                             const Vec3& inertia_max_diag_kgm2,
                                                             double attitude_bandwidth_radps,
                                                             double position_gain_per_s,
                                                             double yaw_bandwidth_radps) {
  AdaptiveGeometricParams p;
  p.initial_mass_kg = mass_kg;
  p.initial_inertia_kgm2 = inertia_kgm2;
  const double wn = attitude_bandwidth_radps;
  const double zeta = 0.9;
  p.Kr_Nm_per_rad = wn * wn * inertia_kgm2;
  p.Kw_Nms_per_rad = 2.0 * zeta * wn * inertia_kgm2;
  if (!(yaw_bandwidth_radps >= 0.0) || !std::isfinite(yaw_bandwidth_radps)) {
    throw std::invalid_argument("AdaptiveGeometricParams::for_vehicle: yaw_bandwidth_radps: expected finite >= 0 "
                                "(0 = attitude_bandwidth_radps), got " + std::to_string(yaw_bandwidth_radps));
  }
  if (yaw_bandwidth_radps > 0.0) {
    // Scale row and column 2 so K stays symmetric (J may have products of inertia).
    const double q = yaw_bandwidth_radps / wn;
    const Vec3 s_r(1.0, 1.0, q), s_w(1.0, 1.0, std::sqrt(q));
    p.Kr_Nm_per_rad = s_r.asDiagonal() * p.Kr_Nm_per_rad * s_r.asDiagonal();
    p.Kw_Nms_per_rad = s_w.asDiagonal() * p.Kw_Nms_per_rad * s_w.asDiagonal();
  }
  p.Kp_per_s = position_gain_per_s * Mat3::Identity();
  p.Kv_per_s = position_gain_per_s * Mat3::Identity();
  const double half_width = 0.5 * (mass_max_kg - mass_min_kg);
  p.mass_projection_center_kg = 0.5 * (mass_min_kg + mass_max_kg);
  p.mass_projection = BallProjectionParams{half_width, 0.1 * half_width};
  // Inertia sets: column i of J_bar within a ball around diag entry c_i e_i, where c_i is
  // the midpoint of [J_ii / 2, inertia_max_diag_i]. The thesis centres the ball at 0
  // (radius j0(i)), which admits J_bar_ii <= 0: with the disturbance of thesis 5.6.3
  // the estimate went to J_bar_yy = -0.29 kg m^2 and the feed-forward terms of (4.17)
  // then push the attitude away from R_d. epsilon is capped at half the lower edge so
  // that the outer ball (h = 1) still keeps every diagonal entry above J_ii / 4.
  p.inertia_projection_center_kgm2.setZero();
  for (int i = 0; i < 3; ++i) {
    const double lower = 0.5 * inertia_kgm2(i, i);
    const double upper = inertia_max_diag_kgm2(i);
    if (!(upper >= inertia_kgm2(i, i)) || !std::isfinite(upper)) {
      throw std::invalid_argument("AdaptiveGeometricParams::for_vehicle: inertia_max_diag_kgm2(" +
                                  std::to_string(i) + ") must be finite and >= inertia_kgm2(" + std::to_string(i) +
                                  ", " + std::to_string(i) + "), got " + std::to_string(upper));
    }
    const double radius = 0.5 * (upper - lower);
    p.inertia_projection_center_kgm2(i, i) = 0.5 * (upper + lower);
    p.inertia_projection[static_cast<std::size_t>(i)] =
        BallProjectionParams{radius, std::min(0.1 * radius, 0.5 * lower)};
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia_kgm2, Eigen::EigenvaluesOnly);
  p.gain_check_inertia_min_eigenvalue_kgm2 = eig.eigenvalues().minCoeff();
  p.gain_check_inertia_max_eigenvalue_kgm2 =
      std::max(eig.eigenvalues().maxCoeff(), inertia_max_diag_kgm2.maxCoeff());
  // Mass rate. Near hover the regressor of (4.2) is y ~ g (p~_z' + k p~_z), so (4.2) acts
  // on the vertical axis like an extra PI term with proportional gain gamma_m g^2 / m
  // (1/s^2) on top of the backstepping stiffness K_v K_p + 1 = k^2 + 1. gamma_m is chosen
  // so that this term is 20 % of that stiffness. The earlier 0.15 m (thesis 5.6.3:
  // 14.4 1/s^2 against 10 1/s^2) let the estimate run to the projection bound within
  // 0.5 s of the 1 m initial error and the loop diverged. gamma_J = 0.1 lambda_min(J):
  // larger values let J_bar swing by multiples of J within one attitude transient and
  // the feed-forward torques then exceed the rotors' authority.
  const double k = position_gain_per_s;
  p.gamma_mass = kMassAdaptationStiffnessShare * mass_kg * (k * k + 1.0) / (p.gravity_mps2 * p.gravity_mps2);
  p.gamma_inertia = 0.1 * eig.eigenvalues().minCoeff();
  // c: half of the (4.19) bound for these gains, so the check passes with margin.
  GainConditionInputs g;
  g.Kr = p.Kr_Nm_per_rad;
  g.Kw = p.Kw_Nms_per_rad;
  g.inertia_min_eigenvalue_kgm2 = p.gain_check_inertia_min_eigenvalue_kgm2;
  g.inertia_max_eigenvalue_kgm2 = p.gain_check_inertia_max_eigenvalue_kgm2;
  p.c_per_s = 0.5 * evaluate_gain_condition(g).c_max;
  return p;
}

double AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(double control_period_s) {
  if (!(control_period_s > 0.0) || !std::isfinite(control_period_s)) {
    throw std::invalid_argument("AdaptiveGeometricParams::recommended_attitude_bandwidth_radps: control_period_s: "
                                "expected finite > 0, got " + std::to_string(control_period_s));
  }
  // w_n Ts <= 0.2: about 30 samples per closed-loop period. At 50 Hz (thesis 5.6.3) this
  // is 10 rad/s, the bandwidth of the nominal thesis_ch5 gains (K_r = 50, K_w = 9 for
  // J = 0.5 I); 20 rad/s there put K_r at 200 N m/rad against ~6 N m of roll authority at
  // hover thrust and both the adaptive and the log-map law flipped the vehicle.
  return std::min(kDefaultAttitudeBandwidthRadps, 0.2 / control_period_s);
}

double AdaptiveGeometricParams::recommended_position_gain_per_s(double attitude_bandwidth_radps) {
  if (!(attitude_bandwidth_radps > 0.0) || !std::isfinite(attitude_bandwidth_radps)) {
    throw std::invalid_argument("AdaptiveGeometricParams::recommended_position_gain_per_s: "
                                "attitude_bandwidth_radps: expected finite > 0, got " +
                                std::to_string(attitude_bandwidth_radps));
  }
  // K_p = K_v = k gives the position natural frequency sqrt(k^2 + 1); k = 0.15 w_n keeps
  // it at ~1/5.5 of the attitude bandwidth (cascade separation), capped at the thesis-4.6
  // value k = 3.
  return std::min(kDefaultPositionGainPerS, 0.15 * attitude_bandwidth_radps);
}

AdaptiveGeometricParams AdaptiveGeometricParams::thesis_parrot_mini() {
  const Mat3 J = 1e-4 * Vec3(0.5829, 0.7169, 1.0).asDiagonal();
  AdaptiveGeometricParams p =
      for_vehicle(0.063, J, 0.04, 0.12, Vec3(0.0030, 0.0037, 0.0051), 20.0, 3.0);
  p.gravity_mps2 = 9.8;  // thesis 4.6.1
  p.gamma_mass = 0.01;
  p.gamma_inertia = 1e-5;
  // Keep 10 % of the rotors' collective range for torques: allocation gives thrust
  // priority, so a command at the rotor limit would leave no attitude authority.
  const dynamics::VehicleParams vehicle = dynamics::presets::parrot_mini();
  p.max_thrust_N = 0.9 * 4.0 * vehicle.rotor.thrust_coefficient_N_per_radps2 *
                   vehicle.rotor.max_speed_radps * vehicle.rotor.max_speed_radps;
  p.c_per_s = 0.1;       // (4.19) bound is 0.167 for these gains and J up to 0.0051 kg m^2
  return p;
}

AdaptiveGeometricParams AdaptiveGeometricParams::without_adaptation() const {
  AdaptiveGeometricParams p = *this;
  p.adapt_mass = false;
  p.adapt_inertia = false;
  return p;
}

AdaptiveGeometricController::AdaptiveGeometricController(const AdaptiveGeometricParams& params)
    : params_(params) {
  params_.validate();
  if (params_.adapt_inertia && params_.scale_attitude_gains_with_inertia_estimate) {
    // The proof's gains are K(J) of the true J; check (4.19) at both ends of the set the
    // true inertia may take: J_bar(0) and the largest diagonal the projection admits.
    // (4.21), (4.22) are invariant under a uniform scaling of J, so this covers the thesis
    // jump (51x on every axis to within 1 %).
    Vec3 J_top;
    for (int i = 0; i < 3; ++i) {
      J_top(i) = params_.inertia_projection_center_kgm2(i, i) + params_.inertia_projection[static_cast<std::size_t>(i)].radius;
    }
    check_scheduled_gain_condition(params_, params_.initial_inertia_kgm2.diagonal(),
                                   "AdaptiveGeometricController (scheduled gains at J_bar(0); "
                                   "AdaptiveGeometricParams.c_per_s, Kr_Nm_per_rad, Kw_Nms_per_rad)");
    check_scheduled_gain_condition(params_, J_top,
                                   "AdaptiveGeometricController (scheduled gains at the largest projected J; "
                                   "AdaptiveGeometricParams.c_per_s, Kr_Nm_per_rad, Kw_Nms_per_rad)");
  } else if (params_.adapt_inertia) {
    GainConditionInputs g;
    g.Kr = params_.Kr_Nm_per_rad;
    g.Kw = params_.Kw_Nms_per_rad;
    g.inertia_min_eigenvalue_kgm2 = params_.gain_check_inertia_min_eigenvalue_kgm2;
    g.inertia_max_eigenvalue_kgm2 = params_.gain_check_inertia_max_eigenvalue_kgm2;
    g.c = params_.c_per_s;
    check_gain_condition(g, "AdaptiveGeometricController (AdaptiveGeometricParams.c_per_s, "
                            "Kr_Nm_per_rad, Kw_Nms_per_rad)");
  }
  reset();
}

void AdaptiveGeometricController::reset() {
  mass_estimate_kg_ = params_.initial_mass_kg;
  inertia_estimate_kgm2_ = params_.initial_inertia_kgm2;
  last_inertia_regressor_.setZero();
  identification_ = InertiaIdentification{};
  compensation_ = DisturbanceCompensation{};
  status_ = ControllerStatus{};
  status_.mass_estimate_kg = mass_estimate_kg_;
  status_.inertia_estimate_kgm2 = inertia_estimate_kgm2_;
}

dynamics::ThrustTorque AdaptiveGeometricController::update(const dynamics::RigidBodyState& state,
                                                           const ReferencePoint& ref, double dt_s) {
  params::require_non_negative("AdaptiveGeometricController::update dt_s", dt_s);
  const AdaptiveGeometricParams& P = params_;
  const Vec3& p = state.position_ned_m;
  const Vec3& v = state.velocity_ned_mps;
  const Mat3& R = state.R_ned_from_body;
  const Vec3& w = state.angular_velocity_body_radps;
  const Vec3 ge3(0.0, 0.0, P.gravity_mps2);
  const double m_bar = mass_estimate_kg_;

  ControllerStatus& s = status_;
  s.mode = ref.mode;
  s.saturation = SaturationFlags{};
  s.position_error_ned_m = p - ref.position_ned_m;  // (4.4)

  DesiredAttitude desired;
  double thrust_N = 0.0;
  double mass_regressor = 0.0;  // y of Prop. 4.4.1
  if (ref.mode == ReferenceMode::kPosition) {
    const Mat3& Kp = P.Kp_per_s;
    const Mat3& Kv = P.Kv_per_s;
    // Backstepping (4.3)-(4.5).
    const Vec3 e_p = s.position_error_ned_m;
    const Vec3 v_r = ref.velocity_ned_mps - Kp * e_p;               // (4.3)
    const Vec3 e_v = v - v_r;                                        // (4.5)
    const Vec3 e_p1 = v - ref.velocity_ned_mps;                      // p~'
    const Vec3 v_r1 = ref.acceleration_ned_mps2 - Kp * e_p1;         // v_r'
    const Vec3 u = -Kv * e_v - e_p - ge3 + v_r1;                     // f / m_bar

    ThrustVectorDerivatives f;
    f.force_ned_N = m_bar * u - compensation_.force_ned_N;  // (4.1), (5.10)
    // Flatness feed-forward: the derivatives of f are taken from the reference part
    // m_bar a_ref alone (m_bar j_ref, m_bar s_ref), as in Mellinger & Kumar [105]. The
    // feedback part's derivatives would need the measured acceleration; predicting them
    // from the designed error dynamics biases R_d whenever an unmodelled force holds
    // the errors away from zero. See libs/control/README.md.
    f.force_rate_ned_Nps = m_bar * ref.jerk_ned_mps3;
    f.force_acceleration_ned_Nps2 = m_bar * ref.snap_ned_mps4;
    desired = desired_attitude_from_thrust(f, ref.yaw_rad, ref.yaw_rate_radps,
                                           ref.yaw_acceleration_radps2, R.col(2), P.min_force_N);
    thrust_N = f.force_ned_N.norm();  // (4.7)
    if (thrust_N > P.min_force_N) {
      // Large-error deviation from (4.7), see thrust_axis_error_blend_start_rad.
      const double cos_theta = std::clamp(-R.col(2).dot(f.force_ned_N) / thrust_N, -1.0, 1.0);
      const double scale = thrust_axis_error_scale(std::acos(cos_theta), P.thrust_axis_error_blend_start_rad,
                                                   P.thrust_axis_error_blend_end_rad);
      // T = sigma |f| + (1 - sigma) min(|f|, m_bar g): far from R_d the collective drops to
      // at most the weight. Not to 0: with thrust-first allocation the collective sets
      // the rotors' room for differential thrust, and at the lower rotor limit there is
      // none; the hover collective (mid-range on a typical vehicle) gives about the
      // largest torque while pushing the inverted vehicle down by at most 1 g.
      const double recovery_N = std::min(thrust_N, m_bar * P.gravity_mps2);
      s.saturation.thrust_reduced_for_attitude = scale < 1.0 && recovery_N < thrust_N;
      thrust_N = scale * thrust_N + (1.0 - scale) * recovery_N;
    }
    s.velocity_error_ned_mps = e_v;
    s.thrust_vector_ned_N = f.force_ned_N;
    mass_regressor = -e_v.dot(u);  // v~^T (K_v v~ + p~ + g e3 - v_r'), (4.2)
  } else {
    const auto command = detail::attitude_mode_command(ref.attitude, m_bar * P.gravity_mps2);
    desired = command.desired;
    thrust_N = command.thrust_N;
    s.velocity_error_ned_mps = v - ref.velocity_ned_mps;
    s.thrust_vector_ned_N = -thrust_N * desired.R_ned_from_desired.col(2);
  }
  s.saturation.thrust_direction_degenerate = desired.degenerate;
  thrust_N = detail::clamp_collective_thrust_N(thrust_N, P.min_thrust_N, P.max_thrust_N, s.saturation);

  // Attitude errors (4.11), (4.12) in the body frame.
  const Mat3& R_d = desired.R_ned_from_desired;
  const Mat3 R_db = R.transpose() * R_d;
  const Vec3 r = math::so3_log(R_db);
  const Vec3 w_d = R_db * desired.angular_velocity_desired_radps;
  const Vec3 a_d = R_db * desired.angular_acceleration_desired_radps2;
  const Vec3 w_err = w_d - w;
  const Mat3& J_bar = inertia_estimate_kgm2_;
  const Mat3 Jl_inv = math::so3_left_jacobian_inverse(r);

  // Gains: fixed (4.17), or scheduled with J_bar (scale_attitude_gains_with_inertia_estimate).
  Vec3 k_r = Vec3::Zero(), k_w = Vec3::Zero();
  if (P.scale_attitude_gains_with_inertia_estimate) {
    k_r = gains_per_inertia(P.Kr_Nm_per_rad, P.initial_inertia_kgm2);
    k_w = gains_per_inertia(P.Kw_Nms_per_rad, P.initial_inertia_kgm2);
    last_Kr_ = k_r.cwiseProduct(J_bar.diagonal()).asDiagonal();
    last_Kw_ = k_w.cwiseProduct(J_bar.diagonal()).asDiagonal();
  } else {
    last_Kr_ = P.Kr_Nm_per_rad;
    last_Kw_ = P.Kw_Nms_per_rad;
  }

  // Torque (4.17) with the compensation (5.11); the proportional term saturated at large
  // errors (attitude_error_saturation_rad).
  const double r_norm = r.norm();
  const Vec3 r_fb = r_norm > P.attitude_error_saturation_rad ? Vec3(r * (P.attitude_error_saturation_rad / r_norm)) : r;
  const Vec3 torque = J_bar * a_d - J_bar * w.cross(w_d) + w.cross(J_bar * w) +
                      Jl_inv.transpose() * (last_Kr_ * r_fb) + last_Kw_ * w_err - compensation_.torque_body_Nm;

  // Inertia adaptation (4.18) as re-derived from dV5/dt, projected per column (Prop. 4.5.2).
  const Vec3 e = w_err + P.c_per_s * r;
  last_inertia_regressor_ = e * a_d.transpose() + e * (w_d.transpose() * math::hat(w)) -
                            math::hat(w) * e * w.transpose();
  if (P.scale_attitude_gains_with_inertia_estimate) {
    // Extension for the scheduled gains: -K(J_bar) = -K(J) + K(J~) puts
    // e^T (J_l^-T diag(k_r) diag(J~) r~ + diag(k_w) diag(J~) w~) into dV5/dt, i.e.
    // tr(J~^T diag(k_r (J_l^-1 e) r~ + k_w e w~)) elementwise on the diagonal.
    const Vec3 Jl_inv_e = Jl_inv * e;
    last_inertia_regressor_.diagonal() +=
        k_r.cwiseProduct(Jl_inv_e).cwiseProduct(r_fb) + k_w.cwiseProduct(e).cwiseProduct(w_err);
  }
  if (P.identify_inertia_from_torque) {
    // Replaces (4.18) (and its extension): see identify_inertia_from_torque.
    last_inertia_regressor_.setZero();
    if (dt_s > 0.0) last_inertia_regressor_.diagonal() = identify_inertia_rate(w, dt_s);
    identification_.last_torque_Nm = torque;
  }
  const double inertia_rate =
      P.identify_inertia_from_torque ? P.inertia_identification_rate_per_s : P.gamma_inertia;
  if (P.adapt_inertia && dt_s > 0.0) {
    for (int i = 0; i < 3; ++i) {
      const auto step = projected_euler_step<3>(
          inertia_estimate_kgm2_.col(i), last_inertia_regressor_.col(i),
          P.inertia_projection_center_kgm2.col(i), P.inertia_projection[static_cast<std::size_t>(i)],
          inertia_rate, dt_s);
      inertia_estimate_kgm2_.col(i) = step.value;
      s.saturation.inertia_projection_active |= step.active;
    }
  }
  // Mass adaptation (4.2) with projection (Prop. 4.4.1); position mode only, and paused
  // while the thrust is clamped (anti-windup).
  const bool thrust_clamped =
      s.saturation.thrust_at_min || s.saturation.thrust_at_max || s.saturation.thrust_reduced_for_attitude;
  if (P.adapt_mass && dt_s > 0.0 && ref.mode == ReferenceMode::kPosition && !thrust_clamped) {
    const auto step = projected_euler_step<1>(
        Eigen::Matrix<double, 1, 1>(mass_estimate_kg_), Eigen::Matrix<double, 1, 1>(mass_regressor),
        Eigen::Matrix<double, 1, 1>(P.mass_projection_center_kg), P.mass_projection, P.gamma_mass, dt_s);
    mass_estimate_kg_ = step.value(0);
    s.saturation.mass_projection_active = step.active;
  }

  s.attitude_error_rad = r;
  s.angular_velocity_error_body_radps = w_err;
  s.attitude_error_angle_rad = r.norm();
  s.R_ned_from_desired = R_d;
  s.angular_velocity_desired_radps = desired.angular_velocity_desired_radps;
  s.angular_acceleration_desired_radps2 = desired.angular_acceleration_desired_radps2;
  s.mass_estimate_kg = mass_estimate_kg_;
  s.inertia_estimate_kgm2 = inertia_estimate_kgm2_;
  ++s.update_count;

  dynamics::ThrustTorque out;
  out.thrust_N = thrust_N;
  out.torque_body_Nm = torque;
  return out;
}

Vec3 AdaptiveGeometricController::identify_inertia_rate(const Vec3& w, double dt_s) {
  const AdaptiveGeometricParams& P = params_;
  InertiaIdentification& id = identification_;
  const Vec3 products(w.y() * w.z(), w.x() * w.z(), w.x() * w.y());
  if (!id.started) {
    // Start the filters on a history at rest: the current rates held, no torque. (A
    // command given before the first step with dt > 0 has not been fed through F yet, so
    // starting F[tau] at it would predict an acceleration that F[w'] = 0 does not show.)
    id.started = true;
    id.rate_filtered_radps = w;
    id.products_filtered_rad2ps2 = products;
    id.torque_lagged_Nm.setZero();
    id.torque_filtered_Nm.setZero();
    return Vec3::Zero();
  }
  const double a = P.inertia_identification_filter_radps;
  const double alpha = 1.0 - std::exp(-a * dt_s);
  const double T_lag = P.inertia_identification_torque_lag_s;
  const double beta = T_lag > 0.0 ? 1.0 - std::exp(-dt_s / T_lag) : 1.0;
  id.torque_lagged_Nm += beta * (id.last_torque_Nm - id.torque_lagged_Nm);
  id.torque_filtered_Nm += alpha * (id.torque_lagged_Nm - id.torque_filtered_Nm);
  id.rate_filtered_radps += alpha * (w - id.rate_filtered_radps);
  id.products_filtered_rad2ps2 += alpha * (products - id.products_filtered_rad2ps2);
  const Vec3 accel = a * (w - id.rate_filtered_radps);  // F[w']
  const Vec3& g = id.products_filtered_rad2ps2;
  Mat3 Phi;
  Phi << accel.x(), -g.x(), g.x(),
         g.y(), accel.y(), -g.y(),
         -g.z(), g.z(), accel.z();
  const Vec3 theta = inertia_estimate_kgm2_.diagonal();
  const double nu = P.inertia_identification_excitation_radps2 * P.inertia_identification_excitation_radps2;
  // Axis i's equation moves J_bar_ii only: the gyroscopic entries (small on a
  // quadrotor) enter the prediction but not the gradient, so the large error of one axis
  // right after a change of J does not drag the other axes' estimates along.
  Vec3 rate = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const double prediction_error_Nm = Phi.row(i).dot(theta) - id.torque_filtered_Nm(i);
    rate(i) = -Phi(i, i) * prediction_error_Nm / (nu + Phi(i, i) * Phi(i, i));
  }
  return rate;
}

}  // namespace tf::control
