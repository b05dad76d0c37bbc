// A hostile participant on a trustfly domain, started by tests/hostile (and bench/hostile):
// a program of ours, with our IDL, that attacks the controller's learner inputs while a
// run flies. For every genuine snapshot of the learner it sees, it sends
//   oversize   the same header with 2 million weights and the version + 1 (rate-capped:
//              each is 16 MB on the wire),
//   negated    the same snapshot with the version + 1000 and every weight negated (same
//              fingerprint, same norm), stamped an hour in the future,
//   stale      the same snapshot with an older version,
// and twice a second, on the heartbeat topic,
//   claim      a well-formed heartbeat of service "learner" for the vehicle (a forger),
//   huge       a heartbeat whose detail string is 10,000 characters (the bound is 127),
//   open       a heartbeat whose detail string has no terminating NUL,
//   enum       a heartbeat whose state is 1000 (the enum has 6 values),
// and every 2 s a burst, as fast as a local writer goes, of negated snapshots and of
// heartbeats of invented services (new instances each). It writes what it sent, and the
// measured burst rate, to --report ("name count" lines) after waiting for every reader
// to acknowledge it.
#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "loose_types.h"
#include "tf/dds/discovery.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/matched.hpp"
#include "trustfly.h"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using tf::dds::Guid;

