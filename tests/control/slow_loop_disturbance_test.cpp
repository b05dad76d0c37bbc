// Regression for thesis 5.6.3 (scenario A): the Ch. 5 vehicle with its real rotor box
// (0..2500 rad/s, ~6 N m roll/pitch authority at hover thrust), a 50 Hz controller on
// 1 kHz physics, a 1 m initial error in x, f_a = [5, 3, 0] N and
// tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m. With for_vehicle's former defaults
// (attitude w_n 20 rad/s, K_p = K_v = 3, gamma_m = 0.15 m, J_bar balls centred at 0)
// both the adaptive and the log-map law flipped the vehicle and ended hundreds of
// metres away; with the bandwidths from recommended_*() they track like the nominal
// controller (the bounds below are the nominal law's error on the same run, with margin).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/allocation.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/trajectory/sinusoidal.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kControlPeriodS = 0.02;
constexpr double kPhysicsStepS = 0.001;
constexpr double kDurationS = 20.0;

struct TrackingResult {
  Vec3 mae_m = Vec3::Zero();
  double max_error_m = 0.0;
  Eigen::Matrix3d final_inertia_estimate_kgm2 = Mat3::Zero();
};

TrackingResult fly_scenario_a(const AdaptiveGeometricParams& params) {
  const dynamics::VehicleParams vehicle = dynamics::presets::thesis_ch5();
  AdaptiveGeometricController controller(params);
  dynamics::RigidBodyState x0;
  x0.position_ned_m = Vec3(0.0, 0.0, -5.0);
  dynamics::PlantOptions options;
  options.physics_step_max_s = kPhysicsStepS;
  dynamics::Plant plant(vehicle, x0, options);
  const PriorityAllocator allocator(plant.mixer(), vehicle.rotor.min_speed_radps, vehicle.rotor.max_speed_radps);
  const trajectory::SinusoidalTrajectory reference = trajectory::make_thesis_ch5_figure_eight(kDurationS);

  TrackingResult out;
  const int steps = static_cast<int>(std::lround(kDurationS / kControlPeriodS));
  const int substeps = static_cast<int>(std::lround(kControlPeriodS / kPhysicsStepS));
  for (int k = 0; k < steps; ++k) {
    const double t = plant.time_s();
    const trajectory::ReferencePoint ref = reference.sample(t);
    const Vec3 error = plant.state().position_ned_m - ref.position_ned_m;
    out.mae_m += error.cwiseAbs() / steps;
    out.max_error_m = std::max(out.max_error_m, error.norm());
    const dynamics::ThrustTorque command = controller.update(plant.state(), ref, k == 0 ? 0.0 : kControlPeriodS);
    const AllocationResult allocation = allocator.allocate(command);
    for (int i = 0; i < substeps; ++i) {
      // The torque disturbance is sampled at the physics rate, as in the simulator.
      const double s = std::sin(2.0 * std::numbers::pi * plant.time_s());
      dynamics::DisturbanceInput d;
      d.force_ned_N = Vec3(5.0, 3.0, 0.0);
      d.torque_body_Nm = Vec3(2.0 * s, -2.0 * s, 0.0);
      plant.step(kPhysicsStepS, allocation.rotor_speed_radps, d);
    }
  }
  out.final_inertia_estimate_kgm2 = controller.inertia_estimate_kgm2();
  return out;
}

AdaptiveGeometricParams scenario_a_params() {
  const dynamics::VehicleParams v = dynamics::presets::thesis_ch5();
  const double w_att = AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(kControlPeriodS);
  const double k_pos = AdaptiveGeometricParams::recommended_position_gain_per_s(w_att);
  AdaptiveGeometricParams p = AdaptiveGeometricParams::for_vehicle(
      v.mass_kg, v.inertia_kgm2, 0.5 * v.mass_kg, 2.0 * v.mass_kg, 2.0 * v.inertia_kgm2.diagonal(), w_att, k_pos);
  p.gravity_mps2 = v.gravity_mps2;
  p.max_thrust_N = 4.0 * v.rotor.thrust_coefficient_N_per_radps2 * v.rotor.max_speed_radps * v.rotor.max_speed_radps;
  return p;
}

