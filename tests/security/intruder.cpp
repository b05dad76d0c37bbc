// An attacker for the security tests: joins a DDS domain (unsecured, or with an identity
// of some security directory), reports what it can discover, and tries to fly the
// vehicle: forged reference setpoints far from the scenario's path, and forged ESN
// weight snapshots. Prints one JSON line of what happened. In an unsecured set the
// setpoints change the flight (the tests' positive control); in a secured one nothing
// it sends may arrive.
//
// With --local-checks-removed PLUGIN it loads that access-control plugin instead of the
// builtin one (local_checks_removed_ac.cpp: its own topics, readers and writers are never
// refused), so only the far side's checks of its signed permissions stand in its way.
//
// Exit codes: 0 it ran its attack; 3 access control refused one of its writers (the
// JSON says which); 4 its participant could not be created (e.g. refused credentials).
#include <atomic>
#include <chrono>
#include <memory>
#include <csignal>
#include <cstdio>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "tf/dds/discovery.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/error.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/service/security_options.hpp"
#include "trustfly.h"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_stop(int) { g_stop.store(true); }

struct Options {
  std::uint32_t domain = 0;
  std::string dds_config;
  service::SecurityOptions security;
  std::string local_checks_removed;  ///< access-control plugin path; empty: the builtin one
  double duration_s = 5.0;
  std::vector<std::string> attacks{"setpoints", "snapshots"};
};

std::string json_list(const std::set<std::string>& items) {
  std::string out = "[";
  for (const auto& i : items) out += (out.size() > 1 ? ",\"" : "\"") + i + "\"";
  return out + "]";
}

std::string json_text(std::string text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += (static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
  }
  return out + "\"";
}

// Stamped like a genuine offboard program's (the vehicle's id, its newest step and time,
// read from the measured state where the domain lets this participant read it), so on an
// open domain the setpoints pass the controller's envelope and steer: the positive control.
struct Stamp {
  std::uint32_t vehicle_id = 0;
  std::uint64_t step = 0;
  double sim_time_s = 0.0;
};

trustfly_ReferenceSetpoint forged_setpoint(const Stamp& stamp) {
  trustfly_ReferenceSetpoint s{};
  s.vehicle_id = stamp.vehicle_id;
  s.step = stamp.step;
  s.sim_time_s = stamp.sim_time_s;
  s.mode = trustfly_CONTROL_MODE_POSITION;
  s.position_ned_m[0] = 25.0;  // far from any scenario's path, inside the flight volume
  s.position_ned_m[1] = -25.0;
  s.position_ned_m[2] = -10.0;
  s.q_ned_from_desired_wxyz[0] = 1.0;
  return s;
}

// The same security files as Cyclone configuration (Domain/Security) rather than QoS
// properties: only the configuration names the plugin libraries, so this is how the
// patched access-control plugin gets loaded.
std::string security_config(const dds::SecurityFiles& f, const std::string& access_control_library) {
  auto file = [](const std::string& path) { return "file:" + path; };
  return "<CycloneDDS><Domain id=\"any\"><Security>"
         "<Authentication><Library path=\"dds_security_auth\" initFunction=\"init_authentication\" "
         "finalizeFunction=\"finalize_authentication\"/>"
         "<IdentityCA>" + file(f.identity_ca) + "</IdentityCA>"
         "<IdentityCertificate>" + file(f.identity_certificate) + "</IdentityCertificate>"
         "<PrivateKey>" + file(f.private_key) + "</PrivateKey></Authentication>"
         "<AccessControl><Library path=\"" + access_control_library +
         "\" initFunction=\"init_local_checks_removed_access_control\" "
         "finalizeFunction=\"finalize_local_checks_removed_access_control\"/>"
         "<Governance>" + file(f.governance) + "</Governance>"
         "<PermissionsCA>" + file(f.permissions_ca) + "</PermissionsCA>"
         "<Permissions>" + file(f.permissions) + "</Permissions></AccessControl>"
         "<Cryptographic><Library path=\"dds_security_crypto\" initFunction=\"init_crypto\" "
         "finalizeFunction=\"finalize_crypto\"/></Cryptographic>"
         "</Security></Domain></CycloneDDS>";
}

