#pragma once
// The decisions of `trustfly up`, as a state machine that owns no process, no clock and
// no DDS: events in (a process started or exited, a heartbeat seen, a foreign writer
// discovered, a stop signal, time passing), actions out (start a service, kill one, stop
// every process, log a line). The launcher (services/trustfly/up_run.cpp) carries the
// actions out with tf::launch::Processes and feeds back what happened, so every rule
// here (start order and readiness gates, restarts, frozen services, the end of a run)
// is tested with event sequences alone (tests/launch).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tf/deploy/manifest.hpp"

namespace tf::launch {

/// The state a service's heartbeat reports (trustfly_ServiceState, without the IDL).
enum class BeatState { kStarting, kReady, kRunning, kStopping, kFinished, kFailed };
const char* to_string(BeatState state);

/// Where a service is in its life, as the launcher sees it.
enum class Life {
  kWaiting,         ///< not started: a service it comes after is not ready yet
  kStarting,        ///< its process runs; not ready yet
  kReady,           ///< its heartbeat said READY (or it counts as ready once started)
  kRunning,         ///< its heartbeat said RUNNING (the plant: the scenario started)
  kFrozen,          ///< ready, but its heartbeat went silent: killed, its exit pending
  kRestartPending,  ///< failed; starts again after its backoff
  kFinished,        ///< exited 0
  kFailed,          ///< ended for good: failed without a restart left, or stopped by us
};
const char* to_string(Life life);

enum class Outcome { kFinished, kFailed, kStopped };
const char* to_string(Outcome outcome);

/// Everything the machine needs to know of the manifest.
struct Plan {
  struct Service {
    std::string name, executable;
    std::vector<std::size_t> after;  ///< indexes of the services it starts after
    bool ready_when_started = false;
    double ready_timeout_s = 30.0;
    double silence_timeout_s = 5.0;  ///< 0: never killed for silence
    deploy::RestartSpec restart;
    bool plant = false;  ///< ends the scenario (one per vehicle in a fleet)
  };
  std::vector<Service> services;  ///< in manifest order
  std::vector<std::size_t> order;  ///< start order (deploy::start_order); stop in reverse
  std::vector<std::string> foreign_roles;
  double foreign_timeout_s = 30.0;
  double stop_timeout_s = 5.0;
  std::uint32_t domain_id = 0;
};
/// Throws what deploy::start_order throws (unknown or cyclic `after:`).
Plan make_plan(const deploy::Manifest& manifest);

/// What one process's end looked like.
struct ProcessExit {
  int pid = 0;
  bool success = false;  ///< exited with code 0
  std::string describe;  ///< "exited with code 1", "was killed by signal 9 (SIGKILL)"
};

struct Action {
  enum class Kind {
    kStart,    ///< start `service` now; answer with started() or start_failed()
    kKill,     ///< SIGKILL `service`'s process group (its exit follows as exited())
    kStopAll,  ///< the run is over: stop every process still running, in `stop_order`
    kLog,      ///< tell the user `text` at `level`
  };
  enum class Level { kInfo, kWarn, kError };
  Kind kind = Kind::kLog;
  std::size_t service = 0;
  Level level = Level::kInfo;
  std::string text;
};
using Actions = std::vector<Action>;

class Supervision {
 public:
  /// The phases of a run: waiting for foreign writers, supervising, letting the services
  /// end by themselves after a finished run (at most stop_timeout_s), then stopping.
  enum class Phase { kForeignWait, kRunning, kDraining, kStopping };

  explicit Supervision(Plan plan);

  /// The run begins at `now_s` (a monotonic clock's seconds, also for every event below).
  Actions begin(double now_s);
  /// A kStart was carried out: the service runs as `pid`.
  Actions started(std::size_t service, int pid, double now_s);
  /// A kStart could not be carried out (`why`: the error, naming the service): the run fails.
  Actions start_failed(std::size_t service, const std::string& why);
  /// The service's current process ended.
  Actions exited(std::size_t service, const ProcessExit& exit, double now_s);
  /// The newest heartbeat of the service's process `pid`, received at `received_s`
  /// (repeating the same beat is harmless: silence counts from `received_s`).
  void heartbeat(std::size_t service, int pid, BeatState state, const std::string& detail, double received_s);
  /// A writer of the foreign role `topic` was discovered.
  void foreign_writer_seen(const std::string& topic);
  /// SIGINT/SIGTERM to the launcher.
  Actions stop_signal(int signo, const std::string& signal_name);
  /// Time passed: readiness, timeouts, restarts and starts, the end of the run.
  Actions tick(double now_s);

  Phase phase() const { return phase_; }
  /// True once kStopAll was issued: the launcher stops the processes, feeds their exits
  /// and reports.
  bool over() const { return phase_ == Phase::kStopping; }
  Outcome outcome() const { return outcome_; }
  /// The first cause of a failed or stopped run ("" when finished).
  const std::string& failure() const { return failure_; }
  int stop_signo() const { return stop_signo_; }
  /// Whether the set has a plant (its run ends with the plant's; else with every service).
  bool has_plant() const;

  struct Status {
    Life life = Life::kWaiting;
    std::vector<int> pids;  ///< every process it ran, in order
    unsigned restarts = 0;
    std::optional<std::string> last_exit;  ///< describe() of its last end
  };
  const Status& status(std::size_t service) const { return tracked_.at(service).status; }
  const Plan& plan() const { return plan_; }
  /// Services in the reverse start order (the order kStopAll stops them in).
  std::vector<std::size_t> stop_order() const;

 private:
  struct Beat {
    int pid = 0;
    BeatState state = BeatState::kStarting;
    std::string detail;
    double received_s = 0.0;
  };
  struct Tracked {
    Status status;
    bool alive = false;
    double started_s = 0.0, restart_at_s = 0.0;
    std::optional<Beat> beat;  ///< the newest of its current process
    std::string killed_for;    ///< why we killed its current process, if we did
    std::optional<double> said_finished_s;  ///< a plant's FINISHED beat, first seen
    bool said_running = false;
  };

  bool ready_for_dependents(std::size_t service) const;
  bool any_alive() const;
  void fail(std::string why);
  Actions stop_all();
  Actions exited_while_running(std::size_t service, const ProcessExit& exit, double now_s);
  void start_ready(Actions& out, double now_s);
  void kill_silent(Actions& out, double now_s);
  bool plants_done(Actions& out, double now_s);
  void finish(double now_s);
  void ready_from_beats(Actions& out, double now_s);

  Plan plan_;
  std::vector<Tracked> tracked_;
  std::vector<bool> foreign_found_;
  Phase phase_ = Phase::kForeignWait;
  double foreign_give_up_s_ = 0.0, drain_give_up_s_ = 0.0;
  Outcome outcome_ = Outcome::kFailed;
  std::string failure_;
  int stop_signo_ = 0;
};

}  // namespace tf::launch