TEST(SlowLoopDisturbance, RecommendedBandwidthsFollowTheControlPeriod) {
  EXPECT_DOUBLE_EQ(AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(0.02), 10.0);
  EXPECT_DOUBLE_EQ(AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(0.002), 20.0);
  EXPECT_DOUBLE_EQ(AdaptiveGeometricParams::recommended_position_gain_per_s(10.0), 1.5);
  EXPECT_DOUBLE_EQ(AdaptiveGeometricParams::recommended_position_gain_per_s(40.0), 3.0);
  EXPECT_THROW(AdaptiveGeometricParams::recommended_attitude_bandwidth_radps(0.0), std::invalid_argument);
  EXPECT_THROW(AdaptiveGeometricParams::recommended_position_gain_per_s(-1.0), std::invalid_argument);
}

TEST(SlowLoopDisturbance, InertiaProjectionSetExcludesNonPositiveDiagonal) {
  const Mat3 J = Vec3(0.3, 0.4, 0.5).asDiagonal();
  const AdaptiveGeometricParams p =
      AdaptiveGeometricParams::for_vehicle(2.0, J, 1.0, 4.0, Vec3(0.6, 0.8, 1.0), 8.0, 2.0);
  for (int i = 0; i < 3; ++i) {
    const auto& ball = p.inertia_projection[static_cast<std::size_t>(i)];
    // The outer sphere (h = 1) stays above J_ii / 4 and reaches the stated maximum.
    EXPECT_GE(p.inertia_projection_center_kgm2(i, i) - ball.radius - ball.epsilon, 0.25 * J(i, i) - 1e-15) << i;
    EXPECT_NEAR(p.inertia_projection_center_kgm2(i, i) + ball.radius, Vec3(0.6, 0.8, 1.0)(i), 1e-15) << i;
  }
  // gamma_m = 0.2 m (k^2 + 1) / g^2 with k = 2.
  EXPECT_NEAR(p.gamma_mass, 0.2 * 2.0 * 5.0 / (9.81 * 9.81), 1e-15);

  AdaptiveGeometricParams thesis_form = p;  // centre 0, radius j0: admits J_bar_ii <= 0
  thesis_form.inertia_projection_center_kgm2.setZero();
  for (auto& ball : thesis_form.inertia_projection) ball = BallProjectionParams{1.2, 0.2};
  EXPECT_THROW(thesis_form.validate(), std::invalid_argument);
  EXPECT_THROW(AdaptiveGeometricParams::for_vehicle(2.0, J, 1.0, 4.0, Vec3(0.2, 0.8, 1.0)), std::invalid_argument);
}

TEST(SlowLoopDisturbance, AdaptiveTracksScenarioALikeNominal) {
  const TrackingResult r = fly_scenario_a(scenario_a_params());
  // The bounds: the nominal thesis_ch5 law's error on the same run, with margin; z is
  // looser because (4.2) offsets it under the unmodelled horizontal force.
  EXPECT_LT(r.mae_m.x(), 0.6);
  EXPECT_LT(r.mae_m.y(), 0.4);
  EXPECT_LT(r.mae_m.z(), 0.25);
  EXPECT_LT(r.max_error_m, 1.5);
  for (int i = 0; i < 3; ++i) EXPECT_GT(r.final_inertia_estimate_kgm2(i, i), 0.0) << i;
}

TEST(SlowLoopDisturbance, LogMapTracksScenarioALikeNominal) {
  const TrackingResult r = fly_scenario_a(scenario_a_params().without_adaptation());
  EXPECT_LT(r.mae_m.x(), 0.6);
  EXPECT_LT(r.mae_m.y(), 0.4);
  EXPECT_LT(r.mae_m.z(), 0.08);
  EXPECT_LT(r.max_error_m, 1.5);
}

// The former defaults fail on the same run: documents why the recommended bandwidths
// (not for_vehicle's 500 Hz defaults) must be used at 50 Hz.
TEST(SlowLoopDisturbance, FiveHundredHertzDefaultsDivergeAtFiftyHertz) {
  const dynamics::VehicleParams v = dynamics::presets::thesis_ch5();
  AdaptiveGeometricParams p = scenario_a_params();
  const AdaptiveGeometricParams fast = AdaptiveGeometricParams::for_vehicle(
      v.mass_kg, v.inertia_kgm2, 0.5 * v.mass_kg, 2.0 * v.mass_kg, 2.0 * v.inertia_kgm2.diagonal());
  p.Kr_Nm_per_rad = fast.Kr_Nm_per_rad;
  p.Kw_Nms_per_rad = fast.Kw_Nms_per_rad;
  p.Kp_per_s = fast.Kp_per_s;
  p.Kv_per_s = fast.Kv_per_s;
  p.c_per_s = fast.c_per_s;
  EXPECT_GT(fly_scenario_a(p.without_adaptation()).max_error_m, 10.0);
}

}  // namespace
}  // namespace tf::control
