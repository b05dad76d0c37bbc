// `trustfly up MANIFEST`: starts the service set of a deploy manifest (deploy/*.yaml) in
// its start order, each once the services it comes after are ready (heartbeat READY or
// RUNNING from its pid), prefixes their output with their names, restarts failed ones
// per policy, and ends the run when the plant ends the scenario, when a service fails,
// or on SIGINT/SIGTERM, stopping every process group it started. Meanwhile it records
// the true state stream and prints the tracking metrics exactly as `trustfly sim` does.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "run_monitor.hpp"
#include "supervisor.hpp"
#include "tf/core/json_text.hpp"
#include "tf/dds/participant.hpp"
#include "tf/deploy/executables.hpp"
#include "tf/deploy/fleet_run.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/deploy/start_order.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/security_options.hpp"
#include "tf/sim/summary.hpp"

namespace tf::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

struct UpOptions {
  std::string manifest;
  bool json = false;
  std::string log_dir;
  std::string run_dir;  // where recording services write (TRUSTFLY_RUN_DIR); default runs/<UTC time>
  std::optional<std::uint32_t> domain;
  std::optional<double> duration_s;
  std::optional<std::uint64_t> seed;
  bool dry_run = false;
  std::string security_dir;  // overrides the manifest's `security:`
};

enum class Outcome { kFinished, kFailed, kStopped };
const char* outcome_name(Outcome o) {
  return o == Outcome::kFinished ? "finished" : o == Outcome::kFailed ? "failed" : "stopped";
}

// Where each service is in its life, as the launcher sees it.
enum class Life { kWaiting, kStarting, kReady, kFinished, kRestartPending, kEnded };

struct Tracked {
  const deploy::ServiceSpec* spec = nullptr;
  std::size_t id = 0;  // in the supervisor
  Life life = Life::kWaiting;
  Clock::time_point started_at{}, restart_at{};
  unsigned restarts = 0;
  std::optional<ExitStatus> last_exit;
  std::vector<pid_t> pids;
  double peak_rss_mb = 0.0;  // over all its runs
  RssTrend rss;              // of its last run
  std::string killed_for;    // why the launcher killed its current run, if it did

  void ended(const Supervisor::Exit& e) {
    last_exit = e.status;
    peak_rss_mb = std::max(peak_rss_mb, e.status.peak_rss_mb);
    rss = e.rss;
  }
  std::string memory_text() const {
    if (!last_exit) return {};
    char text[96];
    if (rss.sampled) {
      std::snprintf(text, sizeof text, ", peak RSS %.1f MB (%.1f MB after %lld s, %.1f MB at the end)", peak_rss_mb,
                    rss.settled_mb, static_cast<long long>(Supervisor::kRssSettle.count()), rss.newest_mb);
    } else {
      std::snprintf(text, sizeof text, ", peak RSS %.1f MB", peak_rss_mb);
    }
    return text;
  }
};

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

std::string command_line(const ChildSpec& c) {
  std::string line = c.executable.string();
  for (const auto& a : c.args) line += " " + a;
  return line;
}

std::string placement(const deploy::ServiceSpec& s) {
  std::string out;
  if (!s.cpus.empty()) {
    out += "cpu ";
    for (std::size_t i = 0; i < s.cpus.size(); ++i) out += (i ? "," : "") + std::to_string(s.cpus[i]);
  }
  if (s.priority) {
    out += std::string(out.empty() ? "" : ", ") +
           (s.priority->kind == deploy::Priority::Kind::kFifo ? "SCHED_FIFO " : "nice ") +
           std::to_string(s.priority->value);
  }
  return out.empty() ? "unpinned" : out;
}

class Launcher {
 public:
  Launcher(const UpOptions& options) : options_(options) {}

