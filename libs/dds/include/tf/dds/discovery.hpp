#pragma once
// What is on a DDS domain, from the built-in topics (DCPSParticipant, DCPSPublication,
// DCPSSubscription): participants with their vendor, endpoints with topic, type and QoS.
// Foreign participants (other DDS vendors) appear like our own.
#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tf/dds/entity.hpp"
#include "tf/dds/participant.hpp"

namespace tf::dds {

struct Guid {
  std::array<std::uint8_t, 16> bytes{};

  static Guid from(const dds_guid_t& g);
  /// RTPS puts the vendor id in the first two bytes of the GUID prefix (RTPS 2.3, 9.3.1.5:
  /// "the first two bytes ... shall be the vendorId"); all common vendors follow it.
  std::uint16_t vendor_id() const noexcept { return static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]); }
  /// The 12-byte prefix identifies the participant; the last 4 the entity in it.
  bool same_participant(const Guid& other) const noexcept;
  /// "0110ab12:34567890:abcdef01:000001c1" (prefix in three words, then the entity id).
  std::string str() const;
  friend bool operator==(const Guid&, const Guid&) = default;
  friend auto operator<=>(const Guid&, const Guid&) = default;
};

/// "Eclipse Cyclone DDS", "eProsima Fast DDS", ... or "unknown vendor 0x0123".
std::string vendor_name(std::uint16_t vendor_id);

/// The QoS policies that decide whether a reader and a writer match (DDS 1.4, 2.2.3:
/// the "requested/offered" RxO rules), with DDS defaults filled in where absent.
struct EndpointQos {
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  dds_history_kind_t history = DDS_HISTORY_KEEP_LAST;
  std::int32_t history_depth = 1;
  dds_duration_t deadline_ns = DDS_INFINITY;
  dds_liveliness_kind_t liveliness = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t liveliness_lease_ns = DDS_INFINITY;
  dds_destination_order_kind_t destination_order = DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP;
  dds_ownership_kind_t ownership = DDS_OWNERSHIP_SHARED;
  /// Writer: the one it uses (first entry). Reader: every one it accepts. XCDR1 default.
  std::vector<dds_data_representation_id_t> data_representation{DDS_DATA_REPRESENTATION_XCDR1};

  /// The QoS from a (possibly partial) dds_qos_t; `writer` picks the DDS default
  /// reliability (reliable for writers, best effort for readers).
  static EndpointQos from(const dds_qos_t* qos, bool writer);
  /// "reliable, transient-local, keep-last 4, deadline 10 ms, ..." for logs.
  std::string str() const;
};

/// Why a writer offering `offered` does not match a reader requesting `requested`; one
/// entry per failing policy ("reliability: offered best-effort, requested reliable").
/// Empty when they are compatible.
std::vector<std::string> qos_mismatches(const EndpointQos& offered, const EndpointQos& requested);

struct DiscoveredParticipant {
  Guid guid;
  std::string name;  ///< entity name if the participant sent one (Fast DDS does), else ""
};

struct DiscoveredEndpoint {
  Guid guid;
  Guid participant;
  bool writer = false;
  std::string topic_name;
  std::string type_name;
  EndpointQos qos;
};

/// Built-in topic readers on a participant. They keep what was discovered (the built-in
/// topics are transient-local), so read() returns everything known so far.
class BuiltinTopics {
 public:
  explicit BuiltinTopics(const Participant& participant);
  explicit BuiltinTopics(dds_entity_t participant);

  std::vector<DiscoveredParticipant> participants() const;
  std::vector<DiscoveredEndpoint> publications() const;
  std::vector<DiscoveredEndpoint> subscriptions() const;

 private:
  Entity participants_;
  Entity publications_;
  Entity subscriptions_;
};

/// Participants read from a DCPSParticipant reader (read, not taken).
std::vector<DiscoveredParticipant> read_participants(dds_entity_t builtin_reader);
/// Endpoints read from a DCPSPublication/DCPSSubscription reader (read, not taken).
std::vector<DiscoveredEndpoint> read_endpoints(dds_entity_t builtin_reader, bool writers, bool take);

}  // namespace tf::dds
