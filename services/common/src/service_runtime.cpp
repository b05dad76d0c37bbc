#include "tf/service/service_runtime.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::service {
namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

void add_common_options(CLI::App& app, CommonOptions& o, const std::string& identity) {
  app.add_option("--scenario", o.scenario_path, "scenario file (configs/scenarios/*.yaml)")->required();
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(dds_domain_id())->capture_default_str();
  app.add_option("--seed", o.seed, "run seed (default: the scenario's)")->check(unsigned_integer());
  app.add_option("--duration", o.duration_s, "override the scenario's duration, s");
  app.add_option("--mode", o.mode, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--peer-timeout", o.peer_timeout_s, "override the scenario's lockstep.peer_timeout_s, s");
  app.add_option("--log-level", o.log_level, "log level: " + core::log_level_names())->capture_default_str();
  app.add_option("--dds-config", o.dds_config,
                 "Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or built-in loopback");
  add_security_options(app, o.security, identity);
}

sim::ScenarioSpec load_scenario_for(const CommonOptions& o) {
  sim::ScenarioSpec spec = scenario::load_scenario(o.scenario_path);
  if (o.duration_s) {
    if (!(*o.duration_s > 0)) throw std::invalid_argument("--duration: expected a positive number of seconds");
    spec.duration_s = *o.duration_s;
  }
  if (o.peer_timeout_s) {
    if (!(*o.peer_timeout_s > 0)) throw std::invalid_argument("--peer-timeout: expected a positive number of seconds");
    spec.peer_timeout_s = *o.peer_timeout_s;
  }
  return spec;
}

std::uint64_t run_seed(const CommonOptions& o, const sim::ScenarioSpec& spec) { return o.seed.value_or(spec.seed); }

bool stop_requested() { return g_stop.load(); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

dds::ParticipantOptions participant_options(const CommonOptions& options) {
  dds::ParticipantOptions p{options.domain_id, options.dds_config};
  p.unicast_data = options.mode != "realtime";
  p.security = security_files(options.security, options.domain_id);
  return p;
}

dds::QosOverrides lockstep_qos() {
  dds::QosOverrides o;
  o.deadline = std::chrono::nanoseconds(0);
  o.history_depth = 0;
  // A reader that joins after the first states (its match seen by the writer a moment
  // after the reader saw the writer, or a learner started late) still gets them all:
  // a lockstep run cannot get further than a step or two ahead of any reader it waits
  // for, so 64 samples cover every start-up order.
  o.late_joiner_depth = kLockstepLateJoinerDepth;
  o.max_blocking = std::chrono::seconds(10);
  return o;
}

dds::QosOverrides realtime_qos(double control_period_s, double deadline_periods) {
  dds::QosOverrides o;
  o.deadline = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(deadline_periods * control_period_s));
  o.max_blocking = std::chrono::milliseconds(1);  // never stall a real-time loop on a slow reader
  return o;
}

dds::QosOverrides stream_qos(const CommonOptions& options, const sim::ScenarioSpec& spec) {
  return options.mode == "realtime" ? realtime_qos(spec.control_period_s) : lockstep_qos();
}

Heartbeat::Heartbeat(const dds::Participant& participant, std::string service_name, std::uint32_t vehicle_id)
    : writer_(participant, dds::topic_spec("heartbeat")), name_(std::move(service_name)), vehicle_id_(vehicle_id) {
  {
    std::lock_guard lock(mutex_);
    publish_locked();
  }
  thread_ = std::thread([this] {
    while (running_.load()) {
      for (int i = 0; i < 10 && running_.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard lock(mutex_);
      publish_locked();
    }
  });
}

Heartbeat::~Heartbeat() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::set_state(trustfly_ServiceState state, const std::string& detail) {
  std::lock_guard lock(mutex_);
  state_ = state;
  detail_ = detail.substr(0, 127);
  publish_locked();
}

void Heartbeat::set_progress(std::uint64_t step, double sim_time_s) {
  std::lock_guard lock(mutex_);
  step_ = step;
  sim_time_s_ = sim_time_s;
}

void Heartbeat::publish_locked() {
  trustfly_ServiceHeartbeat beat{};
  bridge::write_stamp({vehicle_id_, step_, sim_time_s_, core::wall_time_ns()}, beat);
  bridge::copy_bounded(name_, beat.service_name, "ServiceHeartbeat.service_name");
  beat.pid = static_cast<std::int32_t>(::getpid());
  beat.state = state_;
  beat.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  bridge::copy_bounded(detail_, beat.detail, "ServiceHeartbeat.detail");
  try {
    writer_.write(beat);
  } catch (const std::exception& e) {
    spdlog::warn("heartbeat not published: {}", e.what());
  }
}

int run_service(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::error("{} failed: {}", name, e.what());
    return 1;
  }
}

}  // namespace tf::service
