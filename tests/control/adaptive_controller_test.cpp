#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/lyapunov.hpp"
#include "tf/dynamics/rigid_body.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/hover.hpp"
#include "attitude_references.hpp"
#include "closed_loop.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double kPi = 3.14159265358979323846;

trajectory::ReferencePoint hover_reference(const Vec3& p, double yaw = 0.0) {
  trajectory::ReferencePoint r;
  r.position_ned_m = p;
  r.yaw_rad = yaw;
  return r;
}

// A random case of the regressor checks: attitude and rate of the body, an attitude-mode
// reference with rate and acceleration, drawn from `rv` (three components in [-1, 1]) in
// this order.
struct AttitudeCase {
  dynamics::RigidBodyState x;
  trajectory::ReferencePoint ref;
};
template <class Draw>
AttitudeCase random_attitude_case(Draw& rv) {
  AttitudeCase c;
  c.x.R_ned_from_body = math::so3_exp(2.0 * rv());
  c.x.angular_velocity_body_radps = 3.0 * rv();
  c.ref.mode = trajectory::ReferenceMode::kAttitude;
  c.ref.attitude.R_ned_from_desired = math::so3_exp(2.0 * rv());
  c.ref.attitude.angular_velocity_desired_radps = 2.0 * rv();
  c.ref.attitude.angular_acceleration_desired_radps2 = 5.0 * rv();
  return c;
}

TEST(AdaptiveGeometric, HoverEquilibriumOutputs) {
  const AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  AdaptiveGeometricController controller(params);
  const Vec3 p(1.0, -2.0, -5.0);
  const double yaw = 0.7;
  const dynamics::RigidBodyState x =
      testing::hover_state(p, Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix());
  for (int k = 0; k < 100; ++k) {
    const dynamics::ThrustTorque u = controller.update(x, hover_reference(p, yaw), 0.002);
    EXPECT_NEAR(u.thrust_N, 0.063 * 9.8, 1e-14);
    EXPECT_LT(u.torque_body_Nm.norm(), 1e-15);
  }
  // At the equilibrium both adaptive laws are at rest.
  EXPECT_DOUBLE_EQ(controller.mass_estimate_kg(), 0.063);
  EXPECT_LT((controller.inertia_estimate_kgm2() - params.initial_inertia_kgm2).norm(), 1e-18);
  const ControllerStatus& s = controller.status();
  EXPECT_LT(s.attitude_error_angle_rad, 1e-15);
  EXPECT_LT((s.thrust_vector_ned_N - Vec3(0.0, 0.0, -0.063 * 9.8)).norm(), 1e-15);
  EXPECT_EQ(s.update_count, 100u);
  EXPECT_EQ(s.mode, trajectory::ReferenceMode::kPosition);
}

TEST(AdaptiveGeometric, PositionLawMatchesEquation41) {
  AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  params.Kp_per_s = Vec3(1.0, 2.0, 3.0).asDiagonal();
  params.Kv_per_s = Vec3(4.0, 5.0, 6.0).asDiagonal();
  AdaptiveGeometricController controller(params);
  dynamics::RigidBodyState x = testing::hover_state(Vec3(0.3, -0.2, -4.9));
  x.velocity_ned_mps = Vec3(0.1, 0.2, -0.3);
  trajectory::ReferencePoint ref = hover_reference(Vec3(0.0, 0.0, -5.0));
  ref.velocity_ned_mps = Vec3(0.5, 0.0, 0.0);
  ref.acceleration_ned_mps2 = Vec3(0.0, 0.4, 0.0);
  DisturbanceCompensation comp;
  comp.force_ned_N = Vec3(0.01, -0.02, 0.03);
  controller.set_compensation(comp);
  const dynamics::ThrustTorque u = controller.update(x, ref, 0.0);
  // Independent evaluation of (4.1)-(4.5) and (5.10).
  const Vec3 p_err = x.position_ned_m - ref.position_ned_m;
  const Vec3 v_r = ref.velocity_ned_mps - params.Kp_per_s * p_err;
  const Vec3 v_err = x.velocity_ned_mps - v_r;
  const Vec3 v_r_dot = ref.acceleration_ned_mps2 - params.Kp_per_s * (x.velocity_ned_mps - ref.velocity_ned_mps);
  const Vec3 f = 0.063 * (-params.Kv_per_s * v_err - p_err - Vec3(0, 0, 9.8) + v_r_dot) - comp.force_ned_N;
  EXPECT_LT((controller.status().thrust_vector_ned_N - f).norm(), 1e-15);
  EXPECT_NEAR(u.thrust_N, f.norm(), 1e-15);
  EXPECT_LT((controller.status().R_ned_from_desired.col(2) + f.normalized()).norm(), 1e-14);
  EXPECT_LT((controller.status().velocity_error_ned_mps - v_err).norm(), 1e-15);
}

