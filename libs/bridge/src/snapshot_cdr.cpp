#include "tf/bridge/snapshot_cdr.hpp"

#include <bit>
#include <cstring>
#include <utility>

namespace tf::bridge {
namespace {

using esn::SnapshotDecision;

// Reads fields in declaration order, each aligned to min(its size, max_align) relative
// to the payload start (XCDR1 aligns 8-byte values to 8, XCDR2 to 4).
class Cursor {
 public:
  Cursor(std::span<const std::byte> payload, bool swap, std::size_t max_align)
      : payload_(payload), swap_(swap), max_align_(max_align) {}

  template <class T>
  bool read(T& out) {
    align(sizeof(T));
    if (offset_ + sizeof(T) > payload_.size()) return false;
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, payload_.data() + offset_, sizeof(T));
    if (swap_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    std::memcpy(&out, bytes, sizeof(T));
    offset_ += sizeof(T);
    return true;
  }
  // Advances over `count` elements of `size` bytes without reading them (they may lie
  // beyond the prefix); the end offset is checked against the whole payload later.
  void skip(std::uint64_t count, std::size_t size) {
    if (count == 0) return;
    align(size);
    offset_ += count * size;
  }
  void align(std::size_t size) {
    const std::size_t a = size < max_align_ ? size : max_align_;
    offset_ = (offset_ + a - 1) / a * a;
  }
  std::uint64_t offset() const { return offset_; }

 private:
  std::span<const std::byte> payload_;
  bool swap_;
  std::size_t max_align_;
  std::uint64_t offset_ = 0;
};

}  // namespace

SnapshotDecision check_snapshot_cdr(std::span<const std::byte> prefix, std::size_t total_size,
                                    std::uint32_t local_feature_count, std::uint32_t local_output_count,
                                    SnapshotCdrHeader* header) noexcept {
  constexpr std::size_t kHeaderBytes = 4;
  if (prefix.size() < kHeaderBytes || total_size < prefix.size()) return SnapshotDecision::kMalformed;
  if (std::to_integer<std::uint8_t>(prefix[0]) != 0) return SnapshotDecision::kMalformed;
  bool big_endian = false;
  std::size_t max_align = 8;
  switch (std::to_integer<std::uint8_t>(prefix[1])) {
    case 0x00: big_endian = true; break;                    // CDR_BE
    case 0x01: break;                                       // CDR_LE
    case 0x06: big_endian = true; max_align = 4; break;     // CDR2_BE
    case 0x07: max_align = 4; break;                        // CDR2_LE
    default: return SnapshotDecision::kMalformed;
  }
  const std::size_t padding = std::to_integer<std::uint8_t>(prefix[3]) & 0x3U;
  if (total_size - kHeaderBytes < padding) return SnapshotDecision::kMalformed;
  const std::uint64_t payload_size = total_size - kHeaderBytes - padding;
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  Cursor in(prefix.subspan(kHeaderBytes), swap, max_align);

  SnapshotCdrHeader h;
  std::uint64_t step = 0, trained_through_step = 0;
  std::int64_t wall_time_ns = 0;
  double sim_time_s = 0.0;
  const bool fixed_part = in.read(h.vehicle_id) && in.read(step) && in.read(sim_time_s) && in.read(wall_time_ns) &&
                          in.read(h.version) && in.read(trained_through_step) && in.read(h.reservoir_fingerprint) &&
                          in.read(h.feature_count) && in.read(h.output_count) && in.read(h.weight_count);
  if (header != nullptr) *header = h;
  if (!fixed_part) return SnapshotDecision::kMalformed;

  const std::uint64_t local_weights = std::uint64_t{local_feature_count} * local_output_count;
  if (h.weight_count > local_weights) return SnapshotDecision::kOversize;
  if (h.feature_count != local_feature_count || h.output_count != local_output_count || h.weight_count != local_weights)
    return SnapshotDecision::kWrongDimensions;
  // The rest: the weights, window_samples (uint32), then three doubles.
  in.skip(h.weight_count, sizeof(double));
  in.skip(1, sizeof(std::uint32_t));
  in.skip(3, sizeof(double));
  if (in.offset() > payload_size) return SnapshotDecision::kMalformed;
  return SnapshotDecision::kAccept;
}

std::size_t snapshot_cdr_size(std::uint32_t weight_count) noexcept {
  // 4-byte header; 68 bytes of fixed fields (72 with the weights' alignment when there
  // are any); the weights; window_samples padded to 8; three doubles.
  const std::size_t before_weights = weight_count > 0 ? 72 : 68;
  const std::size_t after = before_weights + std::size_t{weight_count} * 8;
  const std::size_t window_end = after + 4;
  const std::size_t payload = (window_end + 7) / 8 * 8 + 24;
  return 4 + payload;
}

}  // namespace tf::bridge
