#include "up_summary.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "tf/core/json_text.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {
namespace {

// The newest heartbeat of the service's last process, if it sent one.
const HeartbeatSeen* last_beat(const launch::Supervision& machine, const RunMonitor& monitor, std::size_t service) {
  const auto& pids = machine.status(service).pids;
  return pids.empty() ? nullptr : monitor.heartbeat(pids.back());
}

std::optional<std::size_t> first_plant(const launch::Supervision& machine) {
  for (std::size_t i = 0; i < machine.plan().services.size(); ++i)
    if (machine.plan().services[i].plant) return i;
  return std::nullopt;
}

}  // namespace

int print_up_summary(const UpOptions& options, const UpSetup& setup, const launch::Supervision& machine,
                     const std::vector<ServiceRecord>& records, RunMonitor& monitor) {
  const deploy::Manifest& manifest = setup.manifest;
  const UpVehicle& vehicle = setup.vehicles.front();
  const sim::ScenarioSpec& spec = vehicle.spec;
  const launch::Outcome outcome = machine.outcome();
  const std::string& failure = machine.failure();
  const auto plant = first_plant(machine);
  int exit_code = outcome == launch::Outcome::kFinished ? 0
                  : outcome == launch::Outcome::kFailed ? 1
                                                        : 128 + machine.stop_signo();
  if (outcome == launch::Outcome::kFinished) {
    spdlog::info("run finished: {}", plant ? "the plant ended the scenario" : "every service finished");
  } else {
    spdlog::error("run {}: {}", launch::to_string(outcome), failure);
  }
  std::vector<sim::ControllerSummary> summaries;
  const std::string controller =
      monitor.controller_id().empty() ? spec.controllers.default_controller : monitor.controller_id();
  monitor.complete_prefix(controller, setup.lockstep());
  const std::uint64_t states = monitor.states();
  std::vector<std::string> notes;
  if (states > 0) {
    sim::RunResult run;
    run.controller = controller;
    run.seed = vehicle.seed;
    run.metrics = monitor.metrics();
    run.wall_time_s = monitor.wall_s();
    summaries.push_back(sim::summarize(spec, controller, {run}));
    if (!summaries.back().all_finite && exit_code == 0) exit_code = 3;  // diverged, as `trustfly sim`
    if (states != spec.step_count() + 1 || monitor.missing_states() > 0) {
      notes.push_back("partial run: " + std::to_string(states) + " of " + std::to_string(spec.step_count() + 1) +
                      " states (steps " + std::to_string(monitor.first_step()) + ".." +
                      std::to_string(monitor.last_step()) + ", " + std::to_string(monitor.missing_states()) +
                      " missing)");
    }
  } else if (plant) {  // a set without the plant (e.g. a learner host) has no states of its own to show
    notes.push_back("no state was received from the plant");
  }
  // A crash travels in the plant's FINISHED heartbeat (its detail starts with it).
  const HeartbeatSeen* plant_beat = plant ? last_beat(machine, monitor, *plant) : nullptr;
  if (plant_beat && plant_beat->state == trustfly_SERVICE_STATE_FINISHED && plant_beat->detail.starts_with("crashed at"))
    notes.push_back("the vehicle " + plant_beat->detail.substr(0, plant_beat->detail.find(';')));
  if (const auto& s = monitor.setpoints(); s.accepted + s.rejected > 0)
    notes.push_back(fmt::format("external setpoints: {} accepted, {} refused{}{}", s.accepted, s.rejected,
                                s.rejected ? " (last: " + s.last_reason + ")" : std::string(),
                                s.failsafe ? "; the failsafe flew after a stream of refused setpoints" : ""));
  if (monitor.external_reference_active())
    notes.push_back("an external reference (trustfly/reference/setpoint) was active: the controller followed it, "
                    "the errors are against the scenario's trajectory");
  if (!setup.lockstep() && plant && !machine.status(*plant).pids.empty()) {
    // The plant's loop figures travel in its FINISHED heartbeat; the controller's
    // deadline misses in its status.
    if (plant_beat && plant_beat->state == trustfly_SERVICE_STATE_FINISHED) notes.push_back("plant " + plant_beat->detail);
    const auto& latency = monitor.controller_loop_latency();
    notes.push_back(fmt::format("controller: {} deadline misses of the measured state; loop latency state->command "
                                "p50/p99/max {:.1f}/{:.1f}/{:.1f} us",
                                monitor.deadline_misses(), 1e6 * latency.p50_s, 1e6 * latency.p99_s,
                                1e6 * latency.max_s));
  }
  if (manifest.fleet)
    notes.push_back("a fleet of " + std::to_string(manifest.fleet->vehicles.size()) + " vehicles: the summary is vehicle " +
                    std::to_string(manifest.fleet->vehicles.front().vehicle_id) +
                    "'s; every vehicle's and the fleet's metrics (minimum separation, near-misses): trustfly sim --fleet " +
                    options.manifest + (setup.lockstep() ? " (the same numbers)" : ""));
  if (monitor.heartbeats_refused() > 0)
    notes.push_back(fmt::format("{} heartbeats refused: more than {} services (name, pid) were heard on the domain",
                                monitor.heartbeats_refused(), dds::HeartbeatCap::kDefaultMaxKeys));
  if (monitor.plant_restarts() > 0)
    notes.push_back("the plant restarted the scenario " + std::to_string(monitor.plant_restarts()) +
                    " time(s); the metrics are of its last run");

  const auto& order = machine.plan().order;
  if (options.json) {
    core::Json services = core::Json::array();
    for (const std::size_t n : order) {
      const auto& s = manifest.services[n];
      const auto& r = records[n];
      // What the service said last (its FINISHED heartbeat carries its refusals and drops).
      const HeartbeatSeen* hb = last_beat(machine, monitor, n);
      services.push_back({{"name", s.name},
                          {"last_heartbeat_detail", hb ? hb->detail : std::string()},
                          {"executable", s.executable},
                          {"pids", machine.status(n).pids},
                          {"restarts", machine.status(n).restarts},
                          {"exit", r.last_exit ? r.last_exit->describe() : "not started"},
                          {"peak_rss_mb", r.peak_rss_mb},
                          {"rss_settled_mb", r.rss.settled_mb},
                          {"rss_1min_mb", r.rss.minute_mb},
                          {"rss_end_mb", r.rss.newest_mb}});
    }
    const core::Json out = {{"manifest", manifest.source_file},
                            {"result", launch::to_string(outcome)},
                            {"exit_code", exit_code},
                            {"failure", failure},
                            {"domain", manifest.domain_id},
                            {"mode", deploy::to_string(manifest.mode)},
                            {"seed", vehicle.seed},
                            {"states", states},
                            {"missing_states", monitor.missing_states()},
                            {"reconstructed_states", monitor.reconstructed_states()},
                            {"external_reference_active", monitor.external_reference_active()},
                            {"services", std::move(services)},
                            {"notes", notes},
                            {"summary", sim::summary_json(spec, summaries)}};
    std::fputs(core::json_text(out).c_str(), stdout);
  } else {
    std::printf("trustfly up %s: %s%s\n", manifest.source_file.c_str(), launch::to_string(outcome),
                failure.empty() ? "" : (" (" + failure + ")").c_str());
    if (!summaries.empty()) std::fputs(sim::format_table(spec, summaries).c_str(), stdout);
    for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
    std::string line = "services:\n";
    for (const std::size_t n : order) {
      const auto& r = records[n];
      const unsigned restarts = machine.status(n).restarts;
      line += std::string("  ") + manifest.services[n].name + ": " +
              (r.last_exit ? r.last_exit->describe() : std::string("not started")) +
              (restarts ? " (" + std::to_string(restarts) + " restart(s))" : "") + r.memory_text() + "\n";
    }
    std::fputs(line.c_str(), stdout);
  }
  std::fflush(stdout);
  return exit_code;
}

}  // namespace tf::cli