TEST(AdaptiveGeometric, InertiaLawCancelsTheTraceTermOfV5Derivative) {
  // The re-derived (4.18): for every J~, e^T Y(J~) = tr(J~^T G) with
  // Y(J~) = J~ a_d - J~ hat(w) w_d + hat(w) J~ w (the J~ terms of J w~' under (4.17))
  // and G the regressor of the law. Checked at random states and references.
  const AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 50; ++k) {
    AdaptiveGeometricController controller(params);
    const auto [x, ref] = random_attitude_case(rv);
    controller.update(x, ref, 0.0);
    const ControllerStatus& s = controller.status();
    const Mat3 R_db = x.R_ned_from_body.transpose() * ref.attitude.R_ned_from_desired;
    const Vec3 w = x.angular_velocity_body_radps;
    const Vec3 w_d = R_db * ref.attitude.angular_velocity_desired_radps;
    const Vec3 a_d = R_db * ref.attitude.angular_acceleration_desired_radps2;
    const Vec3 e = s.angular_velocity_error_body_radps + params.c_per_s * s.attitude_error_rad;
    const Mat3 J_tilde = Mat3::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const double lhs = e.dot(J_tilde * a_d - J_tilde * w.cross(w_d) + w.cross(J_tilde * w));
    const double rhs = (J_tilde.transpose() * controller.last_inertia_regressor()).trace();
    EXPECT_NEAR(lhs, rhs, 1e-12 * (1.0 + std::abs(lhs))) << k;
  }
}

