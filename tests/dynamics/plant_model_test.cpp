// The plant vector field: rigid body (2.1), drag, ground effect, lumped disturbances,
// each checked against a hand-written formula.
#include "tf/dynamics/plant_model.hpp"

#include <gtest/gtest.h>

#include "test_vehicles.hpp"
#include "tf/math/so3.hpp"

namespace tf::dynamics {
namespace {

RigidBodyState tilted_moving_state() {
  RigidBodyState x;
  x.position_ned_m = Eigen::Vector3d(1.0, -2.0, -10.0);
  x.velocity_ned_mps = Eigen::Vector3d(3.0, -1.0, 0.5);
  x.R_ned_from_body = tf::math::rotation_from_euler_zyx(Eigen::Vector3d(0.2, -0.3, 1.1));
  x.angular_velocity_body_radps = Eigen::Vector3d(0.4, -0.7, 0.9);
  return x;
}

TEST(PlantModel, RigidBodyEquationsMatchEulerEquations) {
  const VehicleParams v = test::bare_vehicle();
  const MassProperties mass = MassProperties::from(v.mass_kg, v.inertia_kgm2);
  const RigidBodyState x = tilted_moving_state();
  BodyWrench wrench;
  wrench.force_ned_N = Eigen::Vector3d(0.3, -0.2, -12.0);
  wrench.torque_body_Nm = Eigen::Vector3d(0.01, 0.02, -0.03);
  const StateDerivative d = rigid_body_derivative(x, mass, v.gravity_mps2, wrench);

  EXPECT_EQ(d.position_rate_ned_mps, x.velocity_ned_mps);
  EXPECT_EQ(d.attitude_rate_body_radps, x.angular_velocity_body_radps);
  const Eigen::Vector3d expected_acc = Eigen::Vector3d(0, 0, v.gravity_mps2) + wrench.force_ned_N / v.mass_kg;
  EXPECT_LT((d.acceleration_ned_mps2 - expected_acc).norm(), 1e-14);
  // Euler's equations for a diagonal J.
  const double Jx = v.inertia_kgm2(0, 0), Jy = v.inertia_kgm2(1, 1), Jz = v.inertia_kgm2(2, 2);
  const Eigen::Vector3d& w = x.angular_velocity_body_radps;
  const Eigen::Vector3d& tau = wrench.torque_body_Nm;
  const Eigen::Vector3d expected_alpha(((Jy - Jz) * w.y() * w.z() + tau.x()) / Jx,
                                       ((Jz - Jx) * w.z() * w.x() + tau.y()) / Jy,
                                       ((Jx - Jy) * w.x() * w.y() + tau.z()) / Jz);
  EXPECT_LT((d.angular_acceleration_body_radps2 - expected_alpha).norm(), 1e-12);
}

TEST(PlantModel, ThrustActsAlongBodyMinusZAndGroundEffectScalesItOnly) {
  const VehicleParams v = test::bare_vehicle();
  const Mixer mixer(v);
  const MassProperties mass = MassProperties::from(v.mass_kg, v.inertia_kgm2);
  const RigidBodyState x = tilted_moving_state();
  const RotorSpeeds speeds{600.0, 610.0, 620.0, 590.0};
  DisturbanceInput d;
  d.thrust_ratio = 1.3;
  const StateDerivative sd = plant_derivative(v, mixer, mass, x, speeds, d);
  const ThrustTorque tt = mixer.thrust_torque(speeds);
  const Eigen::Vector3d expected_acc =
      Eigen::Vector3d(0, 0, v.gravity_mps2) +
      x.R_ned_from_body * Eigen::Vector3d(0, 0, -1.3 * tt.thrust_N) / v.mass_kg;
  EXPECT_LT((sd.acceleration_ned_mps2 - expected_acc).norm(), 1e-12);
  // Torques are unaffected by the thrust ratio.
  d.thrust_ratio = 1.0;
  const StateDerivative sd1 = plant_derivative(v, mixer, mass, x, speeds, d);
  EXPECT_LT((sd.angular_acceleration_body_radps2 - sd1.angular_acceleration_body_radps2).norm(), 1e-15);
}

TEST(PlantModel, LumpedDisturbancesAddToForceAndTorque) {
  const VehicleParams v = test::bare_vehicle();
  const Mixer mixer(v);
  const MassProperties mass = MassProperties::from(v.mass_kg, v.inertia_kgm2);
  const RigidBodyState x = tilted_moving_state();
  const RotorSpeeds speeds{600.0, 600.0, 600.0, 600.0};
  DisturbanceInput none;
  DisturbanceInput d;
  d.force_ned_N = Eigen::Vector3d(5.0, 3.0, 0.0);
  d.torque_body_Nm = Eigen::Vector3d(2.0, -2.0, 0.0);
  const StateDerivative a = plant_derivative(v, mixer, mass, x, speeds, none);
  const StateDerivative b = plant_derivative(v, mixer, mass, x, speeds, d);
  EXPECT_LT((b.acceleration_ned_mps2 - a.acceleration_ned_mps2 - d.force_ned_N / v.mass_kg).norm(), 1e-13);
  EXPECT_LT((b.angular_acceleration_body_radps2 - a.angular_acceleration_body_radps2 -
             mass.inertia_inverse_per_kgm2 * d.torque_body_Nm)
                .norm(),
            1e-12);
}

TEST(PlantModel, DragActsOnAirRelativeVelocity) {
  const VehicleParams with_drag = presets::airsim_quad();
  VehicleParams no_drag = with_drag;
  no_drag.drag = DragParams{};
  const Mixer mixer(with_drag);
  const MassProperties mass = MassProperties::from(with_drag.mass_kg, with_drag.inertia_kgm2);
  const RigidBodyState x = tilted_moving_state();
  const RotorSpeeds speeds{600.0, 610.0, 620.0, 590.0};

  // Moving with the air: no drag at all (angular damping still acts on w).
  DisturbanceInput with_wind;
  with_wind.wind_velocity_ned_mps = x.velocity_ned_mps;
  const StateDerivative a = plant_derivative(with_drag, mixer, mass, x, speeds, with_wind);
  const StateDerivative b = plant_derivative(no_drag, mixer, mass, x, speeds, with_wind);
  EXPECT_LT((a.acceleration_ned_mps2 - b.acceleration_ned_mps2).norm(), 1e-14);

  // Still air: hand-computed drag in the body frame.
  const StateDerivative c = plant_derivative(with_drag, mixer, mass, x, speeds, DisturbanceInput{});
  const StateDerivative e = plant_derivative(no_drag, mixer, mass, x, speeds, DisturbanceInput{});
  const Eigen::Vector3d v_body = x.R_ned_from_body.transpose() * x.velocity_ned_mps;
  const double k_r =
      with_drag.drag.rotor_drag_coefficient_N_per_mps_per_radps * (600.0 + 610.0 + 620.0 + 590.0);
  const Eigen::Vector3d& k_b = with_drag.drag.body_drag_coefficients_N_per_mps2;
  Eigen::Vector3d drag_body;
  for (int i = 0; i < 3; ++i) drag_body(i) = -k_b(i) * v_body.norm() * v_body(i);
  drag_body.x() -= k_r * v_body.x();
  drag_body.y() -= k_r * v_body.y();
  const Eigen::Vector3d expected = x.R_ned_from_body * drag_body / with_drag.mass_kg;
  EXPECT_LT((c.acceleration_ned_mps2 - e.acceleration_ned_mps2 - expected).norm(), 1e-13);
  // Drag removes kinetic energy relative to the air.
  EXPECT_LT((c.acceleration_ned_mps2 - e.acceleration_ned_mps2).dot(x.velocity_ned_mps), 0.0);
  // Angular damping: -k w.
  const Eigen::Vector3d damping =
      -with_drag.drag.angular_drag_coefficient_Nm_per_radps * x.angular_velocity_body_radps;
  EXPECT_LT((c.angular_acceleration_body_radps2 - e.angular_acceleration_body_radps2 -
             mass.inertia_inverse_per_kgm2 * damping)
                .norm(),
            1e-12);
}

TEST(PlantModel, SpecificForceOfLevelVehicleAtRestIsMinusG) {
  RigidBodyState x;
  const Eigen::Vector3d f = specific_force_body_mps2(x, Eigen::Vector3d::Zero(), 9.81);
  EXPECT_LT((f - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-15);
}

}  // namespace
}  // namespace tf::dynamics
