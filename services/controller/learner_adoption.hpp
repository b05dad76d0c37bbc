#pragma once
// Which trustfly-learner the controller listens to: the participant that announces
// itself on the heartbeat topic as service "learner" of our vehicle (state starting,
// ready or running). The first one heard is adopted; its snapshot writers are the only
// genuine ones (SnapshotReceiver::adopt). Another participant claiming to be the learner
// meanwhile is counted and ignored. The adopted learner is given up when it says it
// stops (stopping, finished, failed) or has been silent for longer than the heartbeat's
// liveliness lease; the next one to announce itself is then adopted (a learner restarted
// by its supervisor is a new participant).
//
// This tells a stray or second learner from the adopted one; it cannot tell a forger
// from a learner, since anyone on an unauthenticated domain can send a heartbeat
// (docs/trust.md).
//
// The heartbeat reader keeps only learner heartbeats of our vehicle (a topic filter on
// Cyclone's receive thread): heartbeats of other services, vehicles or invented service
// names never become instances in its history, however many an attacker sends.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "tf/dds/discovery.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::controller {

class LearnerAdoption {
 public:
  using Clock = std::chrono::steady_clock;

  LearnerAdoption(const dds::Participant& participant, std::uint32_t vehicle_id);
  LearnerAdoption(const LearnerAdoption&) = delete;
  LearnerAdoption& operator=(const LearnerAdoption&) = delete;

  /// Takes the learner heartbeats that arrived; true when the adopted learner changed.
  bool poll(Clock::time_point now = Clock::now());

  /// The adopted learner's participant; empty before the first announcement and after
  /// it stopped.
  const std::optional<dds::Guid>& learner() const { return learner_; }
  /// Announcements of other participants while a learner was adopted.
  std::uint64_t foreign_claims() const { return foreign_claims_; }

  /// The learner is alive: the adopted one was heard within the heartbeat's lease, or
  /// it finished less than a lease ago (the weights it last published are still its
  /// own). This follows the adopted learner only: writers of other participants on the
  /// learner's topics, alive or not, do not count (a forger's snapshot writer must not
  /// make a dead learner look alive, nor keep a synchronous controller waiting for it).
  bool learner_alive(Clock::time_point now = Clock::now()) const;
  /// A learner was adopted at some point (before that, none can be lost).
  bool ever_adopted() const { return ever_adopted_; }

  dds::Reader<trustfly_ServiceHeartbeat>& reader() { return reader_; }

 private:
  static bool accepts(const void* sample, void* self);
  dds_topic_filter learner_filter();
  std::optional<dds::Guid> participant_of(dds_instance_handle_t writer);

  std::uint32_t vehicle_id_;  // read by the filter: declared before the reader
  std::chrono::nanoseconds lease_;
  dds_topic_filter filter_;
  dds::Reader<trustfly_ServiceHeartbeat> reader_;
  std::optional<dds::Guid> learner_;
  Clock::time_point last_heard_{};
  std::optional<Clock::time_point> finished_at_;  // the adopted learner said FINISHED
  bool ever_adopted_ = false;
  std::uint64_t foreign_claims_ = 0;
  // The heartbeat writer last looked up (one lookup per writer, not per heartbeat).
  dds_instance_handle_t cached_writer_ = 0;
  std::optional<dds::Guid> cached_participant_;
};

}  // namespace tf::controller