TEST(AdaptiveGeometric, ScheduledGainsLawCancelsTheExtendedTraceTerm) {
  // scale_attitude_gains_with_inertia_estimate: K(J_bar) = diag(k) diag(J_bar), so
  // -K(J_bar) = -K(J) + K(J~) adds J_l^-T diag(k_r) diag(J~) r~ + diag(k_w) diag(J~) w~ to
  // the J~ terms of J w~'. The extended regressor must satisfy e^T (all J~ terms) =
  // tr(J~^T G) for every J~; the gains must follow J_bar and equal the fixed ones at J_bar(0).
  AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  params.scale_attitude_gains_with_inertia_estimate = true;
  const Vec3 k_r = params.Kr_Nm_per_rad.diagonal().cwiseQuotient(params.initial_inertia_kgm2.diagonal());
  const Vec3 k_w = params.Kw_Nms_per_rad.diagonal().cwiseQuotient(params.initial_inertia_kgm2.diagonal());
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 50; ++k) {
    AdaptiveGeometricController controller(params);
    const auto [x, ref] = random_attitude_case(rv);
    controller.update(x, ref, 0.0);  // dt 0: J_bar stays J_bar(0)
    EXPECT_LT((controller.last_Kr_Nm_per_rad() - params.Kr_Nm_per_rad).norm(), 1e-15);
    EXPECT_LT((controller.last_Kw_Nms_per_rad() - params.Kw_Nms_per_rad).norm(), 1e-15);
    const ControllerStatus& s = controller.status();
    const Mat3 R_db = x.R_ned_from_body.transpose() * ref.attitude.R_ned_from_desired;
    const Vec3 w = x.angular_velocity_body_radps;
    const Vec3 w_d = R_db * ref.attitude.angular_velocity_desired_radps;
    const Vec3 a_d = R_db * ref.attitude.angular_acceleration_desired_radps2;
    const Vec3 r = s.attitude_error_rad;
    const Vec3 w_err = s.angular_velocity_error_body_radps;
    const Vec3 e = w_err + params.c_per_s * r;
    const Mat3 J_tilde = Mat3::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const Mat3 Kr_tilde = k_r.cwiseProduct(J_tilde.diagonal()).asDiagonal();
    const Mat3 Kw_tilde = k_w.cwiseProduct(J_tilde.diagonal()).asDiagonal();
    const Mat3 Jl_inv = math::so3_left_jacobian_inverse(r);
    const double lhs = e.dot(J_tilde * a_d - J_tilde * w.cross(w_d) + w.cross(J_tilde * w) +
                             Jl_inv.transpose() * (Kr_tilde * r) + Kw_tilde * w_err);
    const double rhs = (J_tilde.transpose() * controller.last_inertia_regressor()).trace();
    EXPECT_NEAR(lhs, rhs, 1e-9 * (1.0 + std::abs(lhs))) << k;
  }
  // With a moved estimate the gains follow it axis by axis.
  AdaptiveGeometricController controller(params);
  dynamics::RigidBodyState x;
  x.angular_velocity_body_radps = Vec3(2.0, -1.0, 0.5);
  trajectory::ReferencePoint ref;
  ref.mode = trajectory::ReferenceMode::kAttitude;
  ref.attitude.R_ned_from_desired = math::so3_exp(Vec3(0.3, -0.2, 0.1));
  for (int i = 0; i < 200; ++i) controller.update(x, ref, 0.002);
  const Vec3 J_bar = controller.inertia_estimate_kgm2().diagonal();
  ASSERT_GT((J_bar - params.initial_inertia_kgm2.diagonal()).norm(), 1e-9);  // it moved
  controller.update(x, ref, 0.0);
  EXPECT_LT((controller.last_Kr_Nm_per_rad().diagonal() - k_r.cwiseProduct(J_bar)).norm(), 1e-12);
  EXPECT_LT((controller.last_Kw_Nms_per_rad().diagonal() - k_w.cwiseProduct(J_bar)).norm(), 1e-12);
}

TEST(AdaptiveGeometric, ThrustBlendKeepsTheThesisLawNearTheDesiredAttitude) {
  // sigma(theta) of the large-error thrust blend: 1 up to start, raised cosine, 0 past end.
  const double a = 0.25 * std::numbers::pi, b = 0.5 * std::numbers::pi;
  EXPECT_EQ(AdaptiveGeometricController::thrust_axis_error_scale(0.0, a, b), 1.0);
  EXPECT_EQ(AdaptiveGeometricController::thrust_axis_error_scale(a, a, b), 1.0);
  EXPECT_NEAR(AdaptiveGeometricController::thrust_axis_error_scale(0.5 * (a + b), a, b), 0.5, 1e-15);
  EXPECT_EQ(AdaptiveGeometricController::thrust_axis_error_scale(b, a, b), 0.0);
  EXPECT_EQ(AdaptiveGeometricController::thrust_axis_error_scale(std::numbers::pi, a, b), 0.0);
  // Position mode, hover reference: level body -> T = |f| (4.7) exactly; upside down ->
  // T = min(|f|, m_bar g), flagged, and the mass law paused.
  const AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  trajectory::ReferencePoint ref;
  ref.position_ned_m = Vec3(0.0, 0.0, -5.0);
  dynamics::RigidBodyState x;
  x.position_ned_m = Vec3(0.0, 0.0, -4.0);  // 1 m low: |f| > m g
  x.velocity_ned_mps = Vec3(0.0, 0.0, 1.0);
  AdaptiveGeometricController level(params);
  const double T_level = level.update(x, ref, 0.002).thrust_N;
  EXPECT_NEAR(T_level, std::min(level.status().thrust_vector_ned_N.norm(), params.max_thrust_N), 1e-12);
  EXPECT_FALSE(level.status().saturation.thrust_reduced_for_attitude);
  x.R_ned_from_body = math::so3_exp(Vec3(std::numbers::pi * 0.99, 0.0, 0.0));
  AdaptiveGeometricController inverted(params);
  const double T_inv = inverted.update(x, ref, 0.002).thrust_N;
  EXPECT_GT(inverted.status().thrust_vector_ned_N.norm(), params.initial_mass_kg * params.gravity_mps2);
  EXPECT_NEAR(T_inv, params.initial_mass_kg * params.gravity_mps2, 1e-12);
  EXPECT_TRUE(inverted.status().saturation.thrust_reduced_for_attitude);
  EXPECT_EQ(inverted.mass_estimate_kg(), params.initial_mass_kg);
}

