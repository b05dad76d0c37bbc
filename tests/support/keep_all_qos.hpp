#pragma once
// The QoS of a test's own readers and writers that must see every sample whatever the
// pace: keep-all history and no deadline (the lockstep services' streams have none).
#include <chrono>

#include "tf/dds/qos.hpp"

namespace tf::testing {

inline dds::QosOverrides keep_all_no_deadline() {
  dds::QosOverrides o;
  o.deadline = std::chrono::nanoseconds(0);
  o.history_depth = 0;
  return o;
}

}  // namespace tf::testing
