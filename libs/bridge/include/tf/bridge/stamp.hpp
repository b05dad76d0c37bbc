#pragma once
// The stamp every trustfly sample starts with (idl/trustfly.idl).
#include <cstdint>

namespace tf::bridge {

struct Stamp {
  std::uint32_t vehicle_id = 0;
  std::uint64_t step = 0;
  double sim_time_s = 0.0;
  std::int64_t source_wall_time_ns = 0;
};

template <class Message>
void write_stamp(const Stamp& stamp, Message& m) {
  m.vehicle_id = stamp.vehicle_id;
  m.step = stamp.step;
  m.sim_time_s = stamp.sim_time_s;
  m.source_wall_time_ns = stamp.source_wall_time_ns;
}

template <class Message>
Stamp read_stamp(const Message& m) {
  return Stamp{m.vehicle_id, m.step, m.sim_time_s, m.source_wall_time_ns};
}

}  // namespace tf::bridge