// Thm 4.5.1 on the real plant: attitude-only tracking of a tumbling reference with a
// wrong initial inertia estimate, ideal actuators, no disturbance.
TEST(AdaptiveGeometric, LyapunovV5DecreasesAlongNoiseFreeClosedLoop) {
  dynamics::VehicleParams vehicle = testing::ideal_actuators(dynamics::presets::thesis_ch5());
  vehicle.inertia_kgm2 = Vec3(0.3, 0.4, 0.5).asDiagonal();
  const Mat3 J = vehicle.inertia_kgm2;
  AdaptiveGeometricParams params = AdaptiveGeometricParams::for_vehicle(
      vehicle.mass_kg, J, 2.0, 4.0, Vec3(0.6, 0.8, 1.0), 8.0, 2.0);
  params.gravity_mps2 = vehicle.gravity_mps2;
  params.initial_inertia_kgm2 = 0.6 * J;  // 40 % low
  params.gamma_inertia = 0.05;
  AdaptiveGeometricController controller(params);

  dynamics::RigidBodyState x0 = testing::hover_state(Vec3(0.0, 0.0, -1000.0),
                                                     math::so3_exp(0.8 * Vec3(1.0, 2.0, -1.0).normalized()));
  x0.angular_velocity_body_radps = Vec3(0.5, -0.3, 0.2);
  dynamics::PlantOptions options;
  options.physics_step_max_s = 1e-3;
  dynamics::Plant plant(vehicle, x0, options);
  const testing::TumbleAttitude reference;
  const PriorityAllocator allocator(plant.mixer(), 0.0, vehicle.rotor.max_speed_radps);
  const dynamics::MassProperties mass = dynamics::MassProperties::from(vehicle.mass_kg, J);

  auto v5 = [&](const dynamics::RigidBodyState& x, const trajectory::ReferencePoint& ref, const Mat3& J_bar) {
    AttitudeLyapunovInputs in;
    const Mat3 R_db = x.R_ned_from_body.transpose() * ref.attitude.R_ned_from_desired;
    in.attitude_error_rad = math::so3_log(R_db);  // (4.11), computed here independently
    in.angular_velocity_error_body_radps =
        R_db * ref.attitude.angular_velocity_desired_radps - x.angular_velocity_body_radps;  // (4.12)
    in.inertia_true_kgm2 = J;
    in.inertia_estimate_kgm2 = J_bar;
    in.Kr = params.Kr_Nm_per_rad;
    in.Kw = params.Kw_Nms_per_rad;
    in.c = params.c_per_s;
    in.gamma_inertia = params.gamma_inertia;
    return in;
  };

  const double dt = 1e-3;
  double v5_prev = 0.0;
  double v5_first = 0.0;
  int checked_numeric = 0;
  double worst_increase = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double t = plant.time_s();
    const dynamics::RigidBodyState x = plant.state();
    const trajectory::ReferencePoint ref = reference.sample(t);
    const Mat3 J_bar = controller.inertia_estimate_kgm2();
    const dynamics::ThrustTorque cmd = controller.update(x, ref, k == 0 ? 0.0 : dt);
    ASSERT_FALSE(controller.status().saturation.inertia_projection_active);

    const AttitudeLyapunovInputs in = v5(x, ref, J_bar);
    const double V = attitude_lyapunov_v5(in);
    const double dV = attitude_lyapunov_v5_rate(in);
    // Closed form is <= 0 under (4.19) (checked by the controller constructor).
    ASSERT_LE(dV, 1e-15) << "t = " << t;
    if (k == 0) {
      v5_first = V;
    } else {
      worst_increase = std::max(worst_increase, V - v5_prev);
    }
    v5_prev = V;

    if (k % 250 == 0) {
      // Numerical dV5/dt along the exact vector field: rigid body (dynamics lib) with the
      // commanded torque, R' = R hat(w), J_bar' = gamma_J G, reference moving with t.
      dynamics::BodyWrench wrench;
      wrench.torque_body_Nm = cmd.torque_body_Nm;
      const dynamics::StateDerivative xd = dynamics::rigid_body_derivative(x, mass, vehicle.gravity_mps2, wrench);
      const Mat3 J_bar_dot = params.gamma_inertia * controller.last_inertia_regressor();
      const double h = 1e-6;
      double V_pm[2];
      for (int side = 0; side < 2; ++side) {
        const double sgn = side == 0 ? 1.0 : -1.0;
        dynamics::RigidBodyState xs = x;
        xs.R_ned_from_body = x.R_ned_from_body * math::so3_exp(sgn * h * x.angular_velocity_body_radps);
        xs.angular_velocity_body_radps += sgn * h * xd.angular_acceleration_body_radps2;
        V_pm[side] = attitude_lyapunov_v5(v5(xs, reference.sample(t + sgn * h), J_bar + sgn * h * J_bar_dot));
      }
      const double dV_numeric = (V_pm[0] - V_pm[1]) / (2.0 * h);
      EXPECT_NEAR(dV_numeric, dV, 1e-6 * (1.0 + std::abs(dV))) << "t = " << t;
      ++checked_numeric;
    }
    plant.step(dt, allocator.allocate(cmd).rotor_speed_radps, {});
  }
  EXPECT_EQ(checked_numeric, 24);
  // Sampled V5 never rises by more than the zero-order-hold discretisation error.
  EXPECT_LE(worst_increase, 1e-6 * v5_first);
  EXPECT_LT(v5_prev, 0.5 * v5_first);
  EXPECT_LT(controller.status().attitude_error_angle_rad, 0.01);
}

