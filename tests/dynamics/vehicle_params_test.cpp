// VehicleParams::validate(), the presets and the rotor-coefficient conversions.
#include "tf/dynamics/vehicle_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/presets.hpp"

namespace tf::dynamics {
namespace {

std::string validation_message(const VehicleParams& v) {
  try {
    v.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleParams, PresetsAreValidAndHoverInsideSpeedLimits) {
  for (const VehicleParams& v : {presets::airsim_quad(), presets::parrot_mini(), presets::thesis_ch5()}) {
    EXPECT_NO_THROW(v.validate());
    const double hover = hover_rotor_speeds(v, v.mass_kg)[0];
    EXPECT_GT(hover, v.rotor.min_speed_radps);
    EXPECT_LT(hover, v.rotor.max_speed_radps);
  }
  // Thesis 4.6.3 raises the Parrot mass to 0.093 kg: still hoverable.
  const VehicleParams parrot = presets::parrot_mini();
  EXPECT_LT(hover_rotor_speeds(parrot, 0.093)[0], parrot.rotor.max_speed_radps);
}

TEST(VehicleParams, DocumentedHoverFractions) {
  // airsim-quad: hover thrust is about half the maximum thrust; thesis-ch5: 8 % (its
  // rotors are sized for authority, since Ch. 5 applies f_u and tau_u unlimited; README).
  const auto fraction = [](const VehicleParams& v) {
    return std::pow(hover_rotor_speeds(v, v.mass_kg)[0] / v.rotor.max_speed_radps, 2);
  };
  EXPECT_NEAR(fraction(presets::airsim_quad()), 0.5, 0.01);
  EXPECT_NEAR(fraction(presets::thesis_ch5()), 0.08, 0.01);
}

TEST(VehicleParams, EachInvalidFieldIsNamed) {
  struct Case {
    std::string field;
    std::function<void(VehicleParams&)> break_it;
  };
  const std::vector<Case> cases = {
      {"mass_kg", [](VehicleParams& v) { v.mass_kg = 0.0; }},
      {"mass_kg", [](VehicleParams& v) { v.mass_kg = std::nan(""); }},
      {"inertia_kgm2", [](VehicleParams& v) { v.inertia_kgm2(0, 1) = 1e-3; }},  // asymmetric
      {"inertia_kgm2", [](VehicleParams& v) { v.inertia_kgm2(2, 2) = -1.0; }},
      {"inertia_kgm2", [](VehicleParams& v) { v.inertia_kgm2(2, 2) = 1.0; }},  // triangle inequality
      {"moment_arm_m", [](VehicleParams& v) { v.moment_arm_m = -0.1; }},
      {"gravity_mps2", [](VehicleParams& v) { v.gravity_mps2 = -9.81; }},
      {"rotor.thrust_coefficient_N_per_radps2",
       [](VehicleParams& v) { v.rotor.thrust_coefficient_N_per_radps2 = 0.0; }},
      {"rotor.torque_coefficient_Nm_per_radps2",
       [](VehicleParams& v) { v.rotor.torque_coefficient_Nm_per_radps2 = -1.0; }},
      {"rotor.prop_radius_m", [](VehicleParams& v) { v.rotor.prop_radius_m = 0.0; }},
      {"rotor.min_speed_radps", [](VehicleParams& v) { v.rotor.min_speed_radps = -1.0; }},
      {"rotor.max_speed_radps", [](VehicleParams& v) { v.rotor.max_speed_radps = v.rotor.min_speed_radps; }},
      {"rotor.time_constant_up_s", [](VehicleParams& v) { v.rotor.time_constant_up_s = -0.01; }},
      {"rotor.time_constant_down_s", [](VehicleParams& v) { v.rotor.time_constant_down_s = INFINITY; }},
      {"drag.rotor_drag_coefficient_N_per_mps_per_radps",
       [](VehicleParams& v) { v.drag.rotor_drag_coefficient_N_per_mps_per_radps = -1e-4; }},
      {"drag.body_drag_coefficients_N_per_mps2[2]",
       [](VehicleParams& v) { v.drag.body_drag_coefficients_N_per_mps2.z() = -1.0; }},
      {"drag.angular_drag_coefficient_Nm_per_radps",
       [](VehicleParams& v) { v.drag.angular_drag_coefficient_Nm_per_radps = -1.0; }},
  };
  for (const Case& c : cases) {
    VehicleParams v = presets::airsim_quad();
    c.break_it(v);
    const std::string message = validation_message(v);
    EXPECT_EQ(message.rfind(c.field, 0), 0u) << "field " << c.field << ", message '" << message << "'";
  }
}

TEST(RotorCoefficients, PropellerConventionReproducesAirSimLimits) {
  // AirSim RotorParams: C_T 0.109919, C_P 0.040164, rho 1.225, D 0.2286, max 6396.667 rpm
  // give max_thrust 4.179446268 N and max_torque 0.055562 N m (AirSim's own numbers).
  const RotorCoefficients c = rotor_coefficients_from_propeller_convention(0.109919, 0.040164, 1.225, 0.2286);
  const double max_speed_radps = 6396.667 * 2.0 * std::numbers::pi / 60.0;
  EXPECT_NEAR(c.thrust_coefficient_N_per_radps2 * max_speed_radps * max_speed_radps, 4.179446268, 1e-8);
  EXPECT_NEAR(c.torque_coefficient_Nm_per_radps2 * max_speed_radps * max_speed_radps, 0.055562, 1e-6);
}

TEST(RotorCoefficients, PresetsMatchTheirDocumentedSources) {
  const RotorCoefficients airsim =
      rotor_coefficients_from_propeller_convention(0.1099, 0.04016, 1.225, 0.2286);
  const VehicleParams a = presets::airsim_quad();
  EXPECT_NEAR(a.rotor.thrust_coefficient_N_per_radps2 / airsim.thrust_coefficient_N_per_radps2, 1.0, 1e-9);
  EXPECT_NEAR(a.rotor.torque_coefficient_Nm_per_radps2 / airsim.torque_coefficient_Nm_per_radps2, 1.0, 1e-9);

  const double Ct = 0.0107;
  const RotorCoefficients parrot =
      rotor_coefficients_from_helicopter_convention(Ct, Ct * std::sqrt(Ct / 2.0), 1.184, 0.033);
  const VehicleParams p = presets::parrot_mini();
  EXPECT_NEAR(p.rotor.thrust_coefficient_N_per_radps2 / parrot.thrust_coefficient_N_per_radps2, 1.0, 1e-9);
  EXPECT_NEAR(p.rotor.torque_coefficient_Nm_per_radps2 / parrot.torque_coefficient_Nm_per_radps2, 1.0, 1e-9);
}

TEST(RotorCoefficients, HelicopterConventionIsTipSpeedForm) {
  // T = C_t rho A (omega R)^2 evaluated directly at omega = 1000 rad/s.
  const double Ct = 0.0107, Cq = 7.8e-4, rho = 1.184, R = 0.033, omega = 1000.0;
  const double area = std::numbers::pi * R * R;
  const double tip_speed = omega * R;
  const RotorCoefficients c = rotor_coefficients_from_helicopter_convention(Ct, Cq, rho, R);
  EXPECT_NEAR(c.thrust_coefficient_N_per_radps2 * omega * omega, Ct * rho * area * tip_speed * tip_speed,
              1e-15);
  EXPECT_NEAR(c.torque_coefficient_Nm_per_radps2 * omega * omega, Cq * rho * area * tip_speed * tip_speed * R,
              1e-15);
}

TEST(RotorCoefficients, RejectsNonPhysicalInputs) {
  EXPECT_THROW(rotor_coefficients_from_propeller_convention(0.1, 0.04, 0.0, 0.2), std::invalid_argument);
  EXPECT_THROW(rotor_coefficients_from_helicopter_convention(0.01, 0.001, 1.2, -0.03), std::invalid_argument);
}

}  // namespace
}  // namespace tf::dynamics
