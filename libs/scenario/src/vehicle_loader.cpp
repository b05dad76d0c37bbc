#include <Eigen/Core>

#include "tf/math/so3.hpp"
#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

Eigen::Vector3d vec3(const config::Node& node, std::string_view key) {
  const auto v = node.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d vec3_or(const config::Node& node, std::string_view key, const Eigen::Vector3d& fallback) {
  return node.has(key) ? vec3(node, key) : fallback;
}

Eigen::Matrix3d matrix3(const config::Node& node) {
  const auto rows = node.elements();
  if (rows.size() != 3) node.fail("expected 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    const auto cols = rows[static_cast<std::size_t>(r)].elements();
    if (cols.size() != 3) rows[static_cast<std::size_t>(r)].fail("expected 3 numbers");
    for (int c = 0; c < 3; ++c) m(r, c) = cols[static_cast<std::size_t>(c)].as<double>();
  }
  return m;
}

}  // namespace

dynamics::VehicleParams load_vehicle(const config::Node& root) {
  root.expect_keys({"name", "mass_kg", "inertia_kgm2", "gravity_mps2", "moment_arm_m", "rotor", "drag",
                    "reference_envelope", "crash"});  // the last two: load_vehicle_limits
  dynamics::VehicleParams v;
  v.mass_kg = root.number("mass_kg", 1e-3, 1000);
  v.inertia_kgm2 = matrix3(root.child("inertia_kgm2"));
  v.gravity_mps2 = root.number_or("gravity_mps2", 9.81, 0, 30);
  v.moment_arm_m = root.number("moment_arm_m", 1e-3, 10);

  const auto rotor = root.child("rotor");
  rotor.expect_keys({"thrust_coefficient_N_per_radps2", "torque_coefficient_Nm_per_radps2", "prop_radius_m",
                     "min_speed_radps", "max_speed_radps", "time_constant_up_s", "time_constant_down_s"});
  v.rotor.thrust_coefficient_N_per_radps2 = rotor.number("thrust_coefficient_N_per_radps2", 1e-12, 1);
  v.rotor.torque_coefficient_Nm_per_radps2 = rotor.number("torque_coefficient_Nm_per_radps2", 1e-14, 1);
  v.rotor.prop_radius_m = rotor.number("prop_radius_m", 1e-3, 5);
  v.rotor.min_speed_radps = rotor.number_or("min_speed_radps", 0, 0, 1e5);
  v.rotor.max_speed_radps = rotor.number("max_speed_radps", 1, 1e5);
  v.rotor.time_constant_up_s = rotor.number_or("time_constant_up_s", 0, 0, 10);
  v.rotor.time_constant_down_s = rotor.number_or("time_constant_down_s", 0, 0, 10);

  if (const auto drag = root.optional_child("drag")) {
    drag->expect_keys({"rotor_drag_coefficient_N_per_mps_per_radps", "body_drag_coefficients_N_per_mps2",
                       "angular_drag_coefficient_Nm_per_radps"});
    v.drag.rotor_drag_coefficient_N_per_mps_per_radps =
        drag->number_or("rotor_drag_coefficient_N_per_mps_per_radps", 0, 0, 1);
    v.drag.body_drag_coefficients_N_per_mps2 =
        vec3_or(*drag, "body_drag_coefficients_N_per_mps2", Eigen::Vector3d::Zero());
    v.drag.angular_drag_coefficient_Nm_per_radps = drag->number_or("angular_drag_coefficient_Nm_per_radps", 0, 0, 100);
  }
  validated_at(root, [&] { v.validate(); });
  return v;
}

dynamics::VehicleParams load_vehicle_file(const std::string& path) {
  return load_vehicle(config::Node::load_file(path));
}

dynamics::RigidBodyState load_initial_state(const config::Node& node) {
  node.expect_keys({"position_ned_m", "velocity_ned_mps", "euler_zyx_rad", "angular_velocity_body_radps"});
  dynamics::RigidBodyState s;
  s.position_ned_m = vec3_or(node, "position_ned_m", Eigen::Vector3d::Zero());
  s.velocity_ned_mps = vec3_or(node, "velocity_ned_mps", Eigen::Vector3d::Zero());
  s.R_ned_from_body = math::rotation_from_euler_zyx(vec3_or(node, "euler_zyx_rad", Eigen::Vector3d::Zero()));
  s.angular_velocity_body_radps = vec3_or(node, "angular_velocity_body_radps", Eigen::Vector3d::Zero());
  return s;
}

std::optional<dynamics::SensorParams> load_sensors(const config::Node& node, double sample_time_s) {
  if (!node.is_map()) {
    const std::string preset = node.as<std::string>();
    if (preset == "none") return std::nullopt;
    if (preset == "thesis_ch4_imu") return dynamics::SensorParams::thesis_ch4_imu(sample_time_s);
    node.fail("expected none, thesis_ch4_imu or a mapping of sensor channels, got '" + preset + "'");
  }
  node.expect_keys({"preset", "position_ned_m", "velocity_ned_mps", "attitude_body_rad", "angular_velocity_body_radps",
                    "specific_force_body_mps2"});
  dynamics::SensorParams p;
  p.sample_time_s = sample_time_s;
  if (node.has("preset")) {
    const auto preset = node.choice("preset", {"thesis_ch4_imu"});
    p = dynamics::SensorParams::thesis_ch4_imu(sample_time_s);
  }
  auto channel = [&](std::string_view key, dynamics::SensorChannelParams& c) {
    if (const auto ch = node.optional_child(key)) {
      ch->expect_keys({"bias", "noise_power_density"});
      c.bias = vec3_or(*ch, "bias", c.bias);
      c.noise_power_density = vec3_or(*ch, "noise_power_density", c.noise_power_density);
    }
  };
  channel("position_ned_m", p.position_ned_m);
  channel("velocity_ned_mps", p.velocity_ned_mps);
  channel("attitude_body_rad", p.attitude_body_rad);
  channel("angular_velocity_body_radps", p.angular_velocity_body_radps);
  channel("specific_force_body_mps2", p.specific_force_body_mps2);
  validated_at(node, [&] { p.validate(); });
  return p;
}

dynamics::MassPropertiesSchedule load_mass_schedule(const config::Node& list) {
  dynamics::MassPropertiesSchedule schedule;
  for (const auto& e : list.elements()) {
    e.expect_keys({"time_s", "mass_kg", "inertia_kgm2", "inertia_diag_kgm2"});
    dynamics::MassPropertiesChange c;
    c.time_s = e.number("time_s", 0, 1e6);
    if (e.has("mass_kg")) c.mass_kg = e.number("mass_kg", 1e-3, 1000);
    if (e.has("inertia_kgm2") && e.has("inertia_diag_kgm2")) e.fail("give inertia_kgm2 or inertia_diag_kgm2, not both");
    if (e.has("inertia_kgm2")) c.inertia_kgm2 = matrix3(e.child("inertia_kgm2"));
    if (e.has("inertia_diag_kgm2")) c.inertia_kgm2 = vec3(e, "inertia_diag_kgm2").asDiagonal().toDenseMatrix();
    schedule.push_back(c);
  }
  validated_at(list, [&] { dynamics::validate_mass_schedule(schedule); });
  return schedule;
}

}  // namespace tf::scenario