  int run() {
    load();
    if (options_.dry_run) return print_plan();
    dds::Participant participant(participant_options());
    RunMonitor monitor(participant, spec_, seed_, manifest_.mode == deploy::RunMode::kLockstep);
    ForeignWriterWatch foreign(participant, manifest_.foreign_roles);
    Supervisor supervisor(options_.log_dir.empty() ? std::nullopt : std::optional<fs::path>(options_.log_dir));
    for (std::size_t i = 0; i < manifest_.services.size(); ++i) {
      services_[i].id = supervisor.add(children_[i]);
    }
    spdlog::info("{}: {} service(s) on DDS domain {} ({}), {} mode, scenario '{}' ({} steps), seed {}",
                 manifest_.source_file, manifest_.services.size(), manifest_.domain_id,
                 dds::describe_config_choice(participant_options()), deploy::to_string(manifest_.mode),
                 spec_.name, spec_.step_count(), seed_);

    if (wait_for_foreign_roles(supervisor, foreign)) supervise(supervisor, monitor);
    wind_down(supervisor, monitor);
    return report(monitor);
  }

 private:
  void load() {
    deploy::LoadOptions lo;
    lo.cpu_count = std::max(1u, std::thread::hardware_concurrency());
    for (const auto& t : dds::topic_table()) lo.known_topics.emplace_back(t.name);
    manifest_ = deploy::load_manifest(options_.manifest, lo);
    if (options_.domain) manifest_.domain_id = *options_.domain;
    if (options_.duration_s) manifest_.duration_s = *options_.duration_s;
    if (options_.seed) manifest_.seed = *options_.seed;
    if (!options_.security_dir.empty())
      manifest_.security_dir = fs::absolute(options_.security_dir).lexically_normal().string();
    check_security_files();
    std::optional<deploy::ExpandedFleet> fleet;
    if (manifest_.fleet) fleet = expand_fleet();
    // The launcher loads the scenario too: a bad scenario fails here, before any process
    // starts, and its trajectory is the reference of the metrics (a fleet's: vehicle 1's).
    spec_ = scenario::load_scenario(fleet ? fleet->scenarios.front().path : manifest_.scenario_path);
    if (manifest_.duration_s) spec_.duration_s = *manifest_.duration_s;
    if (manifest_.peer_timeout_s) spec_.peer_timeout_s = *manifest_.peer_timeout_s;
    seed_ = manifest_.seed.value_or(spec_.seed);
    if (fleet) seed_ = manifest_.fleet->vehicles.front().seed.value_or(seed_);
    order_ = deploy::start_order(manifest_);
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the trustfly executable (/proc/self/exe): " + ec.message());
    for (const auto& s : manifest_.services) {
      ChildSpec c;
      c.name = s.name;
      c.executable = deploy::find_executable(s.executable, self);
      c.args = deploy::service_arguments(manifest_, s);
      c.cpus = s.cpus;
      c.priority = s.priority;
      c.env = s.env;
      children_.push_back(std::move(c));
      Tracked t;
      t.spec = &s;
      services_.push_back(t);
    }
    plant_ = manifest_.plant_index();
    plants_ = manifest_.plant_indexes();
    // Recording services (the logger) write into the run directory, handed to every
    // service as TRUSTFLY_RUN_DIR; made only when the set records and not for --dry-run.
    const bool records = std::any_of(manifest_.services.begin(), manifest_.services.end(),
                                     [](const deploy::ServiceSpec& s) { return s.executable == "trustfly-logger"; });
    if (records && !options_.dry_run) {
      if (run_dir_.empty()) run_dir_ = options_.run_dir.empty() ? new_run_directory("runs") : fs::path(options_.run_dir);
      fs::create_directories(run_dir_);
      for (auto& c : children_) c.env.push_back({"TRUSTFLY_RUN_DIR", run_dir_.string()});
      spdlog::info("recording into {}", (run_dir_ / "run.mcap").string());
    }
  }

