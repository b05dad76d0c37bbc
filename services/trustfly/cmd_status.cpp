// `trustfly status`: the live services of a DDS domain, from their heartbeats
// (trustfly/service/heartbeat, 2 Hz, transient-local: a new reader gets each live
// service's latest at once).
#include <cstdio>
#include <map>
#include <memory>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_monitor.hpp"
#include "tf/core/json_text.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/heartbeat_cap.hpp"
#include "tf/service/security_options.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::cli {
namespace {

struct StatusOptions {
  std::uint32_t domain = 0;
  double wait_s = 1.0;
  std::string dds_config;
  service::SecurityOptions security;
  bool json = false;
};

struct Row {
  std::string name;
  std::int32_t pid = 0;
  std::uint32_t vehicle_id = 0;
  trustfly_ServiceState state = trustfly_SERVICE_STATE_STARTING;
  std::uint64_t step = 0;
  double sim_time_s = 0, uptime_s = 0, age_s = 0;
  std::string detail;
};

int run(const StatusOptions& o) {
  dds::ParticipantOptions participant_options{o.domain, o.dds_config};
  participant_options.security = service::security_files(o.security, o.domain);
  dds::Participant participant(participant_options);
  // At most HeartbeatCap's services are tracked: invented names must not grow the list.
  dds::HeartbeatCap cap;
  const dds_topic_filter filter = cap.filter();
  dds::Reader<trustfly_ServiceHeartbeat> reader(participant, dds::topic_spec("heartbeat"), {}, &filter);
  // Keyed by (vehicle, name, pid): listed vehicle by vehicle; a restarted service shows
  // once, with its new pid.
  std::map<std::tuple<std::uint32_t, std::string, std::int32_t>, Row> rows;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (std::chrono::steady_clock::now() < until) {
    reader.wait(std::chrono::milliseconds(50));
    reader.take_each([&](const trustfly_ServiceHeartbeat& b, const dds_sample_info_t& info) {
      if (info.instance_state != DDS_IST_ALIVE) return;
      Row& r = rows[{b.vehicle_id, b.service_name, b.pid}];
      r = Row{b.service_name, b.pid, b.vehicle_id, b.state, b.step, b.sim_time_s, b.uptime_s, 0.0, b.detail};
      r.age_s = static_cast<double>(core::wall_time_ns() - b.source_wall_time_ns) * 1e-9;
    });
  }
  if (cap.refused() > 0)
    std::fprintf(stderr,
                 "trustfly status: heartbeats of more than %zu services (name, pid): %llu heartbeats of the others "
                 "were refused and are not listed\n",
                 cap.max_keys(), static_cast<unsigned long long>(cap.refused()));
  if (o.json) {
    core::Json list = core::Json::array();
    for (const auto& [key, r] : rows)
      list.push_back({{"name", r.name},
                      {"pid", r.pid},
                      {"vehicle_id", r.vehicle_id},
                      {"state", to_string(r.state)},
                      {"step", r.step},
                      {"sim_time_s", r.sim_time_s},
                      {"uptime_s", r.uptime_s},
                      {"age_s", r.age_s},
                      {"detail", r.detail}});
    std::fputs(core::json_text(list).c_str(), stdout);
    return 0;
  }
  if (rows.empty()) {
    std::printf("no service heartbeats on DDS domain %u within %.1f s\n", o.domain, o.wait_s);
    return 0;
  }
  std::printf("%-14s %8s %7s %-9s %10s %10s %10s  %s\n", "service", "pid", "vehicle", "state", "step", "sim [s]",
              "uptime [s]", "detail");
  for (const auto& [key, r] : rows) {
    // A heartbeat older than two periods is from a service that stopped publishing.
    const std::string detail = r.age_s > 1.5 ? "(stale: last heartbeat " + std::to_string(static_cast<int>(r.age_s)) +
                                                   " s ago) " + r.detail
                                             : r.detail;
    std::printf("%-14s %8d %7u %-9s %10llu %10.3f %10.1f  %s\n", r.name.c_str(), r.pid, r.vehicle_id,
                to_string(r.state), static_cast<unsigned long long>(r.step), r.sim_time_s, r.uptime_s, detail.c_str());
  }
  return 0;
}

}  // namespace

void register_status(CLI::App& app, const GlobalOptions&, Action& action) {
  auto options = std::make_shared<StatusOptions>();
  auto* cmd = app.add_subcommand("status", "list the live services of a DDS domain from their heartbeats");
  cmd->add_option("--domain", options->domain, "DDS domain id")->check(service::dds_domain_id())->capture_default_str();
  cmd->add_option("--wait", options->wait_s, "listen this long for heartbeats, s (they come at 2 Hz)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--dds-config", options->dds_config,
                  "Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or built-in loopback");
  service::add_security_options(*cmd, options->security, "tools");
  cmd->add_flag("--json", options->json, "print a JSON list");
  cmd->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace tf::cli
