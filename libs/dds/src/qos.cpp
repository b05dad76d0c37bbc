#include "tf/dds/qos.hpp"

#include <utility>

namespace tf::dds {

Qos::Qos() : qos_(dds_create_qos()) {}
Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}
Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_ != nullptr) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}

Qos make_qos(const TopicSpec& spec, const QosOverrides& overrides) {
  Qos qos;
  dds_qos_t* q = qos.get();
  if (spec.reliability == Reliability::kReliable) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, overrides.max_blocking.count());
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  const std::int32_t late_joiner_depth = overrides.late_joiner_depth.value_or(0);
  const bool transient_local = spec.durability == Durability::kTransientLocal || late_joiner_depth > 0;
  dds_qset_durability(q, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  const std::int32_t depth = overrides.history_depth.value_or(spec.history_depth);
  if (depth == 0) {
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  }
  // Transient-local history served to late joiners must match the keep-last depth.
  // (Cyclone keeps that many acknowledged samples per instance; with keep-all and no
  // durability-service depth it would keep every sample of the run.)
  const std::int32_t served = late_joiner_depth > 0 ? late_joiner_depth : depth;
  if (transient_local && served > 0) {
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, served, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  const auto deadline = overrides.deadline.value_or(spec.deadline);
  dds_qset_deadline(q, deadline.count() > 0 ? deadline.count() : DDS_INFINITY);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC,
                      spec.liveliness_lease.count() > 0 ? spec.liveliness_lease.count()
                                                        : DDS_INFINITY);
  // Source timestamps order samples by when the writer produced them; topics written by
  // other vendors' programs keep the default (see TopicSpec::destination_order).
  const DestinationOrder order = overrides.destination_order.value_or(spec.destination_order);
  dds_qset_destination_order(q, order == DestinationOrder::kBySourceTimestamp
                                    ? DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP
                                    : DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  return qos;
}

Qos make_reader_qos(const TopicSpec& spec, const QosOverrides& overrides) {
  QosOverrides reader = overrides;
  if (!reader.destination_order) reader.destination_order = DestinationOrder::kByReceptionTimestamp;
  return make_qos(spec, reader);
}

}  // namespace tf::dds
