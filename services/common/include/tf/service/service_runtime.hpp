#pragma once
// What every service process shares: command-line options, logging, the DDS participant,
// SIGINT/SIGTERM handling and a 2 Hz heartbeat. Services stay thin shells around the
// tf::sim roles.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "tf/dds/endpoint.hpp"
#include "tf/service/security_options.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::service {

struct CommonOptions {
  std::string scenario_path;
  std::uint32_t domain_id = 0;
  std::optional<std::uint64_t> seed;          ///< overrides the scenario's seed
  std::optional<double> duration_s;           ///< overrides the scenario's duration
  std::optional<double> peer_timeout_s;       ///< overrides the scenario's lockstep.peer_timeout_s
  std::string log_level = "info";
  /// "lockstep": the plant waits for every peer each step; "realtime": the plant runs on
  /// the wall clock and deadlines guard the streams.
  std::string mode = "lockstep";
  std::string dds_config;                     ///< Cyclone XML/URI; empty: built-in loopback
  SecurityOptions security;                   ///< --security/--identity; empty: unsecured
};

/// Adds --scenario, --domain, --seed, --duration, --peer-timeout, --log-level,
/// --dds-config, --security and --identity (default: `identity`, the service's role).
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& identity);

/// The service's DDS participant options: lockstep runs use the built-in configuration
/// with data by unicast (docs/topics.md, lockstep throughput), real-time runs the default.
dds::ParticipantOptions participant_options(const CommonOptions& options);

/// The scenario with the command-line overrides applied.
sim::ScenarioSpec load_scenario_for(const CommonOptions& options);
std::uint64_t run_seed(const CommonOptions& options, const sim::ScenarioSpec& spec);

/// Set by SIGINT/SIGTERM.
bool stop_requested();
void install_stop_handlers();

/// Newest samples of each lockstep stream served to a reader that matches late.
inline constexpr std::int32_t kLockstepLateJoinerDepth = 64;
/// Lockstep QoS: no deadlines (the plant waits for its peers), keep every sample, and
/// transient-local with kLockstepLateJoinerDepth so no reader misses the first steps.
dds::QosOverrides lockstep_qos();
/// Real-time QoS for the per-step streams: a deadline of `deadline_periods` control
/// periods (offered by the writer, requested by the reader), keep-last as in the table.
dds::QosOverrides realtime_qos(double control_period_s, double deadline_periods = 5.0);
/// The QoS of a per-step stream in the given mode.
dds::QosOverrides stream_qos(const CommonOptions& options, const sim::ScenarioSpec& spec);

/// Publishes the service's heartbeat at 2 Hz from its own thread, and on each state change.
class Heartbeat {
 public:
  Heartbeat(const dds::Participant& participant, std::string service_name, std::uint32_t vehicle_id);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  void set_state(trustfly_ServiceState state, const std::string& detail = "");
  void set_progress(std::uint64_t step, double sim_time_s);

 private:
  void publish_locked();
  dds::Writer<trustfly_ServiceHeartbeat> writer_;
  std::string name_;
  std::uint32_t vehicle_id_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  trustfly_ServiceState state_ = trustfly_SERVICE_STATE_STARTING;
  std::string detail_;
  std::uint64_t step_ = 0;
  double sim_time_s_ = 0.0;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

/// Runs `body` and turns exceptions into a logged error and exit code 1, after marking
/// the heartbeat FAILED.
int run_service(const std::string& name, const std::function<int()>& body);

}  // namespace tf::service

