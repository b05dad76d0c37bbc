#include "tf/deploy/manifest.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tf/deploy/executables.hpp"

namespace tf::deploy {

const char* to_string(RunMode mode) { return mode == RunMode::kLockstep ? "lockstep" : "realtime"; }
const char* to_string(RestartPolicy policy) { return policy == RestartPolicy::kNever ? "never" : "on-failure"; }
const char* to_string(Readiness readiness) { return readiness == Readiness::kHeartbeat ? "heartbeat" : "started"; }

void RestartSpec::validate() const { params::check_fields<RestartSpec>(*this, kRestartFields, "restart."); }

void ServiceSpec::validate() const {
  params::check_fields<ServiceSpec>(*this, kServiceFields);
  if (silence_timeout_s > 0.0 && silence_timeout_s < 1.0)
    params::fail_range("silence_timeout_s", "0 (never) or at least 1 s (the heartbeat comes every 0.5 s)",
                       silence_timeout_s);
}

void Priority::validate() const {
  const bool fifo = kind == Kind::kFifo;
  const params::Range& range = fifo ? kFifoPriorityRange : kNiceRange;
  if (!range.contains(value))
    params::fail_range(fifo ? "priority.fifo" : "priority.nice", range.expected_number("an integer"), value);
}

const ServiceSpec* Manifest::find(const std::string& name) const {
  for (const auto& s : services)
    if (s.name == name) return &s;
  return nullptr;
}

std::optional<std::size_t> Manifest::plant_index() const {
  for (std::size_t i = 0; i < services.size(); ++i)
    if (services[i].executable == kPlantExecutable) return i;
  return std::nullopt;
}

std::vector<std::size_t> Manifest::plant_indexes() const {
  std::vector<std::size_t> plants;
  for (std::size_t i = 0; i < services.size(); ++i)
    if (services[i].executable == kPlantExecutable) plants.push_back(i);
  return plants;
}

namespace {
// Shortest text that reads back as the same double (the services parse it with CLI11),
// so a duration override means exactly the same step count in every process.
std::string exact_number(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream out;
    out.precision(digits);
    out << v;
    if (std::stod(out.str()) == v) return out.str();
  }
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

bool has_arg(const std::vector<std::string>& args, const std::string& option) {
  return std::any_of(args.begin(), args.end(),
                     [&](const std::string& a) { return a == option || a.rfind(option + "=", 0) == 0; });
}

// A logger told to --include or --exclude topics may not read the states; the plant
// would wait for it in vain, so only a logger of everything is waited for by default.
bool records_every_topic(const Manifest& m) {
  return std::any_of(m.services.begin(), m.services.end(), [](const ServiceSpec& s) {
    return s.executable == kLoggerExecutable && !has_arg(s.args, "--include") && !has_arg(s.args, "--exclude");
  });
}

}  // namespace

std::vector<std::string> service_arguments(const Manifest& m, const ServiceSpec& s) {
  std::vector<std::string> a{"--scenario", s.scenario_path.empty() ? m.scenario_path : s.scenario_path,
                             "--domain", std::to_string(m.domain_id), "--mode", to_string(m.mode)};
  if (const auto seed = s.seed ? s.seed : m.seed) a.insert(a.end(), {"--seed", std::to_string(*seed)});
  if (m.duration_s) a.insert(a.end(), {"--duration", exact_number(*m.duration_s)});
  if (m.peer_timeout_s) a.insert(a.end(), {"--peer-timeout", exact_number(*m.peer_timeout_s)});
  if (!m.cyclonedds_config.empty()) a.insert(a.end(), {"--dds-config", "file://" + m.cyclonedds_config});
  if (!m.security_dir.empty()) a.insert(a.end(), {"--security", m.security_dir, "--identity", s.identity.empty() ? s.name : s.identity});
  for (const auto& c : s.config_files) a.insert(a.end(), {"--" + c.option, c.path});
  a.insert(a.end(), s.args.begin(), s.args.end());
  if (s.executable == kPlantExecutable && records_every_topic(m) && !has_arg(s.args, "--wait-for-recorders"))
    a.insert(a.end(), {"--wait-for-recorders", "logger"});  // the logger's heartbeat name
  return a;
}

const std::vector<std::string>& launcher_owned_options() {
  static const std::vector<std::string> options{"--scenario", "--domain",       "--mode",      "--seed",
                                                "--duration", "--peer-timeout", "--dds-config",
                                                "--security", "--identity"};
  return options;
}

}  // namespace tf::deploy
