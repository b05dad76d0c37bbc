#include "up_summary.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "sim_fleet.hpp"
#include "tf/core/json_text.hpp"
#include "tf/deploy/fleet_run.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {
namespace {

// The newest heartbeat of the service's last process, if it sent one.
const HeartbeatSeen* last_beat(const launch::Supervision& machine, const RunMonitor& monitor, std::size_t service) {
  const auto& pids = machine.status(service).pids;
  return pids.empty() ? nullptr : monitor.heartbeat(pids.back());
}

// The plant of the vehicle (a fleet's services carry their vehicle), if the set has one.
std::optional<std::size_t> plant_of(const deploy::Manifest& m, const launch::Supervision& machine,
                                    std::uint32_t vehicle_id) {
  for (std::size_t i = 0; i < m.services.size(); ++i)
    if (machine.plan().services[i].plant && (!m.fleet || m.services[i].vehicle_id == vehicle_id)) return i;
  return std::nullopt;
}

core::Json faults_json(const launch::VehicleFaults& f) {
  return {{"snapshots_applied", f.snapshots_applied},
          {"snapshots_refused", f.snapshots_rejected},
          {"last_snapshot_refusal", f.last_snapshot_reject_reason},
          {"snapshots_foreign", f.snapshots_foreign},
          {"reports_foreign", f.reports_foreign},
          {"learner_claims_foreign", f.learner_claims_foreign},
          {"wire_samples_refused", f.wire_samples_refused},
          {"last_wire_refusal", f.last_wire_refusal},
          {"fallbacks_seen", f.fallbacks_seen},
          {"commands_replaced", f.commands_replaced},
          {"states_refused", f.states_rejected},
          {"deadline_misses", f.deadline_misses}};
}

bool any_fault(const launch::VehicleFaults& f) {
  return f.snapshots_rejected + f.snapshots_foreign + f.reports_foreign + f.learner_claims_foreign +
             f.wire_samples_refused + f.fallbacks_seen + f.commands_replaced + f.states_rejected >
         0;
}

std::string faults_text(const launch::VehicleFaults& f) {
  return fmt::format("controller faults: snapshots {} applied, {} refused{}, {} foreign; {} foreign reports, {} "
                     "foreign learner claims, {} wire samples refused; {} fallbacks to the base law seen; {} commands "
                     "replaced, {} states refused",
                     f.snapshots_applied, f.snapshots_rejected,
                     f.snapshots_rejected ? " (last: " + f.last_snapshot_reject_reason + ")" : std::string(),
                     f.snapshots_foreign, f.reports_foreign, f.learner_claims_foreign, f.wire_samples_refused,
                     f.fallbacks_seen, f.commands_replaced, f.states_rejected);
}

// One vehicle's part of the summary.
struct VehicleSummary {
  std::string controller;
  std::optional<sim::ControllerSummary> summary;
  std::vector<std::string> notes;
};

VehicleSummary summarize_vehicle(const UpSetup& setup, const launch::Supervision& machine, const RunMonitor& monitor,
                                 std::size_t v, const std::string& controller) {
  const launch::VehicleTracker& t = monitor.vehicle(v);
  const sim::ScenarioSpec& spec = t.spec();
  const auto plant = plant_of(setup.manifest, machine, setup.vehicles[v].vehicle_id);
  VehicleSummary out;
  out.controller = controller;
  // A crash travels in the plant's FINISHED heartbeat (its detail starts with it); the
  // table prints it as `trustfly sim` does.
  const HeartbeatSeen* plant_beat = plant ? last_beat(machine, monitor, *plant) : nullptr;
  const bool plant_finished = plant_beat && plant_beat->state == trustfly_SERVICE_STATE_FINISHED;
  const std::optional<dynamics::Crash> crash =
      plant_finished ? sim::parse_crash_text(plant_beat->detail) : std::nullopt;
  if (t.states() > 0) {
    sim::RunResult run;
    run.controller = controller;
    run.crash = crash;
    run.seed = setup.vehicles[v].seed;
    run.metrics = t.metrics();
    run.wall_time_s = t.wall_s();
    out.summary = sim::summarize(spec, controller, {run});
    if (t.states() != spec.step_count() + 1 || t.missing_states() > 0) {
      out.notes.push_back("partial run: " + std::to_string(t.states()) + " of " + std::to_string(spec.step_count() + 1) +
                          " states (steps " + std::to_string(t.first_step()) + ".." + std::to_string(t.last_step()) +
                          ", " + std::to_string(t.missing_states()) + " missing)");
    }
  } else if (plant) {  // a set without the plant (e.g. a learner host) has no states of its own to show
    out.notes.push_back("no state was received from the plant");
  }
  const launch::ControllerReport& s = t.newest_status();
  if (s.setpoints_accepted + s.setpoints_rejected > 0)
    out.notes.push_back(fmt::format("external setpoints: {} accepted, {} refused{}{}", s.setpoints_accepted,
                                    s.setpoints_rejected,
                                    s.setpoints_rejected ? " (last: " + s.last_setpoint_reject_reason + ")" : std::string(),
                                    t.reference_failsafe_flown() ? "; the failsafe flew after a stream of refused setpoints"
                                                                 : ""));
  if (t.external_reference_active())
    out.notes.push_back("an external reference (trustfly/reference/setpoint) was active: the controller followed it, "
                        "the errors are against the scenario's trajectory");
  if (!setup.lockstep() && plant && !machine.status(*plant).pids.empty()) {
    // The plant's loop figures travel in its FINISHED heartbeat; the controller's
    // deadline misses in its status.
    if (plant_finished) out.notes.push_back("plant " + plant_beat->detail);
    out.notes.push_back(fmt::format("controller: {} deadline misses of the measured state; loop latency state->command "
                                    "p50/p99/max {:.1f}/{:.1f}/{:.1f} us",
                                    t.faults().deadline_misses, 1e6 * s.loop_latency_p50_s, 1e6 * s.loop_latency_p99_s,
                                    1e6 * s.loop_latency_max_s));
  }
  if (t.plant_restarts() > 0)
    out.notes.push_back("the plant restarted the scenario " + std::to_string(t.plant_restarts()) +
                        " time(s); the metrics are of its last run");
  return out;
}

}  // namespace

