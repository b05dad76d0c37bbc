#pragma once
// Typed writer and reader over the idlc-generated C types, with QoS from the topic table.
//
// Threading: one thread per endpoint object (Cyclone itself is thread-safe; our wrappers
// keep no shared mutable state besides the handles).
#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "tf/dds/compatibility.hpp"
#include "tf/dds/entity.hpp"
#include "tf/dds/error.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dds/qos.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/dds/types.hpp"
#include "tf/dds/vehicle_scope.hpp"

namespace tf::dds {

/// A topic entity for a table row and a descriptor (typed or from a type name).
Entity create_topic(const Participant& participant, const TopicSpec& spec,
                    const dds_topic_descriptor_t* descriptor);

/// Checks that the descriptor's scoped type is the one the table says; throws otherwise.
void check_topic_type(const TopicSpec& spec, std::string_view scoped_type_name);

/// Blocks until `condition()` holds or the timeout passes, polling a waitset that fires
/// on the status changes in `status_mask` of `entity`. Returns whether it held.
template <class Condition>
bool wait_for_status(dds_entity_t participant, dds_entity_t entity, std::uint32_t status_mask,
                     std::chrono::nanoseconds timeout, Condition condition);

/// Status queries shared by writers and readers.
class EndpointBase {
 public:
  dds_entity_t handle() const noexcept { return endpoint_.handle(); }
  const TopicSpec& spec() const noexcept { return *spec_; }

  /// Warnings about peers on this topic that can never match this endpoint (another
  /// type, incompatible QoS), each also logged when found; empty without a watch.
  std::vector<CompatibilityWarning> compatibility_warnings() const;

 protected:
  EndpointBase(const Participant& participant, const TopicSpec& spec,
               const dds_topic_descriptor_t* descriptor)
      : participant_(participant.handle()), spec_(&spec),
        topic_(create_topic(participant, spec, descriptor)), watch_(participant.compatibility()) {}
  ~EndpointBase() {
    if (watch_ != nullptr && endpoint_) watch_->remove_local(endpoint_.handle());
  }
  EndpointBase(EndpointBase&&) noexcept = default;
  EndpointBase& operator=(EndpointBase&&) noexcept = default;
  /// Registers the created endpoint with the participant's compatibility watch.
  void watch_compatibility(bool writer) {
    if (watch_ != nullptr) watch_->add_local(handle(), spec_->name, spec_->type_name, writer);
  }
  std::string what(std::string_view action) const {
    return std::string(action) + " on topic '" + std::string(spec_->name) + "'";
  }

  dds_entity_t participant_;
  const TopicSpec* spec_;
  /// A reader's vehicle filter: Cyclone holds its address, so it is destroyed after the
  /// topic and the endpoint (declaration order).
  std::unique_ptr<ScopedFilter> scoped_;
  Entity topic_;     // destroyed after endpoint_ (declaration order)
  Entity endpoint_;
  CompatibilityWatch* watch_ = nullptr;
};

class RawWriterImpl;

template <class T>
class Writer : public EndpointBase {
 public:
  Writer(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides = {})
      : EndpointBase(participant, spec, TypeTraits<T>::descriptor()) {
    check_topic_type(spec, TypeTraits<T>::scoped_name);
    const Qos qos = make_qos(spec, overrides);
    endpoint_ = Entity(check(dds_create_writer(participant.handle(), topic_.handle(), qos.get(), nullptr),
                             what("creating writer")));
    watch_compatibility(true);
  }

  /// Publishes with the current time as source timestamp.
  void write(const T& sample) { check(dds_write(handle(), &sample), what("writing")); }
  /// Publishes with an explicit source timestamp (ns since the Unix epoch).
  void write(const T& sample, std::int64_t source_timestamp_ns) {
    check(dds_write_ts(handle(), &sample, source_timestamp_ns), what("writing"));
  }
  /// Publishes unless the writer would have to wait for acknowledgements (more
  /// unacknowledged data than Cyclone's WHC high-water mark, for longer than the QoS
  /// max_blocking): then nothing is written and it returns false. Other errors throw.
  /// With max_blocking 0 it never blocks (see tf/dds/receive_thread.hpp).
  bool try_write(const T& sample) {
    const dds_return_t rc = dds_write(handle(), &sample);
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    check(rc, what("writing"));
    return true;
  }
  /// try_write with an explicit source timestamp (ns since the Unix epoch).
  bool try_write_ts(const T& sample, std::int64_t source_timestamp_ns) {
    const dds_return_t rc = dds_write_ts(handle(), &sample, source_timestamp_ns);
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    check(rc, what("writing"));
    return true;
  }

