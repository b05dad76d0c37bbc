#include "tf/service/peer_waits.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "tf/dds/matched.hpp"
#include "tf/service/service_runtime.hpp"

namespace tf::service {
namespace {
using Clock = std::chrono::steady_clock;
std::string topic_of(const dds::EndpointBase& e) { return std::string(e.spec().name); }
}  // namespace

void wait_for_peer_reader(const dds::EndpointBase& writer, const dds::EndpointBase& peer_reader,
                          std::chrono::nanoseconds timeout, const std::string& who) {
  const auto give_up = Clock::now() + timeout;
  while (!dds::includes_all(dds::matched_participants(writer.handle()),
                            dds::matched_participants(peer_reader.handle()))) {
    if (Clock::now() >= give_up)
      throw std::runtime_error(who + "'s reader of '" + topic_of(writer) + "' did not appear within the peer timeout");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void wait_for_recorders(const dds::Participant& participant, const std::vector<std::string>& services,
                        const std::vector<const dds::EndpointBase*>& writers, std::chrono::nanoseconds timeout) {
  if (services.empty()) return;
  dds::QosOverrides keep_all;
  keep_all.history_depth = 0;
  keep_all.deadline = std::chrono::nanoseconds(0);
  dds::Reader<trustfly_ServiceHeartbeat> beats(participant, dds::topic_spec("heartbeat"), keep_all);
  std::map<std::string, std::vector<dds_guid_t>> heard;  // service -> its participants
  const auto give_up = Clock::now() + timeout;
  for (;;) {
    beats.take_each([&](const trustfly_ServiceHeartbeat& beat, const dds_sample_info_t& info) {
      const std::string name = beat.service_name;
      if (std::find(services.begin(), services.end(), name) == services.end()) return;
      if (beat.state == trustfly_SERVICE_STATE_FINISHED || beat.state == trustfly_SERVICE_STATE_FAILED) return;
      if (const auto guid = dds::publishing_participant(beats.handle(), info.publication_handle))
        if (!dds::includes_all(heard[name], {*guid})) heard[name].push_back(*guid);
    });
    std::string missing;
    for (const auto& name : services) {
      const auto& who = heard[name];
      if (who.empty()) {
        missing = "no heartbeat of '" + name + "'";
        break;
      }
      for (const auto* w : writers) {
        if (!dds::includes_all(dds::matched_participants(w->handle()), who)) {
          missing = "'" + name + "' does not read '" + topic_of(*w) + "'";
          break;
        }
      }
      if (!missing.empty()) break;
    }
    if (missing.empty()) return;
    if (Clock::now() >= give_up) throw std::runtime_error("--wait-for-recorders: " + missing + " within the peer timeout");
    beats.wait(std::chrono::milliseconds(5));
  }
}

void wait_for_ready(const dds::Participant& participant, const std::string& service, std::uint32_t vehicle_id,
                    std::chrono::nanoseconds timeout) {
  dds::Reader<trustfly_ServiceHeartbeat> heartbeats(participant, dds::topic_spec("heartbeat"));
  bool ready = false;
  const auto give_up = Clock::now() + timeout;
  while (!ready) {
    if (stop_requested()) throw std::runtime_error("stopped by signal");
    if (Clock::now() > give_up)
      throw std::runtime_error("no READY heartbeat of the " + service + " within the peer timeout");
    heartbeats.wait(std::chrono::milliseconds(50));
    heartbeats.take_each([&](const trustfly_ServiceHeartbeat& h, const dds_sample_info_t&) {
      ready = ready || (std::string_view(h.service_name) == service && h.vehicle_id == vehicle_id &&
                        (h.state == trustfly_SERVICE_STATE_READY || h.state == trustfly_SERVICE_STATE_RUNNING));
    });
  }
}

}  // namespace tf::service