int print_up_summary(const UpOptions& options, const UpSetup& setup, const launch::Supervision& machine,
                     const std::vector<ServiceRecord>& records, RunMonitor& monitor) {
  const deploy::Manifest& manifest = setup.manifest;
  const bool fleet = manifest.fleet.has_value();
  const launch::Outcome outcome = machine.outcome();
  const std::string& failure = machine.failure();
  int exit_code = outcome == launch::Outcome::kFinished ? 0
                  : outcome == launch::Outcome::kFailed ? 1
                                                        : 128 + machine.stop_signo();
  if (outcome == launch::Outcome::kFinished) {
    spdlog::info("run finished: {}", machine.has_plant() ? "the plant ended the scenario" : "every service finished");
  } else {
    spdlog::error("run {}: {}", launch::to_string(outcome), failure);
  }
  // The law each vehicle flew: its controller's status says; else what the manifest gives it.
  std::vector<std::string> controllers;
  for (std::size_t v = 0; v < monitor.vehicle_count(); ++v) {
    const launch::VehicleTracker& t = monitor.vehicle(v);
    controllers.push_back(!t.controller_id().empty() ? t.controller_id()
                          : fleet ? deploy::vehicle_controller(manifest, manifest.fleet->vehicles[v], t.spec())
                                  : t.spec().controllers.default_controller);
  }
  monitor.complete_prefixes(controllers, setup.lockstep());
  std::vector<VehicleSummary> vehicles;
  std::vector<sim::ControllerSummary> flown;
  for (std::size_t v = 0; v < monitor.vehicle_count(); ++v) {
    vehicles.push_back(summarize_vehicle(setup, machine, monitor, v, controllers[v]));
    if (vehicles.back().summary) flown.push_back(*vehicles.back().summary);
  }
  if (exit_code == 0) exit_code = sim::flight_exit_code(flown);  // diverged or crashed, as `trustfly sim`
  const sim::FleetMetrics fleet_metrics = monitor.fleet_metrics();
  // Notes of the run; a fleet's vehicle notes say their vehicle.
  std::vector<std::string> notes;
  for (std::size_t v = 0; v < vehicles.size(); ++v)
    for (const auto& n : vehicles[v].notes)
      notes.push_back(fleet ? "vehicle " + std::to_string(setup.vehicles[v].vehicle_id) + ": " + n : n);
  if (!fleet && any_fault(monitor.vehicle(0).faults())) notes.push_back(faults_text(monitor.vehicle(0).faults()));
  if (monitor.heartbeats_refused() > 0)
    notes.push_back(fmt::format("{} heartbeats refused: more than {} services (name, pid) were heard on the domain",
                                monitor.heartbeats_refused(), dds::HeartbeatCap::kDefaultMaxKeys));

  const auto& order = machine.plan().order;
  const launch::VehicleTracker& first = monitor.vehicle(0);
  const auto one_summary = [&](std::size_t v) {
    return vehicles[v].summary ? std::vector<sim::ControllerSummary>{*vehicles[v].summary}
                               : std::vector<sim::ControllerSummary>{};
  };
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
    // Every vehicle: as `trustfly sim --fleet --json` has it, with what the launcher saw.
    core::Json per_vehicle = core::Json::array();
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      const launch::VehicleTracker& t = monitor.vehicle(v);
      const sim::ControllerSummary* s = vehicles[v].summary ? &*vehicles[v].summary : nullptr;
      core::Json j;
      if (fleet) {
        j = fleet_vehicle_json(manifest.fleet->vehicles[v], controllers[v], setup.vehicles[v].seed, t.spec(), s);
      } else {
        j = {{"vehicle_id", setup.vehicles[v].vehicle_id}, {"controller", controllers[v]}, {"seed", setup.vehicles[v].seed}};
        j["summary"] = s ? sim::summary_json(t.spec(), {*s}).at(0) : core::Json(nullptr);
      }
      j["states"] = t.states();
      j["missing_states"] = t.missing_states();
      j["reconstructed_states"] = t.reconstructed_states();
      j["faults"] = faults_json(t.faults());
      j["notes"] = vehicles[v].notes;
      per_vehicle.push_back(std::move(j));
    }
    core::Json out = {{"manifest", manifest.source_file},
                      {"result", launch::to_string(outcome)},
                      {"exit_code", exit_code},
                      {"failure", failure},
                      {"domain", manifest.domain_id},
                      {"mode", deploy::to_string(manifest.mode)},
                      {"seed", setup.vehicles.front().seed},
                      {"states", first.states()},
                      {"missing_states", first.missing_states()},
                      {"reconstructed_states", first.reconstructed_states()},
                      {"external_reference_active", first.external_reference_active()},
                      {"services", std::move(services)},
                      {"notes", notes},
                      {"summary", sim::summary_json(first.spec(), one_summary(0))},
                      {"vehicles", std::move(per_vehicle)}};
    if (fleet) out["fleet"] = sim::fleet_metrics_json(fleet_metrics);
    std::fputs(core::json_text(out).c_str(), stdout);
  } else {
    std::printf("trustfly up %s: %s%s\n", manifest.source_file.c_str(), launch::to_string(outcome),
                failure.empty() ? "" : (" (" + failure + ")").c_str());
    if (fleet) {
      for (std::size_t v = 0; v < vehicles.size(); ++v) {
        std::string text = fleet_vehicle_heading(manifest.fleet->vehicles[v], controllers[v], setup.vehicles[v].seed);
        if (vehicles[v].summary) text += sim::format_table(monitor.vehicle(v).spec(), one_summary(v));
        text += "  " + faults_text(monitor.vehicle(v).faults()) + "\n";
        std::fputs(text.c_str(), stdout);
      }
      std::fputs(sim::format_fleet_metrics(fleet_metrics).c_str(), stdout);
    } else if (vehicles.front().summary) {
      std::fputs(sim::format_table(first.spec(), one_summary(0)).c_str(), stdout);
    }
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