  dds_publication_matched_status_t matched_status() const {
    dds_publication_matched_status_t s{};
    check(dds_get_publication_matched_status(handle(), &s), what("reading matched status"));
    return s;
  }
  dds_offered_deadline_missed_status_t deadline_missed_status() const {
    dds_offered_deadline_missed_status_t s{};
    check(dds_get_offered_deadline_missed_status(handle(), &s), what("reading deadline status"));
    return s;
  }
  dds_offered_incompatible_qos_status_t incompatible_qos_status() const {
    dds_offered_incompatible_qos_status_t s{};
    check(dds_get_offered_incompatible_qos_status(handle(), &s), what("reading QoS status"));
    return s;
  }
  dds_liveliness_lost_status_t liveliness_lost_status() const {
    dds_liveliness_lost_status_t s{};
    check(dds_get_liveliness_lost_status(handle(), &s), what("reading liveliness status"));
    return s;
  }

  /// Waits until every matched reader acknowledged what was written (reliable
  /// readers), at most `timeout`; false if some had not.
  bool wait_for_acks(std::chrono::nanoseconds timeout) const {
    return dds_wait_for_acks(handle(), timeout.count()) == DDS_RETCODE_OK;
  }

  /// Waits until at least `count` readers are matched.
  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return wait_for_status(participant_, handle(), DDS_PUBLICATION_MATCHED_STATUS, timeout,
                           [&] { return matched_status().current_count >= count; });
  }
};

template <class T>
class Reader : public EndpointBase {
 public:
  /// `filter` (optional): a Cyclone topic filter, set on this reader's own topic entity
  /// before the reader exists (Cyclone's rule); a sample it refuses never enters the
  /// reader's history. It runs on Cyclone's receive thread; its `arg` must outlive the
  /// reader. On a participant that serves one vehicle, a per-vehicle topic's reader
  /// first refuses other vehicles' samples (tf/dds/vehicle_scope.hpp), then applies it.
  Reader(const Participant& participant, const TopicSpec& spec, const QosOverrides& overrides = {},
         const dds_topic_filter* filter = nullptr)
      : EndpointBase(participant, spec, TypeTraits<T>::descriptor()) {
    check_topic_type(spec, TypeTraits<T>::scoped_name);
    if (participant.vehicle_scope() && is_per_vehicle(spec)) {
      scoped_ = std::make_unique<ScopedFilter>();
      scoped_->scope = participant.vehicle_scope();
      if (filter != nullptr) scoped_->inner = *filter;
      const dds_topic_filter scoped = scoped_filter_of<T>(*scoped_);
      check(dds_set_topic_filter_extended(topic_.handle(), &scoped), what("setting the vehicle filter"));
    } else if (filter != nullptr) {
      check(dds_set_topic_filter_extended(topic_.handle(), filter), what("setting topic filter"));
    }
    const Qos qos = make_reader_qos(spec, overrides);
    endpoint_ = Entity(check(dds_create_reader(participant.handle(), topic_.handle(), qos.get(), nullptr),
                             what("creating reader")));
    waitset_ = Entity(check(dds_create_waitset(participant.handle()), what("creating waitset")));
    condition_ = Entity(check(dds_create_readcondition(handle(), DDS_ANY_STATE), what("creating read condition")));
    check(dds_waitset_attach(waitset_.handle(), condition_.handle(), 0), what("attaching read condition"));
    watch_compatibility(false);
  }
  ~Reader() {
    // Stop callbacks before the callback holder goes away (dds_set_listener waits for a
    // running callback), and detach the condition before the waitset is deleted.
    if (callback_ && endpoint_) dds_set_listener(handle(), nullptr);
    if (waitset_ && condition_) dds_waitset_detach(waitset_.handle(), condition_.handle());
  }
  Reader(Reader&&) noexcept = default;