  // A fleet (tf/deploy/fleet_expansion.hpp): the vehicles' scenario files go into the run
  // directory (made now, also without a logger) and the manifest becomes the expanded set.
  deploy::ExpandedFleet expand_fleet() {
    run_dir_ = options_.run_dir.empty() ? new_run_directory("runs") : fs::path(options_.run_dir);
    fs::create_directories(run_dir_);
    deploy::ExpandedFleet fleet = deploy::expand_fleet(manifest_, fs::absolute(run_dir_).string());
    deploy::write_scenario_files(fleet.scenarios);
    manifest_ = fleet.manifest;
    spdlog::info("fleet of {} vehicles: {} services, vehicle scenarios in {}", manifest_.fleet->vehicles.size(),
                 manifest_.services.size(), run_dir_.string());
    return fleet;
  }

  // runs/<UTC time>, or runs/<UTC time>-2, -3 ... when two launchers start in one second.
  static fs::path new_run_directory(const fs::path& parent) {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
    fs::create_directories(parent);
    for (int n = 1;; ++n) {
      const fs::path dir = parent / (n == 1 ? std::string(stamp) : std::string(stamp) + "-" + std::to_string(n));
      if (fs::create_directory(dir)) return dir;
    }
  }

  std::string dds_config() const {
    return manifest_.cyclonedds_config.empty() ? std::string() : "file://" + manifest_.cyclonedds_config;
  }

  dds::ParticipantOptions participant_options() const {
    dds::ParticipantOptions p{manifest_.domain_id, dds_config()};
    p.security = launcher_security_;
    // A fleet: the launcher's state reader (its metrics) follows vehicle 1; heartbeats are fleet-wide.
    if (manifest_.fleet) p.vehicle_scope = manifest_.fleet->vehicles.front().vehicle_id;
    return p;
  }

  // A secured set: every identity is checked before anything starts (the plugins' own
  // error at a service's start is far less clear).
  void check_security_files() {
    if (manifest_.security_dir.empty()) return;
    for (const auto& s : manifest_.services) service::security_files({manifest_.security_dir, s.name}, manifest_.domain_id);
    launcher_security_ = service::security_files({manifest_.security_dir, "launcher"}, manifest_.domain_id);
  }

  int print_plan() const {
    std::printf("%s: DDS domain %u, %s, scenario %s (%llu steps), seed %llu\n", manifest_.source_file.c_str(),
                manifest_.domain_id, deploy::to_string(manifest_.mode), manifest_.scenario_path.c_str(),
                static_cast<unsigned long long>(spec_.step_count()), static_cast<unsigned long long>(seed_));
    for (const auto& role : manifest_.foreign_roles)
      std::printf("  wait for a foreign writer of %s (at most %s)\n", role.c_str(), seconds(manifest_.foreign_timeout_s).c_str());
    for (std::size_t n = 0; n < order_.size(); ++n) {
      const auto& s = manifest_.services[order_[n]];
      std::string after;
      for (const auto& a : s.after) after += (after.empty() ? "" : ", ") + a;
      std::printf("  %zu. %s [%s; ready: %s; restart: %s%s]%s\n     %s\n", n + 1, s.name.c_str(), placement(s).c_str(),
                  deploy::to_string(s.ready), deploy::to_string(s.restart.policy),
                  s.restart.policy == deploy::RestartPolicy::kOnFailure
                      ? (", at most " + std::to_string(s.restart.max_restarts)).c_str()
                      : "",
                  after.empty() ? "" : (" after " + after).c_str(), command_line(children_[order_[n]]).c_str());
    }
    return 0;
  }

  bool stopping_signal(const Supervisor& supervisor) {
    if (supervisor.stop_signal() == 0) return false;
    outcome_ = Outcome::kStopped;
    stop_signal_ = supervisor.stop_signal();
    failure_ = std::string("stopped by SIG") + sigabbrev_np(stop_signal_);
    return true;
  }

