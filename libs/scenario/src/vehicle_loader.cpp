#include <Eigen/Core>

#include "tf/config/fields.hpp"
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
  using dynamics::DragParams;
  using dynamics::RotorParams;
  using dynamics::VehicleParams;
  // reference_envelope and crash: load_vehicle_limits.
  root.expect_keys(config::field_keys<VehicleParams>(
      dynamics::kVehicleFields, {"name", "inertia_kgm2", "rotor", "drag", "reference_envelope", "crash"}));
  VehicleParams v;
  config::read_fields<VehicleParams>(root, dynamics::kVehicleFields, v);
  v.inertia_kgm2 = matrix3(root.child("inertia_kgm2"));

  const auto rotor = root.child("rotor");
  rotor.expect_keys(config::field_keys<RotorParams>(dynamics::kRotorFields));
  config::read_fields<RotorParams>(rotor, dynamics::kRotorFields, v.rotor);

  if (const auto drag = root.optional_child("drag")) {
    drag->expect_keys(config::field_keys<DragParams>(dynamics::kDragFields));
    config::read_fields<DragParams>(*drag, dynamics::kDragFields, v.drag);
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
