#pragma once
// Steering from a viewer client (Foxglove's Publish panel, capability clientPublish):
// JSON messages on trustfly/reference/setpoint and
// trustfly/disturbance/ground_effect_selection become our IDL types and are published on
// DDS, where they pass the same checks as any external setpoint (the controller's; the
// disturbance service's for the model). Here every field is checked first: known names
// only, numbers finite, arrays of the right length, enums in range; a refused message
// is never published and its reason goes back to the client.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "trustfly.h"

namespace tf::viewer {

/// A checked client message, ready to publish (stamp fields are the viewer's to fill).
using SteeringMessage = std::variant<trustfly_ReferenceSetpoint, trustfly_GroundEffectSelection>;

/// The topics a client may publish on.
bool is_steering_topic(std::string_view topic);

/// Parses `json` for `topic`; vehicle_id defaults to `default_vehicle_id`. Throws
/// std::invalid_argument naming the field and what was expected.
SteeringMessage parse_steering_json(std::string_view topic, std::string_view json, std::uint32_t default_vehicle_id);

}  // namespace tf::viewer