  // Before anything starts: every foreign role needs a discovered writer.
  bool wait_for_foreign_roles(Supervisor& supervisor, ForeignWriterWatch& foreign) {
    if (manifest_.foreign_roles.empty()) return true;
    for (const auto& r : manifest_.foreign_roles) spdlog::info("waiting for a foreign writer of '{}'", r);
    const auto give_up = Clock::now() + std::chrono::duration<double>(manifest_.foreign_timeout_s);
    while (true) {
      supervisor.poll(milliseconds(50));
      foreign.poll();
      if (stopping_signal(supervisor)) return false;
      const std::string* missing = foreign.first_missing();
      if (!missing) return true;
      if (Clock::now() >= give_up) {
        outcome_ = Outcome::kFailed;
        failure_ = "no writer of the foreign role '" + *missing + "' was discovered on DDS domain " +
                   std::to_string(manifest_.domain_id) + " within " + seconds(manifest_.foreign_timeout_s) +
                   " (foreign_timeout_s): start the participant that publishes it, on the same domain and network";
        return false;
      }
    }
  }

  bool ready_to_start(const Tracked& t) const {
    for (const auto& dep : t.spec->after) {
      const auto& d = services_[static_cast<std::size_t>(manifest_.find(dep) - manifest_.services.data())];
      if (d.life != Life::kReady && d.life != Life::kFinished) return false;
    }
    return true;
  }

  void start(Supervisor& supervisor, Tracked& t) {
    const pid_t pid = supervisor.start(t.id);
    t.pids.push_back(pid);
    t.started_at = Clock::now();
    t.life = t.spec->ready == deploy::Readiness::kStarted ? Life::kReady : Life::kStarting;
    spdlog::info("started {} (pid {}, {}{}): {}", t.spec->name, pid, placement(*t.spec),
                 t.restarts ? ", restart " + std::to_string(t.restarts) : "", command_line(supervisor.spec(t.id)));
  }

  void fail(std::string why) {
    if (!failure_.empty()) return;  // keep the first cause
    outcome_ = Outcome::kFailed;
    failure_ = std::move(why);
  }

