#pragma once
// Warnings for peers that can never match one of our endpoints: a remote reader or
// writer on a trustfly topic that uses another type name, or whose QoS is incompatible
// (DDS "requested/offered" rules). DDS itself only counts such failures, without saying
// who; this names the topic, the peer (participant GUID, vendor, name) and the mismatch.
//
// Every Participant runs one watch (built-in topic readers with a listener); every Writer
// and Reader registers itself, so each service gets the warnings without asking.
#include <dds/dds.h>

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tf/dds/discovery.hpp"
#include "tf/dds/entity.hpp"

namespace tf::dds {

struct CompatibilityWarning {
  std::string topic;     ///< DDS topic name
  std::string peer;      ///< "writer 010f...:00000103 of participant 'name' (eProsima Fast DDS)"
  std::string mismatch;  ///< "type: peer uses X, we use Y" or "reliability: offered ..., requested ..."
  /// One line for the log: "topic 'T': <peer> can never match our <reader|writer>: <mismatch>".
  std::string text;
};

/// Describes a remote endpoint for a warning, with its participant's vendor and name.
std::string describe_peer(const DiscoveredEndpoint& endpoint, const std::vector<DiscoveredParticipant>& participants);

/// The mismatches between one of our endpoints (topic, type, QoS) and a remote one on
/// the same topic, in the words of a warning. Empty when they can match.
std::vector<std::string> endpoint_mismatches(std::string_view local_type, const EndpointQos& local_qos, bool local_writer,
                                             const DiscoveredEndpoint& remote);

/// The incompatible-QoS status Cyclone keeps for one of our endpoints, as text
/// ("3 incompatible peers, last policy: reliability"), or "" when there are none.
std::string incompatible_qos_status_text(dds_entity_t endpoint, bool writer);

class CompatibilityWatch {
 public:
  /// Watches the domain of `participant`; warnings go to spdlog (warn) and to warnings().
  explicit CompatibilityWatch(dds_entity_t participant);
  ~CompatibilityWatch();
  CompatibilityWatch(const CompatibilityWatch&) = delete;
  CompatibilityWatch& operator=(const CompatibilityWatch&) = delete;

  /// Our endpoint on `topic` with type `type` (registered by Writer/Reader constructors).
  void add_local(dds_entity_t endpoint, std::string_view topic, std::string_view type, bool writer);
  void remove_local(dds_entity_t endpoint);

  /// Every warning so far (each local/remote pair warns once).
  std::vector<CompatibilityWarning> warnings() const;

 private:
  struct Local {
    std::string topic;
    std::string type;
    bool writer = false;
  };
  void on_endpoints(dds_entity_t builtin_reader, bool writers);
  void check_pairs(const std::vector<std::pair<dds_entity_t, Local>>& locals, const std::vector<DiscoveredEndpoint>& remotes);

  dds_entity_t participant_;
  Guid own_guid_;
  mutable std::mutex mutex_;
  std::map<dds_entity_t, Local> locals_;
  std::map<Guid, DiscoveredEndpoint> remotes_;
  std::set<std::pair<dds_entity_t, Guid>> warned_;
  std::vector<CompatibilityWarning> warnings_;
  Entity participants_reader_;
  Entity publications_reader_;
  Entity subscriptions_reader_;
};

}  // namespace tf::dds
