#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

using Envelope = control::ReferenceEnvelopeParams;

// Every scalar key is the field's own name; ranges are checked by validate().
struct ScalarKey {
  const char* key;
  double Envelope::*field;
};
constexpr ScalarKey kScalarKeys[] = {
    {"speed_max_mps", &Envelope::speed_max_mps},
    {"acceleration_max_mps2", &Envelope::acceleration_max_mps2},
    {"jerk_max_mps3", &Envelope::jerk_max_mps3},
    {"snap_max_mps4", &Envelope::snap_max_mps4},
    {"yaw_rate_max_radps", &Envelope::yaw_rate_max_radps},
    {"yaw_acceleration_max_radps2", &Envelope::yaw_acceleration_max_radps2},
    {"tilt_max_rad", &Envelope::tilt_max_rad},
    {"angular_rate_max_radps", &Envelope::angular_rate_max_radps},
    {"angular_acceleration_max_radps2", &Envelope::angular_acceleration_max_radps2},
    {"thrust_max_N", &Envelope::thrust_max_N},
    {"step_max_m", &Envelope::step_max_m},
    {"approach_speed_mps", &Envelope::approach_speed_mps},
    {"approach_acceleration_mps2", &Envelope::approach_acceleration_mps2},
    {"max_age_s", &Envelope::max_age_s},
    {"reject_failsafe_s", &Envelope::reject_failsafe_s},
};
struct VectorKey {
  const char* key;
  Eigen::Vector3d Envelope::*field;
};
constexpr VectorKey kVectorKeys[] = {
    {"flight_volume_min_ned_m", &Envelope::flight_volume_min_ned_m},
    {"flight_volume_max_ned_m", &Envelope::flight_volume_max_ned_m},
};

}  // namespace

void load_reference_envelope(const config::Node& node, control::ReferenceEnvelopeParams& envelope) {
  std::vector<std::string> keys;
  for (const auto& k : kScalarKeys) keys.emplace_back(k.key);
  for (const auto& k : kVectorKeys) keys.emplace_back(k.key);
  node.expect_keys(keys);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const auto& k : kScalarKeys)
    if (node.has(k.key)) envelope.*k.field = node.number(k.key, -kInf, kInf);
  for (const auto& k : kVectorKeys) {
    if (!node.has(k.key)) continue;
    const auto v = node.numbers(k.key, 3);
    envelope.*k.field = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  validated_at(node, [&] { envelope.validate(); });
}

VehicleLimits load_vehicle_limits(const config::Node& root) {
  VehicleLimits limits;
  if (const auto n = root.optional_child("reference_envelope")) load_reference_envelope(*n, limits.reference_envelope);
  if (const auto n = root.optional_child("crash")) {
    n->expect_keys({"touchdown_speed_max_mps", "ground_tilt_max_rad"});
    auto& g = limits.ground_contact;
    g.touchdown_speed_max_mps = n->number_or("touchdown_speed_max_mps", g.touchdown_speed_max_mps, 0, 1e3);
    g.ground_tilt_max_rad = n->number_or("ground_tilt_max_rad", g.ground_tilt_max_rad, 0, 4);
    validated_at(*n, [&] { g.validate(); });
  }
  return limits;
}

}  // namespace tf::scenario