  // Handles a process end during the run; returns true when the run is over.
  bool on_exit(const Supervisor::Exit& e, Tracked& t) {
    const bool before_ready = t.life == Life::kStarting;
    const std::string killed_for = std::exchange(t.killed_for, {});
    t.ended(e);
    const bool is_plant = std::any_of(plants_.begin(), plants_.end(), [&](std::size_t i) { return &t == &services_[i]; });
    if (e.status.success()) {
      t.life = Life::kFinished;
      if (is_plant) {
        spdlog::info("{} (pid {}) ended the scenario", t.spec->name, e.pid);
        // A fleet's run ends when every vehicle's plant has.
        if (!std::all_of(plants_.begin(), plants_.end(), [&](std::size_t i) { return services_[i].life == Life::kFinished; }))
          return false;
        outcome_ = Outcome::kFinished;
        return true;
      }
      spdlog::info("{} (pid {}) finished", t.spec->name, e.pid);
      return false;
    }
    const auto& r = t.spec->restart;
    if (r.policy == deploy::RestartPolicy::kOnFailure && t.restarts < r.max_restarts) {
      ++t.restarts;
      t.life = Life::kRestartPending;
      t.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(r.backoff_s));
      spdlog::warn("{} (pid {}) {}{}: restarting it in {} (restart {} of {})", t.spec->name, e.pid,
                   e.status.describe(), killed_for.empty() ? "" : " by the launcher: " + killed_for, seconds(r.backoff_s), t.restarts, r.max_restarts);
      return false;
    }
    t.life = Life::kEnded;
    fail("service '" + t.spec->name + "' (" + t.spec->executable + ", pid " + std::to_string(e.pid) + ") " +
         e.status.describe() + (killed_for.empty() ? "" : " by the launcher: " + killed_for) +
         (before_ready ? " before it was ready (its last lines are above)" : "") +
         (r.policy == deploy::RestartPolicy::kOnFailure ? " after " + std::to_string(t.restarts) + " restart(s)" : ""));
    return true;
  }

  // A ready service that still runs but whose heartbeat thread has gone quiet is frozen as
  // a whole (SIGSTOP, a stall of its DDS stack, starvation): kill it, so that its restart
  // policy or the run's failure follows as for a crash. Services that said FINISHED or
  // FAILED are on their way out and are left to exit.
  void kill_silent_services(Supervisor& supervisor, const RunMonitor& monitor, Clock::time_point now) {
    for (Tracked& t : services_) {
      if (t.life != Life::kReady || !t.killed_for.empty() || t.spec->silence_timeout_s <= 0.0 ||
          !supervisor.running(t.id))
        continue;
      const HeartbeatSeen* hb = monitor.heartbeat(supervisor.pid(t.id));
      if (!hb || hb->state == trustfly_SERVICE_STATE_FINISHED || hb->state == trustfly_SERVICE_STATE_FAILED) continue;
      const double silent_s = std::chrono::duration<double>(now - hb->received_at).count();
      if (silent_s < t.spec->silence_timeout_s) continue;
      t.killed_for = "no heartbeat for " + seconds(silent_s) + " (silence_timeout_s " +
                     seconds(t.spec->silence_timeout_s) + "): frozen";
      spdlog::error("{} (pid {}): {}; killing it", t.spec->name, supervisor.pid(t.id), t.killed_for);
      supervisor.kill(t.id);
    }
  }

  void supervise(Supervisor& supervisor, RunMonitor& monitor) {
    std::optional<Clock::time_point> plant_finished_at;
    while (true) {
      const auto exits = supervisor.poll(milliseconds(10));
      monitor.poll();
      if (stopping_signal(supervisor)) return;
      for (const auto& e : exits) {
        Tracked& t = *std::find_if(services_.begin(), services_.end(), [&](const Tracked& x) { return x.id == e.id; });
        if (on_exit(e, t)) return;
      }
      const auto now = Clock::now();
      for (std::size_t i : order_) {
        Tracked& t = services_[i];
        if (t.life == Life::kStarting) {
          const HeartbeatSeen* hb = monitor.heartbeat(supervisor.pid(t.id));
          if (hb && (hb->state == trustfly_SERVICE_STATE_READY || hb->state == trustfly_SERVICE_STATE_RUNNING ||
                     hb->state == trustfly_SERVICE_STATE_FINISHED)) {
            t.life = Life::kReady;
            spdlog::info("{} is ready (heartbeat {} after {}{})", t.spec->name, to_string(hb->state),
                         seconds(std::chrono::duration<double>(now - t.started_at).count()),
                         hb->detail.empty() ? "" : ": " + hb->detail);
          } else if (now - t.started_at > std::chrono::duration<double>(t.spec->ready_timeout_s)) {
            fail("service '" + t.spec->name + "' (pid " + std::to_string(supervisor.pid(t.id)) + ") was not ready within " +
                 seconds(t.spec->ready_timeout_s) + " (ready_timeout_s): " +
                 (hb ? std::string("its last heartbeat says ") + to_string(hb->state) +
                           (hb->detail.empty() ? "" : " ('" + hb->detail + "')")
                     : "no heartbeat from its pid on DDS domain " + std::to_string(manifest_.domain_id)));
            return;
          }
        }
        if ((t.life == Life::kWaiting && ready_to_start(t)) || (t.life == Life::kRestartPending && now >= t.restart_at)) {
          try {
            start(supervisor, t);
          } catch (const std::exception& ex) {
            fail(ex.what());
            return;
          }
        }
      }
      kill_silent_services(supervisor, monitor, now);
      if (plant_) {
        const Tracked& p = services_[*plant_];
        // RUNNING: the plant has matched its peers.
        const HeartbeatSeen* beat = supervisor.running(p.id) ? monitor.heartbeat(supervisor.pid(p.id)) : nullptr;
        if (beat && (beat->state == trustfly_SERVICE_STATE_RUNNING || beat->state == trustfly_SERVICE_STATE_FINISHED) &&
            !plant_started_logged_) {
          spdlog::info("{} is running: the scenario started", p.spec->name);
          plant_started_logged_ = true;
        }
        const HeartbeatSeen* hb = p.life == Life::kReady ? monitor.heartbeat(supervisor.pid(p.id)) : nullptr;
        if (hb && hb->state == trustfly_SERVICE_STATE_FINISHED && !plant_finished_at) plant_finished_at = now;
        // The plant said FINISHED; its exit normally follows within a few seconds (it waits
        // for its last states to be acknowledged). If it hangs, the run is over anyway.
        if (plant_finished_at && now - *plant_finished_at > std::chrono::duration<double>(manifest_.stop_timeout_s + 5.0)) {
          spdlog::warn("{} said FINISHED but has not exited; stopping it", p.spec->name);
          outcome_ = Outcome::kFinished;
          return;
        }
      } else if (std::all_of(services_.begin(), services_.end(), [](const Tracked& t) { return t.life == Life::kFinished; })) {
        outcome_ = Outcome::kFinished;
        return;
      }
    }
  }

  void wind_down(Supervisor& supervisor, RunMonitor& monitor) {
    auto record = [&](const std::vector<Supervisor::Exit>& exits, bool stopped_by_us) {
      for (const auto& e : exits) {
        Tracked& t = *std::find_if(services_.begin(), services_.end(), [&](const Tracked& x) { return x.id == e.id; });
        t.ended(e);
        t.life = e.status.success() ? Life::kFinished : Life::kEnded;
        if (!e.status.success() && !stopped_by_us)
          fail("service '" + t.spec->name + "' (pid " + std::to_string(e.pid) + ") " + e.status.describe() +
               " after the plant ended the scenario");
        spdlog::info("{} (pid {}) {}", t.spec->name, e.pid, e.status.describe());
      }
    };
    if (outcome_ == Outcome::kFinished) {
      // The others end by themselves after the last step; give them the stop timeout.
      const auto give_up = Clock::now() + std::chrono::duration<double>(manifest_.stop_timeout_s);
      auto any_running = [&] {
        for (const auto& t : services_)
          if (supervisor.running(t.id)) return true;
        return false;
      };
      while (any_running() && Clock::now() < give_up && supervisor.stop_signal() == 0) {
        record(supervisor.poll(milliseconds(10)), false);
        monitor.poll();
      }
    }
    std::vector<std::size_t> reverse;
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) reverse.push_back(services_[*it].id);
    const auto grace = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(manifest_.stop_timeout_s));
    for (const auto id : reverse)
      if (supervisor.running(id)) spdlog::info("stopping {} (pid {})", supervisor.spec(id).name, supervisor.pid(id));
    record(supervisor.stop_all(reverse, grace), true);
    monitor.poll();
    std::string pids;
    for (pid_t p : supervisor.started_pids()) pids += (pids.empty() ? "" : " ") + std::to_string(p);
    spdlog::info("all services stopped (pids {})", pids);
  }

  int report(RunMonitor& monitor) {
    int exit_code = outcome_ == Outcome::kFinished ? 0 : outcome_ == Outcome::kFailed ? 1 : 128 + stop_signal_;
    if (outcome_ == Outcome::kFinished) {
      spdlog::info("run finished: {}", plant_ ? "the plant ended the scenario" : "every service finished");
    } else {
      spdlog::error("run {}: {}", outcome_name(outcome_), failure_);
    }
    std::vector<sim::ControllerSummary> summaries;
    const std::string controller = monitor.controller_id().empty() ? spec_.controllers.default_controller
                                                                   : monitor.controller_id();
    monitor.complete_prefix(controller, manifest_.mode == deploy::RunMode::kLockstep);
    const std::uint64_t states = monitor.states();
    std::vector<std::string> notes;
    if (states > 0) {
      sim::RunResult run;
      run.controller = controller;
      run.seed = seed_;
      run.metrics = monitor.metrics();
      run.wall_time_s = monitor.wall_s();
      summaries.push_back(sim::summarize(spec_, controller, {run}));
      if (!summaries.back().all_finite && exit_code == 0) exit_code = 3;  // diverged, as `trustfly sim`
      if (states != spec_.step_count() + 1 || monitor.missing_states() > 0) {
        notes.push_back("partial run: " + std::to_string(states) + " of " + std::to_string(spec_.step_count() + 1) +
                        " states (steps " + std::to_string(monitor.first_step()) + ".." + std::to_string(monitor.last_step()) +
                        ", " + std::to_string(monitor.missing_states()) + " missing)");
      }
    } else if (plant_) {  // a set without the plant (e.g. a learner host) has no states of its own to show
      notes.push_back("no state was received from the plant");
    }
    if (plant_ && !services_[*plant_].pids.empty()) {
      // A crash travels in the plant's FINISHED heartbeat (its detail starts with it).
      const HeartbeatSeen* hb = monitor.heartbeat(services_[*plant_].pids.back());
      if (hb && hb->state == trustfly_SERVICE_STATE_FINISHED && hb->detail.starts_with("crashed at"))
        notes.push_back("the vehicle " + hb->detail.substr(0, hb->detail.find(';')));
    }
    if (const auto& s = monitor.setpoints(); s.accepted + s.rejected > 0)
      notes.push_back(fmt::format("external setpoints: {} accepted, {} refused{}{}", s.accepted, s.rejected,
                                  s.rejected ? " (last: " + s.last_reason + ")" : std::string(),
                                  s.failsafe ? "; the failsafe flew after a stream of refused setpoints" : ""));
    if (monitor.external_reference_active())
      notes.push_back("an external reference (trustfly/reference/setpoint) was active: the controller followed it, "
                      "the errors are against the scenario's trajectory");
    if (manifest_.mode != deploy::RunMode::kLockstep && plant_ && !services_[*plant_].pids.empty()) {
      // The plant's loop figures travel in its FINISHED heartbeat; the controller's
      // deadline misses in its status.
      const HeartbeatSeen* hb = monitor.heartbeat(services_[*plant_].pids.back());
      if (hb && hb->state == trustfly_SERVICE_STATE_FINISHED) notes.push_back("plant " + hb->detail);
      const auto& latency = monitor.controller_loop_latency();
      notes.push_back(fmt::format("controller: {} deadline misses of the measured state; loop latency state->command "
                                  "p50/p99/max {:.1f}/{:.1f}/{:.1f} us",
                                  monitor.deadline_misses(), 1e6 * latency.p50_s, 1e6 * latency.p99_s,
                                  1e6 * latency.max_s));
    }
    if (manifest_.fleet)
      notes.push_back("a fleet of " + std::to_string(manifest_.fleet->vehicles.size()) + " vehicles: the summary is vehicle " +
                      std::to_string(manifest_.fleet->vehicles.front().vehicle_id) +
                      "'s; every vehicle's and the fleet's metrics (minimum separation, near-misses): trustfly sim --fleet " +
                      options_.manifest + (manifest_.mode == deploy::RunMode::kLockstep ? " (the same numbers)" : ""));
    if (monitor.heartbeats_refused() > 0)
      notes.push_back(fmt::format("{} heartbeats refused: more than {} services (name, pid) were heard on the domain",
                                  monitor.heartbeats_refused(), dds::HeartbeatCap::kDefaultMaxKeys));
    if (monitor.plant_restarts() > 0)
      notes.push_back("the plant restarted the scenario " + std::to_string(monitor.plant_restarts()) +
                      " time(s); the metrics are of its last run");

    if (options_.json) {
      core::Json services = core::Json::array();
      for (const std::size_t n : order_) {
        const auto& t = services_[n];
        // What the service said last (its FINISHED heartbeat carries its refusals and drops).
        const HeartbeatSeen* hb = t.pids.empty() ? nullptr : monitor.heartbeat(t.pids.back());
        services.push_back({{"name", t.spec->name},
                            {"last_heartbeat_detail", hb ? hb->detail : std::string()},
                            {"executable", t.spec->executable},
                            {"pids", t.pids},
                            {"restarts", t.restarts},
                            {"exit", t.last_exit ? t.last_exit->describe() : "not started"},
                            {"peak_rss_mb", t.peak_rss_mb},
                            {"rss_settled_mb", t.rss.settled_mb},
                            {"rss_1min_mb", t.rss.minute_mb},
                            {"rss_end_mb", t.rss.newest_mb}});
      }
      const core::Json out = {{"manifest", manifest_.source_file},
                              {"result", outcome_name(outcome_)},
                              {"exit_code", exit_code},
                              {"failure", failure_},
                              {"domain", manifest_.domain_id},
                              {"mode", deploy::to_string(manifest_.mode)},
                              {"seed", seed_},
                              {"states", states},
                              {"missing_states", monitor.missing_states()},
                              {"reconstructed_states", monitor.reconstructed_states()},
                              {"external_reference_active", monitor.external_reference_active()},
                              {"services", std::move(services)},
                              {"notes", notes},
                              {"summary", sim::summary_json(spec_, summaries)}};
      std::fputs(core::json_text(out).c_str(), stdout);
    } else {
      std::printf("trustfly up %s: %s%s\n", manifest_.source_file.c_str(), outcome_name(outcome_),
                  failure_.empty() ? "" : (" (" + failure_ + ")").c_str());
      if (!summaries.empty()) std::fputs(sim::format_table(spec_, summaries).c_str(), stdout);
      for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
      std::string line = "services:\n";
      for (std::size_t n = 0; n < order_.size(); ++n) {
        const auto& t = services_[order_[n]];
        line += std::string("  ") + t.spec->name + ": " +
                (t.last_exit ? t.last_exit->describe() : std::string("not started")) +
                (t.restarts ? " (" + std::to_string(t.restarts) + " restart(s))" : "") + t.memory_text() + "\n";
      }
      std::fputs(line.c_str(), stdout);
    }
    std::fflush(stdout);
    return exit_code;
  }

  UpOptions options_;
  deploy::Manifest manifest_;
  sim::ScenarioSpec spec_;
  std::uint64_t seed_ = 0;
  std::vector<std::size_t> order_;
  std::vector<ChildSpec> children_;
  dds::SecurityFiles launcher_security_;
  fs::path run_dir_;
  std::vector<Tracked> services_;
  std::optional<std::size_t> plant_;
  std::vector<std::size_t> plants_;  ///< every vehicle's plant (one without a fleet)
  bool plant_started_logged_ = false;  ///< "the scenario started" said once
  Outcome outcome_ = Outcome::kFailed;
  std::string failure_;
  int stop_signal_ = 0;
};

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
  cmd->add_option("--domain", options->domain, "override the manifest's DDS domain");
  cmd->add_option("--duration", options->duration_s, "override the scenario's duration, s")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", options->seed, "override the run seed");
  cmd->add_option("--security", options->security_dir,
                  "DDS Security directory (`trustfly security init`) for every service; overrides the manifest's");
  cmd->add_flag("--dry-run", options->dry_run, "check the manifest and print the start plan; start nothing");
  cmd->callback([&action, options] { action = [options] { return Launcher(*options).run(); }; });
}

}  // namespace tf::cli
