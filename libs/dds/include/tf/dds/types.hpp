#pragma once
// Maps each idlc-generated C type to its topic descriptor and scoped IDL name.
#include <dds/dds.h>

#include <string_view>

#include "trustfly.h"

namespace tf::dds {

template <class T>
struct TypeTraits;  // specialised below for every topic type of idl/trustfly.idl

#define TF_DDS_TOPIC_TYPE(CTYPE, SCOPED)                                           \
  template <>                                                                      \
  struct TypeTraits<trustfly_##CTYPE> {                                            \
    static const dds_topic_descriptor_t* descriptor() { return &trustfly_##CTYPE##_desc; } \
    static constexpr std::string_view scoped_name = SCOPED;                       \
  };

TF_DDS_TOPIC_TYPE(VehicleState, "trustfly::VehicleState")
TF_DDS_TOPIC_TYPE(ActuatorCommand, "trustfly::ActuatorCommand")
TF_DDS_TOPIC_TYPE(DisturbanceWrench, "trustfly::DisturbanceWrench")
TF_DDS_TOPIC_TYPE(ReferenceSetpoint, "trustfly::ReferenceSetpoint")
TF_DDS_TOPIC_TYPE(EsnWeightSnapshot, "trustfly::EsnWeightSnapshot")
TF_DDS_TOPIC_TYPE(ResidualEstimate, "trustfly::ResidualEstimate")
TF_DDS_TOPIC_TYPE(ControllerStatus, "trustfly::ControllerStatus")
TF_DDS_TOPIC_TYPE(ServiceHeartbeat, "trustfly::ServiceHeartbeat")
TF_DDS_TOPIC_TYPE(GroundEffectSelection, "trustfly::GroundEffectSelection")
TF_DDS_TOPIC_TYPE(SensorSamples, "trustfly::SensorSamples")
#undef TF_DDS_TOPIC_TYPE

/// Descriptor of a topic type by its scoped IDL name (for the raw-CDR logger and replay),
/// or nullptr when the name is not one of ours.
const dds_topic_descriptor_t* descriptor_for_type(std::string_view scoped_name);

}  // namespace tf::dds
