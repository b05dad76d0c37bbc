#pragma once
// Every received sample is checked before Cyclone 0.10.2's normaliser sees it.
//
// That normaliser (dds_stream_normalize) checks an XCDR2 8-byte value (4-byte aligned
// there) for 4 bytes only, and an array or sequence of n of them for 4n bytes, yet
// byte-swaps and steps over 8 and 8n (fixed upstream in eclipse-cyclonedds/cyclonedds
// #1559, not in 0.10.x). A crafted big-endian XCDR2 sample on any topic with doubles made
// every reader process swap up to 4n bytes past its receive buffer on Cyclone's receive
// thread (tests/hostile/xcdr2_attacker.cpp; docs/trust.md, "Truncated XCDR2 doubles").
//
// install() replaces from_ser and from_ser_iov in Cyclone's four serdata tables of its
// default sample representation (ddsi_serdata_ops_cdr, _cdr_nokey, _xcdr2, _xcdr2_nokey)
// by checking wrappers, process-wide, once. The tables stay where they are: Cyclone
// compares their addresses (serdata_default_to_untyped copies an instance's key only for
// &ddsi_serdata_ops_cdr and &ddsi_serdata_ops_xcdr2; ddsi_sertype_equal interns types by
// them), which is why a copy of them, on a sertype of our own or on Cyclone's, breaks
// instances and matching (docs/trust.md explains). A wrapper first normalises an XCDR2
// sample in a private buffer with the slack such an overrun can reach, and refuses it
// when its members run past its payload or do not normalise; Cyclone then drops it as a
// failed deserialisation, which tf/dds/wire_refusals.hpp counts as malformed on its topic.
// XCDR1 samples (all our writers and Fast DDS send) go straight to Cyclone's code: its
// XCDR1 check is right.
#include <cstdint>

namespace tf::dds::xcdr2_guard {

/// Installs the checking wrappers (idempotent, thread-safe). tf::dds::Participant calls
/// it before creating its DDS participant, so every reader of the process is guarded.
/// Throws std::runtime_error when the tables cannot be patched: a vehicle must not fly
/// with a receive path that a single sample can corrupt.
void install();

/// Whether install() succeeded in this process.
bool installed();

/// Samples this process refused because their members ran past their payload (or did
/// not normalise), on every topic. The first of each type, then every 1000th, is logged.
std::uint64_t refused();

}  // namespace tf::dds::xcdr2_guard
