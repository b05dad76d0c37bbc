#include "tf/dds/discovery.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "tf/dds/error.hpp"

namespace tf::dds {
namespace {

std::string format_duration_ns(dds_duration_t d) {
  if (d == DDS_INFINITY) return "inf";
  char buffer[32];
  if (d % DDS_NSECS_IN_SEC == 0) {
    std::snprintf(buffer, sizeof buffer, "%lld s", static_cast<long long>(d / DDS_NSECS_IN_SEC));
  } else {
    std::snprintf(buffer, sizeof buffer, "%.6g ms", static_cast<double>(d) / 1e6);
  }
  return buffer;
}

const char* reliability_name(dds_reliability_kind_t k) {
  return k == DDS_RELIABILITY_RELIABLE ? "reliable" : "best-effort";
}
const char* durability_name(dds_durability_kind_t k) {
  switch (k) {
    case DDS_DURABILITY_VOLATILE: return "volatile";
    case DDS_DURABILITY_TRANSIENT_LOCAL: return "transient-local";
    case DDS_DURABILITY_TRANSIENT: return "transient";
    case DDS_DURABILITY_PERSISTENT: return "persistent";
  }
  return "?";
}
const char* liveliness_name(dds_liveliness_kind_t k) {
  switch (k) {
    case DDS_LIVELINESS_AUTOMATIC: return "automatic";
    case DDS_LIVELINESS_MANUAL_BY_PARTICIPANT: return "manual-by-participant";
    case DDS_LIVELINESS_MANUAL_BY_TOPIC: return "manual-by-topic";
  }
  return "?";
}
const char* order_name(dds_destination_order_kind_t k) {
  return k == DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP ? "by-source-timestamp" : "by-reception-timestamp";
}
std::string representation_name(dds_data_representation_id_t r) {
  if (r == DDS_DATA_REPRESENTATION_XCDR1) return "XCDR1";
  if (r == DDS_DATA_REPRESENTATION_XCDR2) return "XCDR2";
  if (r == DDS_DATA_REPRESENTATION_XML) return "XML";
  return "representation " + std::to_string(r);
}

}  // namespace

Guid Guid::from(const dds_guid_t& g) {
  Guid out;
  std::memcpy(out.bytes.data(), g.v, out.bytes.size());
  return out;
}

bool Guid::same_participant(const Guid& other) const noexcept {
  return std::equal(bytes.begin(), bytes.begin() + 12, other.bytes.begin());
}

std::string Guid::str() const {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x",
                bytes[0], bytes[1], bytes[2], bytes[3], bytes[4], bytes[5], bytes[6], bytes[7], bytes[8], bytes[9],
                bytes[10], bytes[11], bytes[12], bytes[13], bytes[14], bytes[15]);
  return buffer;
}

std::string vendor_name(std::uint16_t id) {
  // OMG's RTPS vendor id registry (the entries one meets in practice).
  switch (id) {
    case 0x0101: return "RTI Connext DDS";
    case 0x0102: return "ADLINK OpenSplice DDS";
    case 0x0103: return "OCI OpenDDS";
    case 0x0106: return "Twin Oaks CoreDX DDS";
    case 0x010a: return "RTI Connext DDS Micro";
    case 0x010f: return "eProsima Fast DDS";
    case 0x0110: return "Eclipse Cyclone DDS";
    case 0x0111: return "GurumNetworks GurumDDS";
    case 0x0112: return "RustDDS";
    default: break;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "unknown vendor 0x%04x", id);
  return buffer;
}

EndpointQos EndpointQos::from(const dds_qos_t* qos, bool writer) {
  EndpointQos q;
  q.reliability = writer ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT;
  if (qos == nullptr) return q;
  dds_duration_t blocking = 0;
  dds_reliability_kind_t reliability{};
  if (dds_qget_reliability(qos, &reliability, &blocking)) q.reliability = reliability;
  dds_durability_kind_t durability{};
  if (dds_qget_durability(qos, &durability)) q.durability = durability;
  dds_history_kind_t history{};
  std::int32_t depth = 0;
  if (dds_qget_history(qos, &history, &depth)) {
    q.history = history;
    q.history_depth = depth;
  }
  dds_duration_t deadline = 0;
  if (dds_qget_deadline(qos, &deadline)) q.deadline_ns = deadline;
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
  if (dds_qget_liveliness(qos, &liveliness, &lease)) {
    q.liveliness = liveliness;
    q.liveliness_lease_ns = lease;
  }
  dds_destination_order_kind_t order{};
  if (dds_qget_destination_order(qos, &order)) q.destination_order = order;
  dds_ownership_kind_t ownership{};
  if (dds_qget_ownership(qos, &ownership)) q.ownership = ownership;
  std::uint32_t n = 0;
  dds_data_representation_id_t* values = nullptr;
  if (dds_qget_data_representation(qos, &n, &values) && n > 0 && values != nullptr) {
    q.data_representation.assign(values, values + n);
  }
  dds_free(values);
  return q;
}

std::string EndpointQos::str() const {
  std::string s = std::string(reliability_name(reliability)) + ", " + durability_name(durability) + ", ";
  s += history == DDS_HISTORY_KEEP_ALL ? "keep-all" : "keep-last " + std::to_string(history_depth);
  s += ", deadline " + format_duration_ns(deadline_ns);
  s += ", liveliness " + std::string(liveliness_name(liveliness)) + " " + format_duration_ns(liveliness_lease_ns);
  s += ", " + std::string(order_name(destination_order));
  if (ownership == DDS_OWNERSHIP_EXCLUSIVE) s += ", exclusive";
  s += ",";
  for (auto r : data_representation) s += " " + representation_name(r);
  return s;
}

