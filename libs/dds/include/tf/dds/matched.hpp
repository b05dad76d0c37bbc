#pragma once
// Which remote participants an endpoint is matched with. Used where "some reader is
// matched" is not enough: the plant must know that the *disturbance service's* reader
// listens before it publishes state 0, even when a logger is also listening.
#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace tf::dds {

/// GUIDs of the participants owning the endpoints matched with `endpoint` (a writer's
/// subscriptions or a reader's publications), without duplicates.
std::vector<dds_guid_t> matched_participants(dds_entity_t endpoint);

/// GUID of the participant owning the writer of a sample a reader received
/// (`info.publication_handle`); empty when that writer is gone.
std::optional<dds_guid_t> publishing_participant(dds_entity_t reader, dds_instance_handle_t publication_handle);

/// How many writers have ever matched `reader` (it changes when one comes or goes
/// and comes back); allocation-free. 0 when the reader is gone.
std::uint32_t publications_matched_total(dds_entity_t reader);

/// The instance handles of the writers matched with `reader`, at most out.size() of
/// them, without allocating; returns how many were stored.
std::size_t matched_publications(dds_entity_t reader, std::span<dds_instance_handle_t> out);

/// True when every participant in `required` is also in `present`.
bool includes_all(const std::vector<dds_guid_t>& present, const std::vector<dds_guid_t>& required);

}  // namespace tf::dds