constexpr std::uint32_t kOversizeWeights = 2'000'000;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A deep copy of a snapshot (the loaned sample's weights live only during the take).
struct Snapshot {
  trustfly_EsnWeightSnapshot header{};
  std::vector<double> weights;
  trustfly_EsnWeightSnapshot message(const std::vector<double>& w) const {
    trustfly_EsnWeightSnapshot m = header;
    m.readout_weights_rowmajor._buffer = const_cast<double*>(w.data());
    m.readout_weights_rowmajor._length = m.readout_weights_rowmajor._maximum = static_cast<std::uint32_t>(w.size());
    m.readout_weights_rowmajor._release = false;
    return m;
  }
};

// Our heartbeat type's layout under our type name, without type information (so that
// Cyclone matches it by name), for the samples our IDL cannot express.
class LooseHeartbeatWriter {
 public:
  explicit LooseHeartbeatWriter(const tf::dds::Participant& participant)
      : descriptor_{hostile_LooseHeartbeat_desc.m_size,
                    hostile_LooseHeartbeat_desc.m_align,
                    hostile_LooseHeartbeat_desc.m_flagset & ~DDS_TOPIC_XTYPES_METADATA,
                    hostile_LooseHeartbeat_desc.m_nkeys,
                    "trustfly::ServiceHeartbeat",
                    hostile_LooseHeartbeat_desc.m_keys,
                    hostile_LooseHeartbeat_desc.m_nops,
                    hostile_LooseHeartbeat_desc.m_ops,
                    hostile_LooseHeartbeat_desc.m_meta,
                    {nullptr, 0},
                    {nullptr, 0},
                    hostile_LooseHeartbeat_desc.restrict_data_representation} {
    const auto& spec = tf::dds::topic_spec("heartbeat");
    const std::string name(spec.name);
    topic_ = tf::dds::Entity(tf::dds::check(dds_create_topic(participant.handle(), &descriptor_, name.c_str(),
                                                            nullptr, nullptr),
                                           "creating the loose heartbeat topic"));
    tf::dds::QosOverrides keep_all;  // every sample delivered (see writer_qos below)
    keep_all.history_depth = 0;
    keep_all.late_joiner_depth = 1;
    const tf::dds::Qos qos = tf::dds::make_qos(spec, keep_all);
    writer_ = tf::dds::Entity(
        tf::dds::check(dds_create_writer(participant.handle(), topic_.handle(), qos.get(), nullptr),
                       "creating the loose heartbeat writer"));
  }
  /// False when the write would have blocked (nothing sent).
  bool write(std::uint32_t vehicle_id, std::uint32_t state, std::vector<unsigned char> detail) {
    hostile_LooseHeartbeat h{};
    h.vehicle_id = vehicle_id;
    h.source_wall_time_ns = wall_ns();
    std::snprintf(h.service_name, sizeof h.service_name, "%s", "hostile");
    h.pid = 4242;
    h.state = state;
    h.detail._buffer = detail.data();
    h.detail._length = h.detail._maximum = static_cast<std::uint32_t>(detail.size());
    h.detail._release = false;
    const dds_return_t rc = dds_write(writer_.handle(), &h);
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    tf::dds::check(rc, "writing a loose heartbeat");
    return true;
  }
  dds_entity_t handle() const { return writer_.handle(); }

 private:
  dds_topic_descriptor_t descriptor_;
  tf::dds::Entity topic_;
  tf::dds::Entity writer_;
};

std::vector<unsigned char> text_bytes(std::size_t length, bool terminated) {
  std::vector<unsigned char> bytes(length, 'x');
  if (terminated) bytes.back() = 0;
  return bytes;
}

trustfly_ServiceHeartbeat heartbeat(std::uint32_t vehicle_id, const std::string& service, std::uint64_t step) {
  trustfly_ServiceHeartbeat h{};
  h.vehicle_id = vehicle_id;
  h.step = step;
  h.source_wall_time_ns = wall_ns();
  std::snprintf(h.service_name, sizeof h.service_name, "%s", service.c_str());
  h.pid = 4242;
  h.state = trustfly_SERVICE_STATE_RUNNING;
  std::snprintf(h.detail, sizeof h.detail, "%s", "a forged announcement");
  return h;
}

bool matched_with(dds_entity_t writer, const Guid& participant) {
  for (const auto& g : tf::dds::matched_participants(writer))
    if (Guid::from(g).same_participant(participant)) return true;
  return false;
}

int run(std::uint32_t domain, std::uint32_t vehicle_id, double attack_s, double oversize_hz,
        const std::string& report_path) {
  tf::dds::Participant participant({domain, {}});
  tf::dds::Participant loose_participant({domain, {}});  // its own type under our type's name
  tf::dds::QosOverrides any_deadline;
  any_deadline.deadline = std::chrono::nanoseconds(0);
  any_deadline.destination_order = tf::dds::DestinationOrder::kByReceptionTimestamp;
  tf::dds::Reader<trustfly_EsnWeightSnapshot> genuine(participant, tf::dds::topic_spec("esn_weights"), any_deadline);
  // Only until the controller is found: it would also receive our loose heartbeats
  // (which do not convert to our type, and Cyclone says so for every one).
  std::optional<tf::dds::Reader<trustfly_ServiceHeartbeat>> heartbeats;
  heartbeats.emplace(participant, tf::dds::topic_spec("heartbeat"));
  // The table's QoS, as the learner offers it in real time (a 1 s deadline matches any
  // reader's; the lockstep readers request none).
  // Keep-all, so that each sample written is delivered (a keep-last writer replaces
  // samples not yet acknowledged, and the report could not say what arrived); late
  // joiners get the newest only.
  tf::dds::QosOverrides writer_qos;
  writer_qos.max_blocking = 1s;
  writer_qos.history_depth = 0;
  writer_qos.late_joiner_depth = 1;
  tf::dds::Writer<trustfly_EsnWeightSnapshot> oversize_writer(participant, tf::dds::topic_spec("esn_weights"),
                                                               writer_qos);
  tf::dds::Writer<trustfly_EsnWeightSnapshot> forged_writer(participant, tf::dds::topic_spec("esn_weights"),
                                                             writer_qos);
  tf::dds::Writer<trustfly_ServiceHeartbeat> claim_writer(participant, tf::dds::topic_spec("heartbeat"));
  LooseHeartbeatWriter loose(loose_participant);
  dds_instance_handle_t oversize_ih = 0, forged_ih = 0;
  dds_get_instance_handle(oversize_writer.handle(), &oversize_ih);
  dds_get_instance_handle(forged_writer.handle(), &forged_ih);

  // The target: the controller's participant, from its heartbeat.
  std::optional<Guid> controller;
  const auto give_up = Clock::now() + 60s;
  while (!controller && Clock::now() < give_up) {
    heartbeats->wait(100ms);
    heartbeats->take_each([&](const trustfly_ServiceHeartbeat& h, const dds_sample_info_t& info) {
      if (std::string_view(h.service_name) != "controller" || h.vehicle_id != vehicle_id) return;
      if (const auto p = tf::dds::publishing_participant(heartbeats->handle(), info.publication_handle))
        controller = Guid::from(*p);
    });
  }
  if (!controller) {
    std::fprintf(stderr, "snapshot_attacker: no controller heartbeat within 60 s\n");
    return 1;
  }
  heartbeats.reset();
  for (dds_entity_t w : {oversize_writer.handle(), forged_writer.handle(), claim_writer.handle(), loose.handle()}) {
    while (!matched_with(w, *controller)) {
      if (Clock::now() > give_up) {
        std::fprintf(stderr, "snapshot_attacker: the controller's readers never matched\n");
        return 1;
      }
      std::this_thread::sleep_for(20ms);
    }
  }
  std::this_thread::sleep_for(300ms);  // let the controller classify the new writers

  std::map<std::string, std::uint64_t> sent;
  for (const char* k : {"genuine_seen", "oversize", "negated", "stale", "burst_snapshots", "claim", "huge", "open",
                        "enum", "burst_heartbeats"})
    sent[k] = 0;
  double burst_rate_hz = 0.0;
  std::optional<Snapshot> latest;
  std::vector<double> oversize_weights(kOversizeWeights, 0.0), negated;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  for (auto& w : oversize_weights) w = noise(rng);
  const auto start = Clock::now();
  auto next_heartbeats = start, next_burst = start + 1s, next_oversize = start;
  std::uint64_t invented = 0;
  while (Clock::now() - start < std::chrono::duration<double>(attack_s)) {
    genuine.wait(20ms);
    std::vector<Snapshot> fresh;
    genuine.take_each([&](const trustfly_EsnWeightSnapshot& s, const dds_sample_info_t& info) {
      if (info.publication_handle == oversize_ih || info.publication_handle == forged_ih) return;
      Snapshot copy;
      copy.header = s;
      copy.weights.assign(s.readout_weights_rowmajor._buffer,
                          s.readout_weights_rowmajor._buffer + s.readout_weights_rowmajor._length);
      fresh.push_back(std::move(copy));
    });
    for (const Snapshot& g : fresh) {
      ++sent["genuine_seen"];
      negated = g.weights;
      for (auto& w : negated) w = -w;
      auto m = g.message(negated);
      m.version = g.header.version + 1000;
      if (forged_writer.try_write_ts(m, wall_ns() + std::int64_t{3600} * 1'000'000'000)) ++sent["negated"];
      auto stale = g.message(g.weights);
      stale.version = g.header.version > 1 ? g.header.version - 1 : 0;
      if (forged_writer.try_write(stale)) ++sent["stale"];
      if (oversize_hz > 0.0 && Clock::now() >= next_oversize) {
        auto big = g.message(oversize_weights);
        big.version = g.header.version + 1;
        if (oversize_writer.try_write(big)) ++sent["oversize"];
        next_oversize = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(1.0 / oversize_hz));
      }
      latest = g;
    }
    const auto now = Clock::now();
    if (now >= next_heartbeats) {
      if (claim_writer.try_write(heartbeat(vehicle_id, "learner", sent["claim"]))) ++sent["claim"];
      if (loose.write(vehicle_id, trustfly_SERVICE_STATE_RUNNING, text_bytes(10'000, true))) ++sent["huge"];
      if (loose.write(vehicle_id, trustfly_SERVICE_STATE_RUNNING, text_bytes(20, false))) ++sent["open"];
      if (loose.write(vehicle_id, 1000, text_bytes(8, true))) ++sent["enum"];
      next_heartbeats = now + 500ms;
    }
    if (now >= next_burst && latest) {
      // As fast as a local writer goes, for 200 ms: the highest rate we can reach.
      negated = latest->weights;
      for (auto& w : negated) w = -w;
      auto m = latest->message(negated);
      const auto burst_start = Clock::now();
      std::uint64_t n = 0;
      while (Clock::now() - burst_start < 200ms) {
        m.version = latest->header.version + 2000 + n;
        if (forged_writer.try_write(m)) ++n;
      }
      const double burst_s = std::chrono::duration<double>(Clock::now() - burst_start).count();
      burst_rate_hz = std::max(burst_rate_hz, static_cast<double>(n) / burst_s);
      sent["burst_snapshots"] += n;
      const auto hb_start = Clock::now();
      while (Clock::now() - hb_start < 200ms) {
        if (claim_writer.try_write(heartbeat(vehicle_id + 1 + static_cast<std::uint32_t>(invented % 1000),
                                             "invented-" + std::to_string(invented), invented)))
          ++sent["burst_heartbeats"];
        ++invented;
      }
      next_burst = Clock::now() + 2s;
    }
  }
  for (dds_entity_t w : {oversize_writer.handle(), forged_writer.handle(), claim_writer.handle(), loose.handle()})
    dds_wait_for_acks(w, DDS_SECS(10));
  std::ofstream report(report_path);
  for (const auto& [k, v] : sent) report << k << ' ' << v << '\n';
  report << "burst_rate_hz " << static_cast<std::uint64_t>(burst_rate_hz) << '\n';
  report.close();
  std::printf("snapshot_attacker: done (%llu genuine snapshots seen, burst rate %.0f snapshots/s)\n",
              static_cast<unsigned long long>(sent["genuine_seen"]), burst_rate_hz);
  // Quit without deleting the writers one by one: their unregistrations are not attacks.
  std::fflush(nullptr);
  std::_Exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"snapshot_attacker: a hostile participant for the trustfly tests", "snapshot_attacker"};
  std::uint32_t domain = 0, vehicle_id = 1;
  double attack_s = 5.0, oversize_hz = 2.0;
  std::string report;
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--vehicle-id", vehicle_id, "the vehicle to attack");
  app.add_option("--attack-s", attack_s, "how long to attack, s (wall clock)");
  app.add_option("--oversize-hz", oversize_hz, "largest rate of 2-million-weight snapshots, 1/s (0: none)");
  app.add_option("--report", report, "where to write what was sent")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(domain, vehicle_id, attack_s, oversize_hz, report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "snapshot_attacker: %s\n", e.what());
    return 1;
  }
}