std::vector<std::string> qos_mismatches(const EndpointQos& offered, const EndpointQos& requested) {
  // DDS 1.4 table 2.2.3: the offered value must be at least as strong as the requested
  // one (reliability, durability, liveliness kind, destination order), at least as
  // frequent (deadline, liveliness lease), and the ownership kinds equal.
  std::vector<std::string> out;
  auto add = [&](const std::string& policy, const std::string& o, const std::string& r) {
    out.push_back(policy + ": offered " + o + ", requested " + r);
  };
  if (offered.reliability < requested.reliability)
    add("reliability", reliability_name(offered.reliability), reliability_name(requested.reliability));
  if (offered.durability < requested.durability)
    add("durability", durability_name(offered.durability), durability_name(requested.durability));
  if (offered.deadline_ns > requested.deadline_ns)
    add("deadline", format_duration_ns(offered.deadline_ns), format_duration_ns(requested.deadline_ns));
  if (offered.liveliness < requested.liveliness)
    add("liveliness kind", liveliness_name(offered.liveliness), liveliness_name(requested.liveliness));
  if (offered.liveliness_lease_ns > requested.liveliness_lease_ns)
    add("liveliness lease", format_duration_ns(offered.liveliness_lease_ns),
        format_duration_ns(requested.liveliness_lease_ns));
  if (offered.destination_order < requested.destination_order)
    add("destination order", order_name(offered.destination_order), order_name(requested.destination_order));
  if (offered.ownership != requested.ownership)
    add("ownership", offered.ownership == DDS_OWNERSHIP_SHARED ? "shared" : "exclusive",
        requested.ownership == DDS_OWNERSHIP_SHARED ? "shared" : "exclusive");
  const dds_data_representation_id_t written = offered.data_representation.empty()
                                                   ? dds_data_representation_id_t{DDS_DATA_REPRESENTATION_XCDR1}
                                                   : offered.data_representation.front();
  const auto& accepted = requested.data_representation;
  if (!accepted.empty() && std::find(accepted.begin(), accepted.end(), written) == accepted.end()) {
    std::string list;
    for (auto r : accepted) list += (list.empty() ? "" : "/") + representation_name(r);
    add("data representation", representation_name(written), list);
  }
  return out;
}

BuiltinTopics::BuiltinTopics(const Participant& participant) : BuiltinTopics(participant.handle()) {}

BuiltinTopics::BuiltinTopics(dds_entity_t participant)
    : participants_(check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                          "creating DCPSParticipant reader")),
      publications_(check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                          "creating DCPSPublication reader")),
      subscriptions_(check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
                           "creating DCPSSubscription reader")) {}

std::vector<DiscoveredParticipant> BuiltinTopics::participants() const {
  return read_participants(participants_.handle());
}

std::vector<DiscoveredParticipant> read_participants(dds_entity_t reader) {
  std::vector<DiscoveredParticipant> out;
  constexpr std::uint32_t kBatch = 1024;
  std::vector<void*> buffer_list(kBatch, nullptr);
  std::vector<dds_sample_info_t> info_list(kBatch);
  void** buffers = buffer_list.data();
  dds_sample_info_t* infos = info_list.data();
  // Read (not take) the alive instances: every participant known now.
  const dds_return_t n = check(dds_read_mask(reader, buffers, infos, kBatch, kBatch,
                                             DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE),
                               "reading DCPSParticipant");
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(buffers[i]);
    DiscoveredParticipant d;
    d.guid = Guid::from(p->key);
    char* name = nullptr;
    if (p->qos != nullptr && dds_qget_entity_name(p->qos, &name) && name != nullptr) d.name = name;
    dds_free(name);
    out.push_back(std::move(d));
  }
  if (n > 0) dds_return_loan(reader, buffers, n);
  return out;
}

std::vector<DiscoveredEndpoint> read_endpoints(dds_entity_t reader, bool writers, bool take) {
  std::vector<DiscoveredEndpoint> out;
  // Reading (not taking) returns everything at once, so the batch bounds what one call
  // can list: far more endpoints than a trustfly domain has.
  constexpr std::uint32_t kBatch = 1024;
  std::vector<void*> buffer_list(kBatch, nullptr);
  std::vector<dds_sample_info_t> info_list(kBatch);
  void** buffers = buffer_list.data();
  dds_sample_info_t* infos = info_list.data();
  const std::uint32_t mask = DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE;
  while (true) {
    const dds_return_t n = take ? dds_take_mask(reader, buffers, infos, kBatch, kBatch, mask)
                                : dds_read_mask(reader, buffers, infos, kBatch, kBatch, mask);
    check(n, writers ? "reading DCPSPublication" : "reading DCPSSubscription");
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(buffers[i]);
      DiscoveredEndpoint d;
      d.guid = Guid::from(e->key);
      d.participant = Guid::from(e->participant_key);
      d.writer = writers;
      d.topic_name = e->topic_name != nullptr ? e->topic_name : "";
      d.type_name = e->type_name != nullptr ? e->type_name : "";
      d.qos = EndpointQos::from(e->qos, writers);
      out.push_back(std::move(d));
    }
    if (n > 0) dds_return_loan(reader, buffers, n);
    // read() without a condition returns the same samples again: one batch is all of
    // them when fewer than kBatch came back; take() drains batch by batch.
    if (!take || static_cast<std::uint32_t>(n) < kBatch) break;
  }
  return out;
}

std::vector<DiscoveredEndpoint> BuiltinTopics::publications() const {
  return read_endpoints(publications_.handle(), true, false);
}
std::vector<DiscoveredEndpoint> BuiltinTopics::subscriptions() const {
  return read_endpoints(subscriptions_.handle(), false, false);
}

}  // namespace tf::dds