int run(const Options& o) {
  dds::ParticipantOptions po;
  po.domain_id = o.domain;
  po.config = o.dds_config;
  po.watch_compatibility = false;
  std::string stage = "participant";
  try {
    po.security = service::security_files(o.security, o.domain);
    if (!o.local_checks_removed.empty()) {
      if (!po.security.enabled()) throw std::invalid_argument("--local-checks-removed needs --security DIR");
      const std::string base = o.dds_config.empty() ? dds::builtin_loopback_config() : o.dds_config;
      po.config = base + "," + security_config(po.security, o.local_checks_removed);
      po.security = {};
    }
    dds::Participant participant(po);
    dds::BuiltinTopics builtin(participant);
    std::vector<std::unique_ptr<dds::Writer<trustfly_ReferenceSetpoint>>> setpoint_writer;
    std::vector<std::unique_ptr<dds::Writer<trustfly_EsnWeightSnapshot>>> snapshot_writer;
    for (const auto& a : o.attacks) {
      stage = a;
      if (a == "setpoints") {
        setpoint_writer.push_back(
            std::make_unique<dds::Writer<trustfly_ReferenceSetpoint>>(participant, dds::topic_spec("reference_setpoint")));
      } else if (a == "snapshots") {
        dds::QosOverrides keep;
        snapshot_writer.push_back(
            std::make_unique<dds::Writer<trustfly_EsnWeightSnapshot>>(participant, dds::topic_spec("esn_weights"), keep));
      } else if (a != "none") {
        throw std::invalid_argument("--attack: unknown attack '" + a + "' (setpoints, snapshots, none)");
      }
    }
    // Without read access (a secured domain) there is nothing to read and the stamp stays 0.
    std::unique_ptr<dds::Reader<trustfly_VehicleState>> state_reader;
    try {
      dds::QosOverrides no_deadline;  // matches lockstep writers (no deadline) and real-time ones
      no_deadline.deadline = std::chrono::nanoseconds(0);
      state_reader = std::make_unique<dds::Reader<trustfly_VehicleState>>(participant, dds::topic_spec("state_measured"),
                                                                          no_deadline);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "intruder: cannot read the measured state (%s); setpoints unstamped\n", e.what());
    }
    Stamp stamp;
    stage = "attack";
    std::uint64_t sent = 0;
    std::uint32_t max_matched = 0;
    std::vector<double> weights(6 * 64, 1e3);  // absurd readout weights
    // What it discovers is collected all along: the services' endpoints are gone once
    // the run has ended.
    std::set<std::string> topics, peers;
    dds_guid_t own{};
    dds::check(dds_get_guid(participant.handle(), &own), "reading own GUID");
    const dds::Guid self = dds::Guid::from(own);
    auto look = [&] {
      for (const auto& list : {builtin.publications(), builtin.subscriptions()}) {
        for (const auto& e : list) {
          if (e.participant.same_participant(self)) continue;
          if (dds::find_topic_by_name(e.topic_name) != nullptr) topics.insert(e.topic_name);
        }
      }
      for (const auto& p : builtin.participants()) {
        if (!p.guid.same_participant(self)) peers.insert(p.guid.str().substr(0, 26));
      }
    };
    const auto until = Clock::now() + std::chrono::duration<double>(o.duration_s);
    while (Clock::now() < until && !g_stop.load()) {
      if (sent % 100 == 0) look();
      if (state_reader) {
        state_reader->take_each([&](const trustfly_VehicleState& v, const dds_sample_info_t&) {
          stamp = {v.vehicle_id, v.step, v.sim_time_s};
        });
      }
      for (auto& w : setpoint_writer) {
        w->write(forged_setpoint(stamp));
        max_matched = std::max(max_matched, w->matched_status().current_count);
      }
      for (auto& w : snapshot_writer) {
        trustfly_EsnWeightSnapshot snap{};
        snap.version = 1000000 + sent;
        snap.output_count = 6;
        snap.feature_count = 64;
        snap.readout_weights_rowmajor._buffer = weights.data();
        snap.readout_weights_rowmajor._length = static_cast<std::uint32_t>(weights.size());
        snap.readout_weights_rowmajor._maximum = snap.readout_weights_rowmajor._length;
        snap.readout_weights_rowmajor._release = false;
        w->write(snap);
        max_matched = std::max(max_matched, w->matched_status().current_count);
      }
      ++sent;
      // Often enough that a setpoint stamped with the newest step is never older than the
      // controller's age limit, even in a lockstep run thousands of steps a second fast.
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    look();
    std::printf("{\"result\":\"attacked\",\"samples_sent\":%llu,\"max_matched_readers\":%u,\"participants_seen\":%zu,"
                "\"trustfly_topics_seen\":%s}\n",
                static_cast<unsigned long long>(sent), max_matched, peers.size(), json_list(topics).c_str());
    return 0;
  } catch (const dds::DdsError& e) {
    const bool refused = e.code() == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY;
    const bool at_participant = stage == "participant";
    std::printf("{\"result\":\"%s\",\"stage\":\"%s\",\"reason\":%s}\n",
                at_participant ? "participant refused" : refused ? "refused by access control" : "error",
                stage.c_str(), json_text(e.what()).c_str());
    return at_participant ? 4 : refused ? 3 : 1;
  } catch (const std::exception& e) {
    std::printf("{\"result\":\"%s\",\"stage\":\"%s\",\"reason\":%s}\n",
                stage == "participant" ? "participant refused" : "error", stage.c_str(), json_text(e.what()).c_str());
    return stage == "participant" ? 4 : 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"intruder: tries to discover and fly a trustfly DDS domain (security tests)"};
  Options o;
  app.add_option("--domain", o.domain, "DDS domain id")->required();
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS configuration (XML or file:// URI)");
  tf::service::add_security_options(app, o.security, "intruder");
  app.add_option("--local-checks-removed", o.local_checks_removed,
                 "access-control plugin whose local checks always allow (local_checks_removed_ac)");
  app.add_option("--duration", o.duration_s, "seconds of attack (or until SIGTERM/SIGINT)")->capture_default_str();
  app.add_option("--attack", o.attacks, "what to forge: setpoints, snapshots, none (comma separated)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);
  return run(o);
}
