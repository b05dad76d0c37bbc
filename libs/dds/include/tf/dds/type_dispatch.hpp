#pragma once
// Calls a generic function with the C type of a table row, for code that handles every
// topic alike (round-trip tests, echo, replay).
#include <stdexcept>
#include <string>
#include <string_view>

#include "tf/dds/types.hpp"

namespace tf::dds {

template <class T>
struct TypeTag {
  using type = T;
};

/// f(TypeTag<T>{}) for the C type whose scoped IDL name is `scoped_name`.
template <class F>
decltype(auto) dispatch_by_type(std::string_view scoped_name, F&& f) {
#define TF_DISPATCH(CTYPE) \
  if (scoped_name == TypeTraits<trustfly_##CTYPE>::scoped_name) return f(TypeTag<trustfly_##CTYPE>{});
  TF_DISPATCH(VehicleState)
  TF_DISPATCH(ActuatorCommand)
  TF_DISPATCH(DisturbanceWrench)
  TF_DISPATCH(ReferenceSetpoint)
  TF_DISPATCH(EsnWeightSnapshot)
  TF_DISPATCH(ResidualEstimate)
  TF_DISPATCH(ControllerStatus)
  TF_DISPATCH(ServiceHeartbeat)
  TF_DISPATCH(GroundEffectSelection)
  TF_DISPATCH(SensorSamples)
#undef TF_DISPATCH
  throw std::invalid_argument("type " + std::string(scoped_name) + " is not in idl/trustfly.idl");
}

}  // namespace tf::dds
