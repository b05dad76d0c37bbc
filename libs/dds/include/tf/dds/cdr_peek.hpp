#pragma once
// Reads a few fields straight from a sample's XCDR1 bytes (4-byte encapsulation header,
// then the payload aligned relative to its own start), without the type's descriptor:
// the stamp every trustfly type starts with (idl/trustfly.idl) and the heartbeat's
// service name and state. For the logger (per-step gaps, the end of a run) and replay's
// vehicle selection, which handle raw samples of every type.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace tf::dds {

struct SampleStamp {
  std::uint32_t vehicle_id = 0;
  std::uint64_t step = 0;
};

/// vehicle_id and step, or nullopt if the bytes are too short or not plain CDR.
std::optional<SampleStamp> peek_stamp(std::span<const std::byte> cdr);

struct HeartbeatPeek {
  std::uint32_t vehicle_id = 0;          ///< the vehicle the service serves
  std::int64_t source_wall_time_ns = 0;  ///< the stamp's wall time: when the beat was sent
  std::string service_name;
  std::int32_t pid = 0;
  std::uint32_t state = 0;  ///< trustfly_ServiceState
};

/// The heartbeat fields after the stamp, or nullopt if the bytes do not hold them.
std::optional<HeartbeatPeek> peek_heartbeat(std::span<const std::byte> cdr);

}  // namespace tf::dds
