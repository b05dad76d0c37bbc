#pragma once
// A deploy manifest (deploy/*.yaml) as plain values: which services `trustfly up` starts,
// how (CPU affinity, scheduling, environment, restart policy, readiness, start order) and
// on which DDS domain, scenario and mode. Built by load_manifest (manifest_loader.hpp);
// paths in it are already resolved against the manifest's directory.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tf/deploy/fleet.hpp"
#include "tf/params/fields.hpp"

namespace tf::deploy {

enum class RunMode { kLockstep, kRealtime };
const char* to_string(RunMode mode);

enum class RestartPolicy { kNever, kOnFailure };
const char* to_string(RestartPolicy policy);

/// What a failed service gets. "Failed" means it exited non-zero or was killed while the
/// launcher was not stopping it; a service that exits 0 has finished and is never restarted.
struct RestartSpec {
  RestartPolicy policy = RestartPolicy::kNever;
  double backoff_s = 1.0;
  std::uint32_t max_restarts = 3;
  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};
/// A service's `restart:` mapping; also `policy` (never or on-failure), or the policy alone.
inline constexpr params::Field<RestartSpec> kRestartFields[] = {
    {"backoff_s", "s", &RestartSpec::backoff_s, params::closed(0.0, 600.0), "wait before each restart"},
    {"max_restarts", "", &RestartSpec::max_restarts, params::closed(0.0, 100.0), "restarts allowed over the run"},
};

/// When a started service counts as ready (its dependents start only then).
enum class Readiness {
  kHeartbeat,  ///< its heartbeat (same pid) was seen with state READY or RUNNING
  kStarted,    ///< as soon as its process is running
};
const char* to_string(Readiness readiness);

/// Scheduling request, applied best effort (a warning when not permitted).
struct Priority {
  enum class Kind { kFifo, kNice };
  Kind kind = Kind::kNice;
  int value = 0;  ///< SCHED_FIFO priority in kFifoPriorityRange, or nice value in kNiceRange
  void validate() const;
};
inline constexpr params::Range kFifoPriorityRange = params::closed(1.0, 99.0);
inline constexpr params::Range kNiceRange = params::closed(-20.0, 19.0);

/// A configuration file handed to a service as `--<option> <absolute path>`.
struct ConfigFile {
  std::string option;  ///< without the leading dashes, e.g. "learner-config"
  std::string path;    ///< absolute (resolved against the manifest's directory)
};

struct EnvVar {
  std::string name;
  std::string value;
};

struct ServiceSpec {
  std::string name;        ///< unique within the manifest; log prefix and log file name
  std::string executable;  ///< a known trustfly service executable (executables.hpp)
  std::vector<std::string> args;  ///< extra arguments, after the ones the launcher sets
  std::vector<ConfigFile> config_files;
  std::vector<int> cpus;  ///< affinity; empty: not pinned
  std::optional<Priority> priority;
  std::vector<EnvVar> env;
  RestartSpec restart;
  Readiness ready = Readiness::kHeartbeat;
  double ready_timeout_s = 30.0;
  /// A ready service whose heartbeat (2 Hz, from its own thread) stops for this long is
  /// frozen (stopped, deadlocked as a whole, starved): the launcher kills it and its
  /// restart policy applies. 0: never; else at least 1 s (two heartbeats).
  double silence_timeout_s = 5.0;
  std::vector<std::string> after;  ///< names that must be ready before this one starts
  std::string where;        ///< "file:line:col" of the entry, for messages
  std::string after_where;  ///< "file:line:col" of its `after:` (or of the entry)

  // Set by expand_fleet (fleet_expansion.hpp) on a vehicle's copy of a service; empty in
  // a single-vehicle manifest, where the manifest's top level applies.
  std::optional<std::uint32_t> vehicle_id;
  std::string scenario_path;           ///< this vehicle's scenario file (absolute)
  std::optional<std::uint64_t> seed;   ///< this vehicle's seed
  std::string identity;                ///< DDS Security identity (empty: `name`)

