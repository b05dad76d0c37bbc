#include "tf/dds/types.hpp"

#include <array>
#include <utility>

namespace tf::dds {

const dds_topic_descriptor_t* descriptor_for_type(std::string_view scoped_name) {
  static const std::array<std::pair<std::string_view, const dds_topic_descriptor_t*>, 10> kTypes{{
      {TypeTraits<trustfly_VehicleState>::scoped_name, TypeTraits<trustfly_VehicleState>::descriptor()},
      {TypeTraits<trustfly_ActuatorCommand>::scoped_name, TypeTraits<trustfly_ActuatorCommand>::descriptor()},
      {TypeTraits<trustfly_DisturbanceWrench>::scoped_name, TypeTraits<trustfly_DisturbanceWrench>::descriptor()},
      {TypeTraits<trustfly_ReferenceSetpoint>::scoped_name, TypeTraits<trustfly_ReferenceSetpoint>::descriptor()},
      {TypeTraits<trustfly_EsnWeightSnapshot>::scoped_name, TypeTraits<trustfly_EsnWeightSnapshot>::descriptor()},
      {TypeTraits<trustfly_ResidualEstimate>::scoped_name, TypeTraits<trustfly_ResidualEstimate>::descriptor()},
      {TypeTraits<trustfly_ControllerStatus>::scoped_name, TypeTraits<trustfly_ControllerStatus>::descriptor()},
      {TypeTraits<trustfly_ServiceHeartbeat>::scoped_name, TypeTraits<trustfly_ServiceHeartbeat>::descriptor()},
      {TypeTraits<trustfly_GroundEffectSelection>::scoped_name, TypeTraits<trustfly_GroundEffectSelection>::descriptor()},
      {TypeTraits<trustfly_SensorSamples>::scoped_name, TypeTraits<trustfly_SensorSamples>::descriptor()},
  }};
  for (const auto& [name, desc] : kTypes) {
    if (name == scoped_name) return desc;
  }
  return nullptr;
}

}  // namespace tf::dds
