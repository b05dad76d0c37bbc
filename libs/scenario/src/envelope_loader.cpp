#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "tf/config/fields.hpp"
#include "tf/scenario/loaders.hpp"

namespace tf::scenario {

void load_reference_envelope(const config::Node& node, control::ReferenceEnvelopeParams& envelope) {
  using control::ReferenceEnvelopeParams;
  node.expect_keys(config::field_keys<ReferenceEnvelopeParams>(control::kReferenceEnvelopeFields));
  config::read_fields<ReferenceEnvelopeParams>(node, control::kReferenceEnvelopeFields, envelope);
  validated_at(node, [&] { envelope.validate(); });
}

VehicleLimits load_vehicle_limits(const config::Node& root) {
  VehicleLimits limits;
  if (const auto n = root.optional_child("reference_envelope")) load_reference_envelope(*n, limits.reference_envelope);
  if (const auto n = root.optional_child("crash")) {
    using dynamics::GroundContactParams;
    n->expect_keys(config::field_keys<GroundContactParams>(dynamics::kCrashFields));
    config::read_fields<GroundContactParams>(*n, dynamics::kCrashFields, limits.ground_contact);
    config::validate_at(*n, limits.ground_contact);
  }
  return limits;
}

}  // namespace tf::scenario