  /// The timeouts in their ranges; throws std::invalid_argument naming the field.
  void validate() const;
};
/// The numbers of an entry of `services:`.
inline constexpr params::Field<ServiceSpec> kServiceFields[] = {
    {"ready_timeout_s", "s", &ServiceSpec::ready_timeout_s, params::closed(0.1, 3600.0),
     "how long the service may take to become ready"},
    {"silence_timeout_s", "s", &ServiceSpec::silence_timeout_s, params::closed(0.0, 3600.0),
     "a ready service silent this long is killed (0: never; else at least 1 s)"},
};

struct Manifest {
  std::string source_file;
  std::string description;
  std::uint32_t domain_id = 0;
  std::string cyclonedds_config;  ///< absolute path of a Cyclone XML file; empty: built-in loopback
  /// DDS Security directory (`trustfly security init`), absolute; empty: unsecured. Each
  /// service starts with the identity named like the service, the launcher with
  /// `launcher` (docs/security.md).
  std::string security_dir;
  RunMode mode = RunMode::kLockstep;
  std::string scenario_path;      ///< absolute
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::optional<double> peer_timeout_s;
  std::vector<ServiceSpec> services;  ///< in manifest order
  /// Topics whose writers are foreign participants (another host, an offboard program):
  /// the launcher waits until a writer of each is discovered before starting the set.
  std::vector<std::string> foreign_roles;
  double foreign_timeout_s = 30.0;
  /// After SIGTERM to a service's process group, SIGKILL follows after this long.
  double stop_timeout_s = 5.0;
  /// `vehicles:` (tf/deploy/fleet.hpp): the services are one vehicle's set, started once
  /// per vehicle by expand_fleet. Empty: one vehicle, the scenario's vehicle_id.
  std::optional<Fleet> fleet;

  /// The service with this name, or nullptr.
  const ServiceSpec* find(const std::string& name) const;
  /// Index of the plant service (the one that owns simulation time), if any; in an
  /// expanded fleet, the first vehicle's.
  std::optional<std::size_t> plant_index() const;
  /// Indexes of every plant service (one per vehicle in an expanded fleet).
  std::vector<std::size_t> plant_indexes() const;
};

/// The numbers of a manifest's top level; also `seed` (kSeedRange), `duration_s`
/// (kManifestDurationRange) and `peer_timeout_s` (kManifestPeerTimeoutRange), which
/// replace the scenario's when present.
inline constexpr params::Field<Manifest> kManifestFields[] = {
    {"domain", "", &Manifest::domain_id, params::closed(0.0, 232.0), "DDS domain id", true},
    {"foreign_timeout_s", "s", &Manifest::foreign_timeout_s, params::closed(0.1, 3600.0),
     "how long to wait for a writer of each foreign role"},
    {"stop_timeout_s", "s", &Manifest::stop_timeout_s, params::closed(0.1, 600.0),
     "SIGKILL follows SIGTERM after this long"},
};
/// Seeds are integers that a double holds exactly (YAML numbers are read as doubles).
inline constexpr params::Range kSeedRange = params::closed(0.0, 9007199254740992.0);
inline constexpr params::Range kManifestDurationRange = params::closed(1e-6, 1e6);
inline constexpr params::Range kManifestPeerTimeoutRange = params::closed(0.1, 3600.0);
/// A fleet manifest's top level; also `vehicles` (a count in kFleetSizeRange, or a list)
/// and `vehicle_spacing_ned_m` (3 numbers within +-1e4 m).
inline constexpr params::Field<Fleet> kFleetFields[] = {
    {"near_miss_radius_m", "m", &Fleet::near_miss_radius_m, params::closed(0.0, 1e4),
     "two vehicles closer than this at some step are a near-miss"},
};
inline constexpr params::Range kFleetSizeRange = params::closed(1.0, 64.0);

/// The arguments the launcher passes to a service after its executable path: the common
/// service options from the manifest's top level (--scenario, --domain, --mode, --seed,
/// --duration, --peer-timeout, --dds-config, and --security DIR --identity NAME in a
/// secured set), its config files, then its own `args`.
/// A plant in a set with a logger that records every topic also gets
/// `--wait-for-recorders logger` (unless its args name recorders themselves), so the
/// recording holds the run from state 0.
std::vector<std::string> service_arguments(const Manifest& manifest, const ServiceSpec& service);

/// Options the launcher sets from the manifest's top level; a service's `args` may not.
const std::vector<std::string>& launcher_owned_options();

}  // namespace tf::deploy
