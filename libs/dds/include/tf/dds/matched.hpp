#pragma once
// Which remote participants an endpoint is matched with. Used where "some reader is
// matched" is not enough: the plant must know that the *disturbance service's* reader
// listens before it publishes state 0, even when a logger is also listening.
#include <dds/dds.h>

#include <optional>
#include <vector>

namespace tf::dds {

/// GUIDs of the participants owning the endpoints matched with `endpoint` (a writer's
/// subscriptions or a reader's publications), without duplicates.
std::vector<dds_guid_t> matched_participants(dds_entity_t endpoint);

/// GUID of the participant owning the writer of a sample a reader received
/// (`info.publication_handle`); empty when that writer is gone.
std::optional<dds_guid_t> publishing_participant(dds_entity_t reader, dds_instance_handle_t publication_handle);

/// True when every participant in `required` is also in `present`.
bool includes_all(const std::vector<dds_guid_t>& present, const std::vector<dds_guid_t>& required);

}  // namespace tf::dds