// identify_inertia_from_torque on the plant (ideal actuators, tumbling attitude-only
// reference, true J 3x the controller's start value): the torque-based law finds every
// diagonal entry, and started at the true J it stays there through a 0.8 rad start error,
// where the error-driven (4.18) with the scheduled gains' extension moves J_bar away.
struct TumbleRun {
  Mat3 J_bar_end;
  double max_relative_deviation = 0.0;  ///< max over time and axes of |J_bar_ii / J_ii - 1|
};
TumbleRun fly_tumble(const Mat3& J_true, const Mat3& J_bar0, bool identify_from_torque, double seconds) {
  dynamics::VehicleParams vehicle = testing::ideal_actuators(dynamics::presets::thesis_ch5());
  vehicle.inertia_kgm2 = J_true;
  const Mat3 J_nominal = Vec3(0.1, 0.12, 0.15).asDiagonal();
  AdaptiveGeometricParams params = AdaptiveGeometricParams::for_vehicle(
      vehicle.mass_kg, J_nominal, 2.0, 4.0, Vec3(0.5, 0.6, 0.75), 8.0, 2.0);
  params.gravity_mps2 = vehicle.gravity_mps2;
  params.initial_inertia_kgm2 = J_bar0;
  params.scale_attitude_gains_with_inertia_estimate = true;
  params.gamma_inertia = 0.05;
  params.identify_inertia_from_torque = identify_from_torque;
  params.inertia_identification_rate_per_s = 2.0;
  AdaptiveGeometricController controller(params);
  dynamics::RigidBodyState x0 = testing::hover_state(Vec3(0.0, 0.0, -1000.0),
                                                     math::so3_exp(0.8 * Vec3(1.0, 2.0, -1.0).normalized()));
  dynamics::PlantOptions options;
  options.physics_step_max_s = 1e-3;
  dynamics::Plant plant(vehicle, x0, options);
  const testing::TumbleAttitude reference;
  const PriorityAllocator allocator(plant.mixer(), 0.0, vehicle.rotor.max_speed_radps);
  const double dt = 2e-3;
  TumbleRun out;
  for (int k = 0; k * dt < seconds; ++k) {
    const dynamics::ThrustTorque cmd = controller.update(plant.state(), reference.sample(plant.time_s()), k == 0 ? 0.0 : dt);
    const Vec3 ratio = controller.inertia_estimate_kgm2().diagonal().cwiseQuotient(J_true.diagonal());
    out.max_relative_deviation = std::max(out.max_relative_deviation, (ratio.array() - 1.0).abs().maxCoeff());
    plant.step(dt, allocator.allocate(cmd).rotor_speed_radps, {});
  }
  out.J_bar_end = controller.inertia_estimate_kgm2();
  return out;
}

