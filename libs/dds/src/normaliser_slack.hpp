#pragma once
// How big a private copy of a CDR payload must be for Cyclone 0.10.2's normaliser.
//
// It checks an XCDR2 8-byte value (4-byte aligned there) for 4 bytes only, and an array
// or sequence of n of them for 4n bytes, yet swaps and steps over 8 or 8n
// (cyclonedds#1559): it can write up to 4 bytes past the payload per 8-byte value it was
// handed, and a payload holds at most one such value per 4 bytes. Both users (decode_cdr
// for recorded samples, the receive guard for live ones) normalise a copy this big, and
// never read the slack as data.
#include <cstddef>

namespace tf::dds {

/// Bytes of a copy of a `payload_bytes` payload that the normaliser cannot write past:
/// the payload, as much again, and a margin for one value straddling the end.
inline std::size_t normaliser_copy_bytes(std::size_t payload_bytes) { return 2 * payload_bytes + 64; }

}  // namespace tf::dds
