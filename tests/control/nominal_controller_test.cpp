#include <gtest/gtest.h>

#include <cmath>

#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/hover.hpp"
#include "tf/trajectory/sinusoidal.hpp"
#include "closed_loop.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

TEST(NominalGeometric, HoverEquilibriumOutputs) {
  NominalGeometricController controller(NominalGeometricParams::thesis_ch5());
  trajectory::ReferencePoint ref;
  ref.position_ned_m = Vec3(0.0, 0.0, -5.0);
  ref.yaw_rad = -1.2;
  const dynamics::RigidBodyState x =
      testing::hover_state(ref.position_ned_m, Eigen::AngleAxisd(-1.2, Vec3::UnitZ()).toRotationMatrix());
  const dynamics::ThrustTorque u = controller.update(x, ref, 0.02);
  EXPECT_NEAR(u.thrust_N, 2.95 * 9.81, 1e-12);
  EXPECT_LT(u.torque_body_Nm.norm(), 1e-13);
  EXPECT_LT(controller.status().attitude_error_angle_rad, 1e-15);
}

TEST(NominalGeometric, LawsMatchEquations56To511) {
  const NominalGeometricParams params = NominalGeometricParams::thesis_ch5();
  EXPECT_NEAR(params.Kp_N_per_m(0, 0), 10.7, 1e-12);
  NominalGeometricController controller(params);
  dynamics::RigidBodyState x = testing::hover_state(Vec3(0.2, -0.1, -5.1), math::so3_exp(Vec3(0.05, -0.02, 0.1)));
  x.velocity_ned_mps = Vec3(0.3, 0.0, -0.1);
  x.angular_velocity_body_radps = Vec3(0.1, 0.2, -0.05);
  trajectory::ReferencePoint ref;
  ref.position_ned_m = Vec3(0.0, 0.0, -5.0);
  ref.velocity_ned_mps = Vec3(0.0, 1.0, 0.0);
  ref.acceleration_ned_mps2 = Vec3(-0.25, 0.0, 0.0);
  DisturbanceCompensation comp;
  comp.force_ned_N = Vec3(5.0, 3.0, 0.0);
  comp.torque_body_Nm = Vec3(0.5, -0.5, 0.0);
  controller.set_compensation(comp);
  const dynamics::ThrustTorque u = controller.update(x, ref, 0.02);

  const double m = 2.95;
  const Vec3 f_bar = -params.Kp_N_per_m * (x.position_ned_m - ref.position_ned_m) -
                     params.Kv_N_per_mps * (x.velocity_ned_mps - ref.velocity_ned_mps) -
                     m * 9.81 * Vec3::UnitZ() + m * ref.acceleration_ned_mps2;  // (5.6)
  const Vec3 f_u = f_bar - comp.force_ned_N;                                    // (5.10)
  const ControllerStatus& s = controller.status();
  EXPECT_LT((s.thrust_vector_ned_N - f_u).norm(), 1e-12);
  // (5.9): k_b from the COMPENSATED force, i_b from j_c x k_b.
  const Vec3 k_b = -f_u.normalized();
  const Vec3 i_b = Vec3(0.0, 1.0, 0.0).cross(k_b).normalized();
  EXPECT_LT((s.R_ned_from_desired.col(2) - k_b).norm(), 1e-14);
  EXPECT_LT((s.R_ned_from_desired.col(0) - i_b).norm(), 1e-14);
  EXPECT_NEAR(u.thrust_N, -f_u.dot(x.R_ned_from_body.col(2)), 1e-12);
  // (5.7), (5.8c,d), (5.11).
  const Mat3& R_ref = s.R_ned_from_desired;
  const Mat3& R = x.R_ned_from_body;
  const Vec3 r = 0.5 * math::vee(R_ref.transpose() * R - R.transpose() * R_ref);
  const Vec3 w_err = x.angular_velocity_body_radps - R.transpose() * R_ref * s.angular_velocity_desired_radps;
  const Vec3 tau = -params.Kr_Nm_per_rad * r - params.Kw_Nms_per_rad * w_err - comp.torque_body_Nm;
  EXPECT_LT((u.torque_body_Nm - tau).norm(), 1e-12);
}

TEST(NominalGeometric, TracksTheCh5FigureEightOnThePlant) {
  const dynamics::VehicleParams vehicle = dynamics::presets::thesis_ch5();
  NominalGeometricController controller(NominalGeometricParams::thesis_ch5());
  // Start on the reference (the thesis starts at [0, 0, -5] with p_d(0) = [1, 0, -5];
  // here the transient is excluded to check steady tracking).
  const trajectory::SinusoidalTrajectory fig8 = trajectory::make_thesis_ch5_figure_eight();
  dynamics::RigidBodyState x0 = testing::hover_state(fig8.sample(0.0).position_ned_m);
  x0.velocity_ned_mps = fig8.sample(0.0).velocity_ned_mps;
  dynamics::Plant plant(vehicle, x0);
  double max_err = 0.0;
  testing::run_closed_loop(controller, plant, fig8, 0.02, 1000, [&](const testing::StepRecord& rec) {
    max_err = std::max(max_err, (rec.state.position_ned_m - rec.reference.position_ned_m).norm());
  });
  EXPECT_LT(max_err, 0.05);
}

TEST(NominalGeometric, ConstantForceLeavesOffsetForceOverKpAndCompensationRemovesIt) {
  const dynamics::VehicleParams vehicle = dynamics::presets::thesis_ch5();
  const Vec3 target(0.0, 0.0, -5.0);
  const trajectory::HoverTrajectory hover(target);
  dynamics::DisturbanceInput wind;
  wind.force_ned_N = Vec3(5.0, 3.0, 0.0);  // thesis 5.6.3 scenario A force
  {
    NominalGeometricController controller(NominalGeometricParams::thesis_ch5());
    dynamics::Plant plant(vehicle, testing::hover_state(target));
    testing::run_closed_loop(controller, plant, hover, 0.02, 1500, {}, wind);
    // Static balance of (5.6): K_p p~ = f_a  =>  p~ = f_a / K_p = [5, 3, 0] N / 10.7 N/m.
    const Vec3 offset_m = wind.force_ned_N / NominalGeometricParams::thesis_ch5().Kp_N_per_m(0, 0);
    EXPECT_LT((plant.state().position_ned_m - target - offset_m).norm(), 2e-3);
  }
  {
    NominalGeometricController controller(NominalGeometricParams::thesis_ch5());
    DisturbanceCompensation comp;
    comp.force_ned_N = wind.force_ned_N;  // a perfect learner
    controller.set_compensation(comp);
    dynamics::Plant plant(vehicle, testing::hover_state(target));
    testing::run_closed_loop(controller, plant, hover, 0.02, 1500, {}, wind);
    EXPECT_LT((plant.state().position_ned_m - target).norm(), 1e-3);
  }
}

TEST(NominalGeometric, ValidateNamesTheField) {
  NominalGeometricParams p = NominalGeometricParams::thesis_ch5();
  p.mass_kg = 0.0;
  try {
    NominalGeometricController c(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_kg"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::control