TEST(AdaptiveGeometric, InertiaFromTorqueFindsTheTrueInertia) {
  const Mat3 J_nominal = Vec3(0.1, 0.12, 0.15).asDiagonal();
  const Mat3 J_true = 3.0 * J_nominal;
  const TumbleRun run = fly_tumble(J_true, J_nominal, true, 10.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(run.J_bar_end(i, i), J_true(i, i), 0.03 * J_true(i, i)) << "axis " << i;
  }
  EXPECT_EQ(run.J_bar_end(0, 1), 0.0);  // off-diagonal entries keep J_bar(0)'s
}

TEST(AdaptiveGeometric, InertiaFromTorqueIgnoresTrackingErrorsTheErrorDrivenLawReadsAsInertia) {
  const Mat3 J_true = Vec3(0.1, 0.12, 0.15).asDiagonal();
  const TumbleRun from_torque = fly_tumble(J_true, J_true, true, 5.0);
  const TumbleRun error_driven = fly_tumble(J_true, J_true, false, 5.0);
  EXPECT_LT(from_torque.max_relative_deviation, 0.02);  // 1.2 %: the discrete filters
  EXPECT_GT(error_driven.max_relative_deviation, 10.0 * from_torque.max_relative_deviation);
}

TEST(AdaptiveGeometric, LogMapConvergesTheShortWayFrom179Degrees) {
  const dynamics::VehicleParams vehicle = testing::ideal_actuators(dynamics::presets::parrot_mini());
  const Vec3 axis = Vec3(1.0, 0.5, 0.2).normalized();
  const double angle0 = 179.0 * kPi / 180.0;
  for (const bool adaptive : {false, true}) {
    const AdaptiveGeometricParams base = AdaptiveGeometricParams::thesis_parrot_mini();
    AdaptiveGeometricController controller(adaptive ? base : base.without_adaptation());
    dynamics::Plant plant(vehicle, testing::hover_state(Vec3(0, 0, -1000.0), math::so3_exp(angle0 * axis)));
    const testing::ConstantAttitude reference(Mat3::Identity());
    double prev_angle = angle0;
    double max_rise = 0.0;
    double min_axis_alignment = 1.0;
    double max_angle = 0.0;
    testing::run_closed_loop(controller, plant, reference, 0.002, 1500, [&](const testing::StepRecord& rec) {
      const ControllerStatus& s = controller.status();
      const double angle = s.attitude_error_angle_rad;
      max_angle = std::max(max_angle, angle);
      if (angle > 2.0 * kPi / 180.0) {
        max_rise = std::max(max_rise, angle - prev_angle);
        // r~ = log(R^T R_d) points along -axis for the short way.
        min_axis_alignment = std::min(min_axis_alignment, -s.attitude_error_rad.normalized().dot(axis));
      }
      prev_angle = angle;
      (void)rec;
    });
    SCOPED_TRACE(adaptive ? "adaptive" : "log-map");
    EXPECT_LE(max_angle, angle0 + 1e-9);          // never rotated the long way past 180 deg
    EXPECT_LE(max_rise, 1e-6);                    // monotone while the error is large
    // The axis may wander (J_l(r~)^-T turns K_r r~ when K_r r~ is not parallel to r~,
    // strongly so near pi) but never flips: unwinding would pass through 180 deg and
    // reverse it.
    EXPECT_GT(min_axis_alignment, 0.5);
    EXPECT_LT(controller.status().attitude_error_angle_rad, 0.5 * kPi / 180.0);
  }
}

