#include "tf/dds/compatibility.hpp"

#include <spdlog/spdlog.h>

#include <optional>

#include "tf/dds/error.hpp"

namespace tf::dds {
namespace {

const char* policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_DURABILITY_QOS_POLICY_ID: return "durability";
    case DDS_DEADLINE_QOS_POLICY_ID: return "deadline";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "latency budget";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "reliability";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "destination order";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "presentation";
    case DDS_PARTITION_QOS_POLICY_ID: return "partition";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "data representation";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "type consistency";
    default: return "policy id";
  }
}

EndpointQos local_qos(dds_entity_t endpoint, bool writer) {
  dds_qos_t* qos = dds_create_qos();
  const dds_return_t rc = dds_get_qos(endpoint, qos);
  EndpointQos out = EndpointQos::from(rc == DDS_RETCODE_OK ? qos : nullptr, writer);
  dds_delete_qos(qos);
  return out;
}

}  // namespace

std::string describe_peer(const DiscoveredEndpoint& e, const std::vector<DiscoveredParticipant>& participants) {
  std::string name;
  for (const auto& p : participants)
    if (p.guid.same_participant(e.participant) && !p.name.empty()) name = " '" + p.name + "'";
  return std::string(e.writer ? "writer " : "reader ") + e.guid.str() + " of participant" + name + " (" +
         vendor_name(e.guid.vendor_id()) + ")";
}

std::vector<std::string> endpoint_mismatches(std::string_view local_type, const EndpointQos& local, bool local_writer,
                                             const DiscoveredEndpoint& remote) {
  std::vector<std::string> out;
  if (remote.type_name != local_type) {
    // Different type names never match (and the bytes would not decode anyway).
    out.push_back("type: peer uses '" + remote.type_name + "', trustfly uses '" + std::string(local_type) + "'");
    return out;
  }
  for (auto& m : local_writer ? qos_mismatches(local, remote.qos) : qos_mismatches(remote.qos, local))
    out.push_back(std::move(m));
  return out;
}

std::string incompatible_qos_status_text(dds_entity_t endpoint, bool writer) {
  std::uint32_t total = 0;
  dds_qos_policy_id_t last = DDS_INVALID_QOS_POLICY_ID;
  if (writer) {
    dds_offered_incompatible_qos_status_t s{};
    if (dds_get_offered_incompatible_qos_status(endpoint, &s) != DDS_RETCODE_OK) return "";
    total = s.total_count;
    last = static_cast<dds_qos_policy_id_t>(s.last_policy_id);
  } else {
    dds_requested_incompatible_qos_status_t s{};
    if (dds_get_requested_incompatible_qos_status(endpoint, &s) != DDS_RETCODE_OK) return "";
    total = s.total_count;
    last = static_cast<dds_qos_policy_id_t>(s.last_policy_id);
  }
  if (total == 0) return "";
  return std::to_string(total) + " incompatible peer(s) so far, last policy: " + policy_name(last);
}

CompatibilityWatch::CompatibilityWatch(dds_entity_t participant) : participant_(participant) {
  dds_guid_t guid;
  check(dds_get_guid(participant, &guid), "reading participant GUID");
  own_guid_ = Guid::from(guid);
  participants_reader_ = Entity(check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                                      "creating DCPSParticipant reader"));
  auto make = [&](dds_entity_t topic, bool writers) {
    dds_listener_t* listener = dds_create_listener(this);
    if (writers) {
      dds_lset_data_available(listener, [](dds_entity_t reader, void* arg) {
        static_cast<CompatibilityWatch*>(arg)->on_endpoints(reader, true);
      });
    } else {
      dds_lset_data_available(listener, [](dds_entity_t reader, void* arg) {
        static_cast<CompatibilityWatch*>(arg)->on_endpoints(reader, false);
      });
    }
    const dds_entity_t reader = dds_create_reader(participant, topic, nullptr, listener);
    dds_delete_listener(listener);
    return Entity(check(reader, writers ? "creating DCPSPublication reader" : "creating DCPSSubscription reader"));
  };
  publications_reader_ = make(DDS_BUILTIN_TOPIC_DCPSPUBLICATION, true);
  subscriptions_reader_ = make(DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, false);
  // Endpoints discovered before the listener was set raise no data-available event.
  on_endpoints(publications_reader_.handle(), true);
  on_endpoints(subscriptions_reader_.handle(), false);
}

