#pragma once
// Process supervision for `trustfly up` (the process side of the launcher; the decisions
// are tf/launch/supervision.hpp's): starts service processes (each the leader of
// its own process group, pinned and prioritised best effort, killed with the launcher
// by PR_SET_PDEATHSIG), forwards their output line by line prefixed with the service
// name (and into <log dir>/<name>.log), reaps them, and stops whole process groups
// (SIGTERM, then SIGKILL after a grace period) so that nothing outlives the launcher.
// SIGINT/SIGTERM to the launcher are turned into a stop request it can poll.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tf/deploy/manifest.hpp"

namespace tf::launch {

/// Everything needed to start one service process.
struct ChildSpec {
  std::string name;
  std::filesystem::path executable;
  std::vector<std::string> args;  ///< after argv[0]
  std::vector<int> cpus;          ///< affinity; empty: inherit
  std::optional<deploy::Priority> priority;
  std::vector<deploy::EnvVar> env;  ///< added to (or replacing in) the launcher's environment
};

/// How a process ended.
struct ExitStatus {
  int code = 0;    ///< exit code when it exited
  int signal = 0;  ///< terminating signal, 0 when it exited
  /// The service's peak resident set since it exec'd (VmHWM, sampled while it ran), MiB.
  double peak_rss_mb = 0.0;
  bool success() const { return signal == 0 && code == 0; }
  /// "exited with code 1" or "was killed by signal 9 (SIGKILL)".
  std::string describe() const;
};

/// Resident set of a running child, sampled about once a second: the first sample taken
/// once it has run Processes::kRssSettle, and the newest. A service whose memory is
/// bounded shows (almost) no growth between the two over a long run.
struct RssTrend {
  double settled_mb = 0.0;
  double newest_mb = 0.0;
  double minute_mb = 0.0;  ///< the first sample after 60 s (0: the run was shorter)
  bool sampled = false;
  double high_water_mb = 0.0;  ///< VmHWM at the last look (every poll, from the start)
};

class Processes {
 public:
  struct Exit {
    std::size_t id;
    pid_t pid;
    ExitStatus status;
    RssTrend rss;  ///< of the run that ended
  };

  /// `log_dir`: when set, each service's lines also go to <log_dir>/<name>.log (created,
  /// truncated at the first start). Installs the SIGINT/SIGTERM handlers.
  explicit Processes(std::optional<std::filesystem::path> log_dir);
  /// Kills (SIGKILL) and reaps every process group still alive.
  ~Processes();
  Processes(const Processes&) = delete;
  Processes& operator=(const Processes&) = delete;

  std::size_t add(ChildSpec spec);
  const ChildSpec& spec(std::size_t id) const { return children_.at(id).spec; }

  /// Starts the child (again, after it ended). Throws std::runtime_error naming the
  /// service when the executable cannot be executed. Affinity or priority that is not
  /// permitted is logged as a warning and the child runs without it.
  pid_t start(std::size_t id);

  bool running(std::size_t id) const { return children_.at(id).pid > 0; }
  pid_t pid(std::size_t id) const { return children_.at(id).pid; }
  static constexpr std::chrono::seconds kRssSettle{5};
  const RssTrend& rss_trend(std::size_t id) const { return children_.at(id).rss; }

  /// Every pid this supervisor started, in start order (for the run report and tests).
  const std::vector<pid_t>& started_pids() const { return started_pids_; }

  /// Waits up to `timeout` for output, a child's exit or a stop signal; forwards complete
  /// output lines; returns the children that ended (reaped, their output drained).
  std::vector<Exit> poll(std::chrono::milliseconds timeout);

  /// The signal (SIGINT/SIGTERM) that asked the launcher to stop, 0 if none yet.
  int stop_signal() const { return stop_signal_; }

  /// Kills (SIGKILL) the child's process group now, e.g. when it has frozen; its exit is
  /// returned by a later poll().
  void kill(std::size_t id);

  /// Stops the running children, in `order`: SIGTERM to each process group, then SIGKILL
  /// to the groups still alive after `grace`. Returns their exits.
  std::vector<Exit> stop_all(const std::vector<std::size_t>& order, std::chrono::nanoseconds grace);

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = -1;
    int output_fd = -1;
    std::string partial_line;
    std::ofstream log;
    unsigned starts = 0;
    std::chrono::steady_clock::time_point started_at;
    std::chrono::steady_clock::time_point next_rss_sample;
    std::chrono::steady_clock::time_point next_high_water_look;
    RssTrend rss;
  };
  void sample_rss(Child& child);
  void drain(Child& child, bool to_eof);
  void emit(Child& child, const std::string& line);
  std::vector<Exit> reap();

  std::optional<std::filesystem::path> log_dir_;
  std::vector<Child> children_;
  std::vector<pid_t> started_pids_;
  int stop_signal_ = 0;
};

}  // namespace tf::launch