TEST(AdaptiveGeometric, ConvergesToASetpointOnThePlantWithMotorLag) {
  const dynamics::VehicleParams vehicle = dynamics::presets::parrot_mini();
  AdaptiveGeometricController controller(AdaptiveGeometricParams::thesis_parrot_mini());
  dynamics::Plant plant(vehicle, testing::hover_state(Vec3(0.0, 0.0, -5.0)));
  const Vec3 target(1.0, -1.0, -6.0);
  const trajectory::HoverTrajectory reference(target, 0.5);
  testing::run_closed_loop(controller, plant, reference, 0.002, 6000);
  EXPECT_LT((plant.state().position_ned_m - target).norm(), 0.01);
  EXPECT_LT(plant.state().velocity_ned_mps.norm(), 0.01);
  EXPECT_NEAR(math::euler_zyx_from_rotation(plant.state().R_ned_from_body).z(), 0.5, 1e-3);
}

TEST(AdaptiveGeometric, MassAdaptationRemovesTheAltitudeOffsetTheLogMapBaselineKeeps) {
  const dynamics::VehicleParams vehicle = dynamics::presets::parrot_mini();
  dynamics::PlantOptions options;
  dynamics::MassPropertiesChange heavier;
  heavier.time_s = 2.0;
  heavier.mass_kg = 0.093;  // thesis 4.6.3
  options.mass_schedule = {heavier};
  const Vec3 target(0.0, 0.0, -5.0);
  const trajectory::HoverTrajectory reference(target);
  const AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();

  AdaptiveGeometricController adaptive(params);
  dynamics::Plant plant_a(vehicle, testing::hover_state(target), options);
  bool mass_projection_hit = false;
  testing::run_closed_loop(adaptive, plant_a, reference, 0.002, 15000, [&](const testing::StepRecord&) {
    mass_projection_hit |= adaptive.status().saturation.mass_projection_active;
  });
  AdaptiveGeometricController baseline(params.without_adaptation());
  dynamics::Plant plant_b(vehicle, testing::hover_state(target), options);
  testing::run_closed_loop(baseline, plant_b, reference, 0.002, 15000);

  EXPECT_LT((plant_a.state().position_ned_m - target).norm(), 0.01);
  EXPECT_NEAR(adaptive.mass_estimate_kg(), 0.093, 0.003);
  EXPECT_FALSE(mass_projection_hit);
  // Baseline: steady sag g (m/m0 - 1) / (1 + K_v K_p) = 9.8 * 0.476 / 10 = 0.467 m.
  EXPECT_NEAR(plant_b.state().position_ned_m.z() - target.z(), 9.8 * (0.093 / 0.063 - 1.0) / 10.0, 0.01);
  EXPECT_DOUBLE_EQ(baseline.mass_estimate_kg(), 0.063);
  EXPECT_LT((baseline.inertia_estimate_kgm2() - params.initial_inertia_kgm2).norm(), 1e-18);
}

