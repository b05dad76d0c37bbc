#include "tf/dds/cdr_peek.hpp"

namespace tf::dds {
namespace {

// A cursor over a CDR payload: primitives are aligned to their size from payload start.
class CdrCursor {
 public:
  static std::optional<CdrCursor> open(std::span<const std::byte> cdr) {
    if (cdr.size() < 4) return std::nullopt;
    // Encapsulation: {0x00, 0x00} plain CDR big endian, {0x00, 0x01} little endian.
    if (cdr[0] != std::byte{0} || (cdr[1] != std::byte{0} && cdr[1] != std::byte{1})) return std::nullopt;
    return CdrCursor(cdr.subspan(4), cdr[1] == std::byte{1});
  }

  std::optional<std::uint64_t> unsigned_int(std::size_t bytes) {
    pos_ = (pos_ + bytes - 1) / bytes * bytes;
    if (pos_ + bytes > payload_.size()) return std::nullopt;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      const auto b = static_cast<std::uint64_t>(payload_[pos_ + i]);
      v |= little_ ? b << (8 * i) : b << (8 * (bytes - 1 - i));
    }
    pos_ += bytes;
    return v;
  }

  std::optional<std::string> string() {
    const auto n = unsigned_int(4);
    if (!n || *n == 0 || pos_ + *n > payload_.size()) return std::nullopt;
    std::string s(reinterpret_cast<const char*>(payload_.data() + pos_), static_cast<std::size_t>(*n - 1));  // drop NUL
    pos_ += static_cast<std::size_t>(*n);
    return s;
  }

 private:
  CdrCursor(std::span<const std::byte> payload, bool little) : payload_(payload), little_(little) {}
  std::span<const std::byte> payload_;
  bool little_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<SampleStamp> peek_stamp(std::span<const std::byte> cdr) {
  auto c = CdrCursor::open(cdr);
  if (!c) return std::nullopt;
  const auto vehicle = c->unsigned_int(4);
  const auto step = c->unsigned_int(8);
  if (!vehicle || !step) return std::nullopt;
  return SampleStamp{static_cast<std::uint32_t>(*vehicle), *step};
}

std::optional<HeartbeatPeek> peek_heartbeat(std::span<const std::byte> cdr) {
  auto c = CdrCursor::open(cdr);
  if (!c) return std::nullopt;
  // vehicle_id, step, sim_time_s, source_wall_time_ns
  const auto vehicle = c->unsigned_int(4);
  if (!vehicle || !c->unsigned_int(8) || !c->unsigned_int(8)) return std::nullopt;
  const auto wall = c->unsigned_int(8);
  if (!wall) return std::nullopt;
  HeartbeatPeek h;
  h.vehicle_id = static_cast<std::uint32_t>(*vehicle);
  h.source_wall_time_ns = static_cast<std::int64_t>(*wall);
  auto name = c->string();
  const auto pid = c->unsigned_int(4);
  const auto state = c->unsigned_int(4);
  if (!name || !pid || !state) return std::nullopt;
  h.service_name = std::move(*name);
  h.pid = static_cast<std::int32_t>(static_cast<std::uint32_t>(*pid));
  h.state = static_cast<std::uint32_t>(*state);
  return h;
}

}  // namespace tf::dds
