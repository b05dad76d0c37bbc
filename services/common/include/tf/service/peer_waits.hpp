#pragma once
// Waiting for the peers before the first step. On volatile topics the first samples
// must not go out before the peers listen, and "some reader is matched" is not enough
// there (a logger may be that reader): what counts is which participant reads.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "tf/dds/endpoint.hpp"

namespace tf::service {

/// Waits until the participant that writes what `peer_reader` reads (its matched
/// writers) also reads what `writer` writes: e.g. the plant's true-state writer and its
/// wrench reader, so the disturbance service listens before state 0. Throws naming
/// `who` after `timeout`.
void wait_for_peer_reader(const dds::EndpointBase& writer, const dds::EndpointBase& peer_reader,
                          std::chrono::nanoseconds timeout, const std::string& who);

/// Waits until every participant heard beating as one of `services` (not finished)
/// reads what each of `writers` writes. Throws naming the first one missing after `timeout`.
void wait_for_recorders(const dds::Participant& participant, const std::vector<std::string>& services,
                        const std::vector<const dds::EndpointBase*>& writers, std::chrono::nanoseconds timeout);

/// Waits for a READY or RUNNING heartbeat of `service` for `vehicle_id`; throws after
/// `timeout` or on a stop request.
void wait_for_ready(const dds::Participant& participant, const std::string& service, std::uint32_t vehicle_id,
                    std::chrono::nanoseconds timeout);

}  // namespace tf::service