TEST(AdaptiveGeometric, ProjectionKeepsEstimatesInsideTheirSets) {
  AdaptiveGeometricParams params = AdaptiveGeometricParams::thesis_parrot_mini();
  params.gamma_mass *= 1e3;     // absurdly fast adaptation driven by garbage states
  params.gamma_inertia *= 1e3;
  AdaptiveGeometricController controller(params);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  const double m_lo = params.mass_projection_center_kg - params.mass_projection.radius - params.mass_projection.epsilon;
  const double m_hi = params.mass_projection_center_kg + params.mass_projection.radius + params.mass_projection.epsilon;
  bool mass_hit = false;
  bool inertia_hit = false;
  for (int k = 0; k < 20000; ++k) {
    dynamics::RigidBodyState x;
    x.position_ned_m = 3.0 * rv();
    x.velocity_ned_mps = 5.0 * rv() + Vec3(0.0, 0.0, 3.0);  // biased: keeps pushing m_bar up
    x.R_ned_from_body = math::so3_exp(3.0 * rv());
    x.angular_velocity_body_radps = 10.0 * rv();
    trajectory::ReferencePoint ref = hover_reference(Vec3::Zero());
    if (k % 2 == 1) {
      ref.mode = trajectory::ReferenceMode::kAttitude;
      ref.attitude.angular_velocity_desired_radps = 10.0 * rv();
      ref.attitude.angular_acceleration_desired_radps2 = 50.0 * rv();
    }
    controller.update(x, ref, 0.002);
    mass_hit |= controller.status().saturation.mass_projection_active;
    inertia_hit |= controller.status().saturation.inertia_projection_active;
    const double m_bar = controller.mass_estimate_kg();
    ASSERT_GE(m_bar, m_lo - 1e-15);
    ASSERT_LE(m_bar, m_hi + 1e-15);
    for (int i = 0; i < 3; ++i) {
      const auto& b = params.inertia_projection[static_cast<std::size_t>(i)];
      ASSERT_LE((controller.inertia_estimate_kgm2().col(i) - params.inertia_projection_center_kgm2.col(i)).norm(),
                b.radius + b.epsilon + 1e-15);
    }
  }
  EXPECT_TRUE(mass_hit);
  EXPECT_TRUE(inertia_hit);
}

TEST(AdaptiveGeometric, AttitudeOnlyModeUsesHoverOrGivenThrust) {
  AdaptiveGeometricController controller(AdaptiveGeometricParams::thesis_parrot_mini());
  const dynamics::RigidBodyState x = testing::hover_state(Vec3(0, 0, -3));
  trajectory::ReferencePoint ref;
  ref.mode = trajectory::ReferenceMode::kAttitude;
  ref.attitude.R_ned_from_desired = math::so3_exp(Vec3(0.0, 0.3, 0.0));
  EXPECT_NEAR(controller.update(x, ref, 0.002).thrust_N, 0.063 * 9.8, 1e-15);
  ref.attitude.thrust_N = 0.2;
  const dynamics::ThrustTorque u = controller.update(x, ref, 0.002);
  EXPECT_DOUBLE_EQ(u.thrust_N, 0.2);
  // Torque about +y to pitch up towards R_d (log map: K_r r~ with r~ = [0, 0.3, 0]).
  EXPECT_GT(u.torque_body_Nm.y(), 0.0);
  EXPECT_NEAR(controller.status().attitude_error_rad.y(), 0.3, 1e-12);
  EXPECT_EQ(controller.status().mode, trajectory::ReferenceMode::kAttitude);
  EXPECT_DOUBLE_EQ(controller.mass_estimate_kg(), 0.063);  // mass law off in this mode
}

TEST(AdaptiveGeometric, ValidateNamesTheField) {
  AdaptiveGeometricParams p = AdaptiveGeometricParams::thesis_parrot_mini();
  p.Kv_per_s(0, 0) = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Kv_per_s"), std::string::npos);
  }
  AdaptiveGeometricParams q = AdaptiveGeometricParams::thesis_parrot_mini();
  q.mass_projection_center_kg = 0.01;  // set would include m_bar <= 0
  EXPECT_THROW(q.validate(), std::invalid_argument);
  AdaptiveGeometricController c(AdaptiveGeometricParams::thesis_parrot_mini());
  EXPECT_THROW(c.update(dynamics::RigidBodyState{}, trajectory::ReferencePoint{}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace tf::control