CompatibilityWatch::~CompatibilityWatch() {
  // Removing the listener waits for a running callback; only then may `this` go.
  if (publications_reader_) dds_set_listener(publications_reader_.handle(), nullptr);
  if (subscriptions_reader_) dds_set_listener(subscriptions_reader_.handle(), nullptr);
}

void CompatibilityWatch::add_local(dds_entity_t endpoint, std::string_view topic, std::string_view type, bool writer) {
  Local local{std::string(topic), std::string(type), writer};
  std::vector<DiscoveredEndpoint> remotes;
  {
    std::lock_guard lock(mutex_);
    locals_[endpoint] = local;
    for (const auto& [guid, remote] : remotes_)
      if (remote.topic_name == local.topic && remote.writer != writer) remotes.push_back(remote);
  }
  if (!remotes.empty()) check_pairs({{endpoint, local}}, remotes);
}

void CompatibilityWatch::remove_local(dds_entity_t endpoint) {
  std::lock_guard lock(mutex_);
  locals_.erase(endpoint);
}

std::vector<CompatibilityWarning> CompatibilityWatch::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

void CompatibilityWatch::on_endpoints(dds_entity_t builtin_reader, bool writers) {
  // Take everything new: alive endpoints are (re)recorded, gone ones forgotten.
  std::vector<DiscoveredEndpoint> fresh;
  std::vector<Guid> gone;
  constexpr std::uint32_t kBatch = 64;
  void* buffers[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  while (true) {
    const dds_return_t n = dds_take(builtin_reader, buffers, infos, kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(buffers[i]);
      const Guid guid = Guid::from(e->key);
      if (infos[i].instance_state != DDS_IST_ALIVE) {
        gone.push_back(guid);
        continue;
      }
      if (!infos[i].valid_data) continue;
      DiscoveredEndpoint d;
      d.guid = guid;
      d.participant = Guid::from(e->participant_key);
      d.writer = writers;
      d.topic_name = e->topic_name != nullptr ? e->topic_name : "";
      d.type_name = e->type_name != nullptr ? e->type_name : "";
      d.qos = EndpointQos::from(e->qos, writers);
      // Our own endpoints are checked by DDS at creation (same participant, same code).
      if (!d.participant.same_participant(own_guid_)) fresh.push_back(std::move(d));
    }
    dds_return_loan(builtin_reader, buffers, n);
    if (static_cast<std::uint32_t>(n) < kBatch) break;
  }
  std::vector<std::pair<dds_entity_t, Local>> locals;
  {
    std::lock_guard lock(mutex_);
    for (const auto& g : gone) remotes_.erase(g);
    for (const auto& d : fresh) remotes_[d.guid] = d;
    for (const auto& [handle, local] : locals_) locals.emplace_back(handle, local);
  }
  if (!fresh.empty() && !locals.empty()) check_pairs(locals, fresh);
}

void CompatibilityWatch::check_pairs(const std::vector<std::pair<dds_entity_t, Local>>& locals,
                                     const std::vector<DiscoveredEndpoint>& remotes) {
  std::vector<DiscoveredParticipant> participants;
  bool participants_read = false;
  for (const auto& [handle, local] : locals) {
    std::optional<EndpointQos> qos;
    for (const auto& remote : remotes) {
      if (remote.topic_name != local.topic || remote.writer == local.writer) continue;
      if (!qos) qos = local_qos(handle, local.writer);
      const auto mismatches = endpoint_mismatches(local.type, *qos, local.writer, remote);
      if (mismatches.empty()) continue;
      {
        std::lock_guard lock(mutex_);
        if (!warned_.insert({handle, remote.guid}).second) continue;
      }
      if (!participants_read) {
        participants_read = true;
        try {
          participants = read_participants(participants_reader_.handle());
        } catch (const DdsError&) {
          // Without names the warning still names the peer by GUID and vendor.
        }
      }
      CompatibilityWarning w;
      w.topic = local.topic;
      w.peer = describe_peer(remote, participants);
      for (const auto& m : mismatches) w.mismatch += (w.mismatch.empty() ? "" : "; ") + m;
      w.text = "topic '" + w.topic + "': " + w.peer + " can never match our " + (local.writer ? "writer" : "reader") +
               ": " + w.mismatch;
      const std::string status = incompatible_qos_status_text(handle, local.writer);
      if (!status.empty()) w.text += " (DDS: " + status + ")";
      spdlog::warn("{}", w.text);
      std::lock_guard lock(mutex_);
      warnings_.push_back(std::move(w));
    }
  }
}

}  // namespace tf::dds
