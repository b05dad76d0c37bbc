#pragma once
// YAML -> library parameter structs, one function per section of a scenario file.
// Each checks keys, types and ranges with file:line errors (tf::config) and then calls
// the struct's own validate(), re-reporting its message at the YAML node.
#include <memory>
#include <optional>
#include <string>

#include "tf/config/yaml_node.hpp"
#include "tf/control/reference_envelope.hpp"
#include "tf/dynamics/ground_contact.hpp"
#include "tf/dynamics/mass_schedule.hpp"
#include "tf/dynamics/sensors.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::scenario {

/// A vehicle file (configs/vehicles/*.yaml; keys in configs/vehicles/README.md).
dynamics::VehicleParams load_vehicle(const config::Node& root);
dynamics::VehicleParams load_vehicle_file(const std::string& path);

/// The operating limits a vehicle file may declare beside its physics: the envelope of
/// external setpoints (`reference_envelope`) and what counts as a crash (`crash`).
/// Absent sections keep the structs' defaults.
struct VehicleLimits {
  control::ReferenceEnvelopeParams reference_envelope;
  dynamics::GroundContactParams ground_contact;
};
VehicleLimits load_vehicle_limits(const config::Node& root);

/// reference_envelope: {<any ReferenceEnvelopeParams field by its name>}; the keys present
/// replace the values in `envelope`, which is then validated.
void load_reference_envelope(const config::Node& node, control::ReferenceEnvelopeParams& envelope);

/// initial_state: {position_ned_m, velocity_ned_mps, euler_zyx_rad, angular_velocity_body_radps}
dynamics::RigidBodyState load_initial_state(const config::Node& node);

/// sensors: "none", "thesis_ch4_imu", or a mapping of channels {bias, noise_power_density}.
std::optional<dynamics::SensorParams> load_sensors(const config::Node& node, double sample_time_s);

/// mass_schedule: [{time_s, mass_kg?, inertia_kgm2? | inertia_diag_kgm2?}, ...]
dynamics::MassPropertiesSchedule load_mass_schedule(const config::Node& list);

/// trajectory: a list of pieces flown one after another (see docs/scenarios.md).
std::shared_ptr<const trajectory::Trajectory> load_trajectory(const config::Node& list);

/// Runs f and turns a std::invalid_argument from a validate() into a ConfigError at node.
template <class F>
decltype(auto) validated_at(const config::Node& node, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    node.fail_at_named_key(e.what());
  }
}

}  // namespace tf::scenario
