#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), the checksum MCAP uses for chunks,
// the data section and the summary. Incremental: crc32_update(crc32_update(0, a), b) is
// the CRC of a followed by b.
#include <cstddef>
#include <cstdint>
#include <span>

namespace tf::mcap {

/// CRC of `data` continuing from `crc` (the finished CRC of the preceding bytes; 0 to start).
std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::byte> data);

inline std::uint32_t crc32(std::span<const std::byte> data) { return crc32_update(0, data); }

}  // namespace tf::mcap