  /// Waits until a sample is available; false on timeout.
  bool wait(std::chrono::nanoseconds timeout) const {
    const dds_return_t rc = dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count());
    check(rc, what("waiting for data"));
    return rc > 0;
  }

  /// Calls `callback` on Cyclone's receive thread whenever data arrives (the lowest
  /// latency path: no thread wake-up). Keep the callback short; it usually takes the
  /// samples. Replaces a previous callback; an empty function removes it.
  void on_data_available(std::function<void()> callback) {
    if (!callback) {
      check(dds_set_listener(handle(), nullptr), what("removing listener"));
      callback_.reset();
      return;
    }
    auto holder = std::make_unique<std::function<void()>>(std::move(callback));
    dds_listener_t* listener = dds_create_listener(holder.get());
    dds_lset_data_available(listener, [](dds_entity_t, void* arg) {
      (*static_cast<std::function<void()>*>(arg))();
    });
    const dds_return_t rc = dds_set_listener(handle(), listener);
    dds_delete_listener(listener);
    check(rc, what("setting data-available listener"));
    callback_ = std::move(holder);
  }

  /// Takes up to max_samples samples, calling f(const T&, const dds_sample_info_t&) for
  /// each valid one. The reference is valid during the call only (loaned memory).
  template <class F>
  std::size_t take_each(F&& f, std::uint32_t max_samples = 64) {
    constexpr std::uint32_t kBatch = 64;
    void* buffers[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    std::size_t delivered = 0;
    while (max_samples > 0) {
      const std::uint32_t want = max_samples < kBatch ? max_samples : kBatch;
      const dds_return_t n = check(dds_take(handle(), buffers, infos, want, want), what("taking"));
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          f(*static_cast<const T*>(buffers[i]), infos[i]);
          ++delivered;
        }
      }
      if (n > 0) dds_return_loan(handle(), buffers, n);
      if (static_cast<std::uint32_t>(n) < want) break;
      max_samples -= static_cast<std::uint32_t>(n);
    }
    return delivered;
  }

  /// Takes everything available and returns the newest valid sample (flat types only:
  /// types with sequences or strings need take_each and a deep copy).
  std::optional<T> take_latest() {
    static_assert(std::is_trivially_copyable_v<T>);
    std::optional<T> latest;
    take_each([&](const T& sample, const dds_sample_info_t&) { latest = sample; }, 1u << 20);
    return latest;
  }

  dds_subscription_matched_status_t matched_status() const {
    dds_subscription_matched_status_t s{};
    check(dds_get_subscription_matched_status(handle(), &s), what("reading matched status"));
    return s;
  }
  dds_requested_deadline_missed_status_t deadline_missed_status() const {
    dds_requested_deadline_missed_status_t s{};
    check(dds_get_requested_deadline_missed_status(handle(), &s), what("reading deadline status"));
    return s;
  }
  dds_requested_incompatible_qos_status_t incompatible_qos_status() const {
    dds_requested_incompatible_qos_status_t s{};
    check(dds_get_requested_incompatible_qos_status(handle(), &s), what("reading QoS status"));
    return s;
  }
  dds_liveliness_changed_status_t liveliness_changed_status() const {
    dds_liveliness_changed_status_t s{};
    check(dds_get_liveliness_changed_status(handle(), &s), what("reading liveliness status"));
    return s;
  }
  dds_sample_lost_status_t sample_lost_status() const {
    dds_sample_lost_status_t s{};
    check(dds_get_sample_lost_status(handle(), &s), what("reading sample-lost status"));
    return s;
  }

  /// Samples of other vehicles this reader refused (0 unless vehicle scoped).
  std::uint64_t foreign_vehicle_samples_dropped() const noexcept {
    return scoped_ ? scoped_->foreign_dropped.load(std::memory_order_relaxed) : 0;
  }

  bool wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return wait_for_status(participant_, handle(), DDS_SUBSCRIPTION_MATCHED_STATUS, timeout,
                           [&] { return matched_status().current_count >= count; });
  }

 private:
  Entity waitset_;
  Entity condition_;
  std::unique_ptr<std::function<void()>> callback_;
};

template <class Condition>
bool wait_for_status(dds_entity_t participant, dds_entity_t entity, std::uint32_t status_mask,
                     std::chrono::nanoseconds timeout, Condition condition) {
  if (condition()) return true;
  Entity waitset(check(dds_create_waitset(participant), "creating status waitset"));
  std::uint32_t previous_mask = 0;
  check(dds_get_status_mask(entity, &previous_mask), "reading status mask");
  check(dds_set_status_mask(entity, previous_mask | status_mask), "setting status mask");
  check(dds_waitset_attach(waitset.handle(), entity, 0), "attaching entity to waitset");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool held = condition();
  while (!held) {
    const auto remaining = deadline - std::chrono::steady_clock::now();
    if (remaining <= std::chrono::nanoseconds::zero()) break;
    // Reading the status (in condition) resets the trigger; wake at least every 50 ms
    // in case a change slipped between the check and the wait.
    const auto slice = std::min<std::chrono::nanoseconds>(remaining, std::chrono::milliseconds(50));
    check(dds_waitset_wait(waitset.handle(), nullptr, 0, slice.count()), "waiting for status");
    held = condition();
  }
  dds_waitset_detach(waitset.handle(), entity);
  return held;
}

}  // namespace tf::dds
