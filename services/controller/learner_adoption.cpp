#include "learner_adoption.hpp"

#include <spdlog/spdlog.h>

#include <cstring>

#include "tf/dds/matched.hpp"

namespace tf::controller {
namespace {

constexpr const char* kLearnerService = "learner";

dds::QosOverrides heartbeat_reader_qos() {
  dds::QosOverrides qos;
  // By reception, as every reader of ours (dds::make_reader_qos): a heartbeat stamped in
  // the future must not make the learner's own ones "older".
  // The genuine learner and a forger write the same instance (vehicle, "learner"): a few
  // samples of history, so that neither's heartbeat replaces the other's before it is
  // taken (the filter keeps the history to this one instance per vehicle).
  qos.history_depth = 8;
  return qos;
}

bool announces_running(trustfly_ServiceState state) {
  return state == trustfly_SERVICE_STATE_STARTING || state == trustfly_SERVICE_STATE_READY ||
         state == trustfly_SERVICE_STATE_RUNNING;
}

}  // namespace

dds_topic_filter LearnerAdoption::learner_filter() {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
  filter.f.sample_arg = &LearnerAdoption::accepts;
  filter.arg = this;
  return filter;
}

LearnerAdoption::LearnerAdoption(const dds::Participant& participant, std::uint32_t vehicle_id)
    : vehicle_id_(vehicle_id),
      lease_(dds::topic_spec("heartbeat").liveliness_lease),
      filter_(learner_filter()),
      reader_(participant, dds::topic_spec("heartbeat"), heartbeat_reader_qos(), &filter_) {}

bool LearnerAdoption::accepts(const void* sample, void* arg) {
  const auto& h = *static_cast<const trustfly_ServiceHeartbeat*>(sample);
  const auto* self = static_cast<const LearnerAdoption*>(arg);
  return h.vehicle_id == self->vehicle_id_ && std::strcmp(h.service_name, kLearnerService) == 0;
}

std::optional<dds::Guid> LearnerAdoption::participant_of(dds_instance_handle_t writer) {
  if (writer != cached_writer_) {
    const auto owner = dds::publishing_participant(reader_.handle(), writer);
    cached_writer_ = writer;
    cached_participant_.reset();
    if (owner) cached_participant_ = dds::Guid::from(*owner);
  }
  return cached_participant_;
}

bool LearnerAdoption::poll(Clock::time_point now) {
  bool changed = false;
  reader_.take_each([&](const trustfly_ServiceHeartbeat& h, const dds_sample_info_t& info) {
    const std::optional<dds::Guid> from = participant_of(info.publication_handle);
    if (!from) return;  // its writer is gone already
    const bool running = announces_running(h.state);
    if (learner_ && learner_->same_participant(*from)) {
      if (running) {
        last_heard_ = now;
      } else {
        spdlog::info("the learner ({}) stopped (state {}): the next learner to announce itself is adopted",
                     learner_->str(), static_cast<int>(h.state));
        if (h.state == trustfly_SERVICE_STATE_FINISHED) finished_at_ = now;
        learner_.reset();
        changed = true;
      }
      return;
    }
    if (!running) return;
    if (learner_ && now - last_heard_ <= lease_) {
      if (foreign_claims_++ == 0)
        spdlog::warn("participant {} also announces itself as the learner; ignored while {} is heard",
                     from->str(), learner_->str());
      return;
    }
    if (learner_) spdlog::warn("the learner ({}) has been silent for over the heartbeat lease", learner_->str());
    spdlog::info("adopted the learner of participant {} (pid {})", from->str(), h.pid);
    learner_ = *from;
    last_heard_ = now;
    finished_at_.reset();
    ever_adopted_ = true;
    changed = true;
  });
  return changed;
}

bool LearnerAdoption::learner_alive(Clock::time_point now) const {
  if (learner_) return now - last_heard_ <= lease_;
  return finished_at_ && now - *finished_at_ <= lease_;
}

}  // namespace tf::controller
