#pragma once
// Checks the serialised form of an EsnWeightSnapshot (XCDR1 or XCDR2, either byte order:
// 4-byte encapsulation header, then the payload aligned relative to its own start)
// against the local readout BEFORE it is decoded, so that a snapshot whose weight
// sequence is longer than the readout, or whose sizes do not match it, is refused
// without decoding or allocating anything. Reads only the fixed fields in front of the
// weights; the rest of the layout is computed from the sequence length and compared
// with the serialised size. Pure and allocation-free.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tf/esn/snapshot_validation.hpp"

namespace tf::bridge {

/// The fields in front of the weights, as read from the bytes.
struct SnapshotCdrHeader {
  std::uint32_t vehicle_id = 0;
  std::uint64_t version = 0;
  std::uint64_t reservoir_fingerprint = 0;
  std::uint32_t feature_count = 0;
  std::uint32_t output_count = 0;
  std::uint32_t weight_count = 0;  ///< length of readout_weights_rowmajor
};

/// Serialised bytes of the fixed part in front of the weights, at most (enough for
/// check_snapshot_cdr's `prefix`).
inline constexpr std::size_t kSnapshotCdrPrefixBytes = 4 + 72;

/// `prefix`: the first bytes of the sample's CDR (min(total_size, kSnapshotCdrPrefixBytes)
/// of them); `total_size`: the size of the whole serialised sample. Returns kAccept when
/// the bytes hold a complete snapshot of exactly local_feature_count x local_output_count
/// weights, else kMalformed (header, truncated, inconsistent length), kOversize (more
/// weights than the readout has) or kWrongDimensions (other counts). `header`, when
/// given, receives what could be read.
esn::SnapshotDecision check_snapshot_cdr(std::span<const std::byte> prefix, std::size_t total_size,
                                         std::uint32_t local_feature_count, std::uint32_t local_output_count,
                                         SnapshotCdrHeader* header = nullptr) noexcept;

/// Serialised size of a genuine snapshot with this many weights (XCDR1, no padding
/// beyond the 4-byte multiple): what a receiver must accept.
std::size_t snapshot_cdr_size(std::uint32_t weight_count) noexcept;

}  // namespace tf::bridge
