// `trustfly up MANIFEST`: starts the service set of a deploy manifest (deploy/*.yaml) in
// its start order, each once the services it comes after are ready (heartbeat READY or
// RUNNING from its pid), prefixes their output with their names, restarts failed ones
// per policy, and ends the run when the plant ends the scenario, when a service fails,
// or on SIGINT/SIGTERM, stopping every process group it started. Meanwhile it records
// the true state stream and prints the tracking metrics exactly as `trustfly sim` does.
//
// The decisions are tf::launch::Supervision's (libs/launch); up_setup loads the manifest,
// up_run carries the decisions out, up_summary prints the result.
#include <memory>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "run_monitor.hpp"
#include "tf/dds/participant.hpp"
#include "tf/launch/processes.hpp"
#include "tf/launch/supervision.hpp"
#include "up_run.hpp"
#include "up_setup.hpp"
#include "up_summary.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::cli {
namespace {

int run_up(const UpOptions& options) {
  const UpSetup setup = load_up(options);
  launch::Supervision machine(launch::make_plan(setup.manifest));
  if (options.dry_run) {
    print_plan(setup, machine.plan().order);
    return 0;
  }
  const deploy::Manifest& m = setup.manifest;
  const UpVehicle& vehicle = setup.vehicles.front();
  dds::Participant participant(setup.participant_options());
  std::vector<MonitoredVehicle> vehicles;
  for (const auto& v : setup.vehicles) vehicles.push_back({v.vehicle_id, &v.spec, v.seed});
  RunMonitor monitor(participant, vehicles, setup.lockstep(), m.fleet ? m.fleet->near_miss_radius_m : 0.0);
  ForeignWriterWatch foreign(participant, m.foreign_roles);
  launch::Processes processes(options.log_dir.empty() ? std::nullopt
                                                      : std::optional<std::filesystem::path>(options.log_dir));
  for (const auto& child : setup.children) processes.add(child);
  spdlog::info("{}: {} service(s) on DDS domain {} ({}), {} mode, scenario '{}' ({} steps), seed {}", m.source_file,
               m.services.size(), m.domain_id, dds::describe_config_choice(setup.participant_options()),
               deploy::to_string(m.mode), vehicle.spec.name, vehicle.spec.step_count(), vehicle.seed);
  const auto records = supervise_run(m, machine, processes, monitor, foreign);
  return print_up_summary(options, setup, machine, records, monitor);
}

}  // namespace

void register_up(CLI::App& app, const GlobalOptions&, Action& action) {
  auto options = std::make_shared<UpOptions>();
  auto* cmd = app.add_subcommand("up", "start, supervise and stop the service set of a deploy manifest (deploy/*.yaml), "
                                       "then print the run's tracking metrics");
  cmd->add_option("manifest", options->manifest, "deploy manifest, e.g. deploy/default.yaml")->required();
  cmd->add_flag("--json", options->json, "print the result as one JSON object (the summary as `trustfly sim --json`)");
  cmd->add_option("--log-dir", options->log_dir, "also write each service's output to DIR/<service>.log");
  cmd->add_option("--run-dir", options->run_dir,
                  "directory of the run's recording (TRUSTFLY_RUN_DIR; the logger writes run.mcap there); "
                  "default: runs/<UTC time> when the manifest has a logger");
  cmd->add_option("--domain", options->domain, "override the manifest's DDS domain")->check(service::dds_domain_id());
  cmd->add_option("--duration", options->duration_s, "override the scenario's duration, s")->check(service::positive_number());
  cmd->add_option("--seed", options->seed, "override the run seed")->check(service::unsigned_integer());
  cmd->add_option("--security", options->security_dir,
                  "DDS Security directory (`trustfly security init`) for every service; overrides the manifest's");
  cmd->add_flag("--dry-run", options->dry_run, "check the manifest and print the start plan; start nothing");
  cmd->callback([&action, options] { action = [options] { return run_up(*options); }; });
}

}  // namespace tf::cli
