#include "tf/deploy/manifest_loader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tf/config/fields.hpp"
#include "tf/deploy/executables.hpp"
#include "tf/deploy/fleet_expansion.hpp"
#include "tf/deploy/start_order.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::deploy {
namespace {

namespace fs = std::filesystem;
using config::Node;

bool name_ok(const std::string& s, bool allow_upper_dot) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           (allow_upper_dot && ((c >= 'A' && c <= 'Z') || c == '.'));
  });
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// An existing file, relative to the manifest's directory unless absolute.
std::string existing_file(const Node& node, const std::string& base_dir, const std::string& what) {
  const std::string text = node.as<std::string>();
  const fs::path resolved = fs::absolute(fs::path(base_dir) / text).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    node.fail(what + " '" + text + "' does not exist (looked for " + resolved.string() + ")");
  return resolved.string();
}

// An integer in `range` (returned as a double: callers cast it).
double whole_number(const Node& node, const params::Range& range) { return config::number_in(node, range, true); }

std::vector<Node> one_or_many(const Node& node) {
  if (node.is_sequence()) return node.elements();
  return {node};
}

std::vector<int> parse_cpus(const Node& node, unsigned cpu_count) {
  std::vector<int> cpus;
  for (const auto& item : one_or_many(node)) {
    const double v = item.as<double>();
    if (std::floor(v) != v || v < 0) item.fail("expected a CPU id (a non-negative integer), got '" + item.yaml().Scalar() + "'");
    if (v >= cpu_count) {
      item.fail("CPU " + item.yaml().Scalar() + " does not exist: this machine has " + std::to_string(cpu_count) +
                " CPU(s), ids 0.." + std::to_string(cpu_count - 1));
    }
    const int id = static_cast<int>(v);
    if (std::find(cpus.begin(), cpus.end(), id) != cpus.end()) item.fail("CPU " + std::to_string(id) + " listed twice");
    cpus.push_back(id);
  }
  if (cpus.empty()) node.fail("expected at least one CPU id");
  return cpus;
}

Priority parse_priority(const Node& node) {
  node.expect_keys({"fifo", "nice"});
  if (node.has("fifo") == node.has("nice")) node.fail("expected exactly one of 'fifo' (SCHED_FIFO priority) or 'nice'");
  Priority p;
  p.kind = node.has("fifo") ? Priority::Kind::kFifo : Priority::Kind::kNice;
  const Node value = node.child(p.kind == Priority::Kind::kFifo ? "fifo" : "nice");
  p.value = static_cast<int>(whole_number(value, p.kind == Priority::Kind::kFifo ? kFifoPriorityRange : kNiceRange));
  p.validate();
  return p;
}

RestartSpec parse_restart(const Node& node) {
  RestartSpec r;
  auto policy = [&](const std::string& text, const Node& at) {
    if (text == "never") return RestartPolicy::kNever;
    if (text == "on-failure") return RestartPolicy::kOnFailure;
    at.fail("expected 'never' or 'on-failure', got '" + text + "'");
  };
  if (!node.is_map()) {  // shorthand: `restart: on-failure`
    r.policy = policy(node.as<std::string>(), node);
  } else {
    node.expect_keys(config::field_keys<RestartSpec>(kRestartFields, {"policy"}));
    r.policy = policy(node.get<std::string>("policy"), node.child("policy"));
    config::read_fields<RestartSpec>(node, kRestartFields, r);
  }
  config::validate_at(node, r);
  return r;
}

ServiceSpec parse_service(const Node& node, std::string name, const std::string& base_dir, const LoadOptions& options) {
  node.expect_keys(service_keys());
  ServiceSpec s;
  s.where = node.where();
  s.after_where = s.where;

  const Node exe = node.child("executable");
  s.executable = exe.as<std::string>();
  if (!is_known_executable(s.executable))
    exe.fail("unknown executable '" + s.executable + "'; expected one of: " + join(known_executables()));

  if (node.has("name")) {
    if (!name.empty()) node.child("name").fail("a service in the 'services:' mapping takes its name from its key");
    name = node.get<std::string>("name");
  }
  if (name.empty()) name = s.executable.substr(std::string("trustfly-").size());
  if (!name_ok(name, false)) node.fail("service name '" + name + "': expected lower-case letters, digits, '-' or '_'");
  s.name = name;

  if (const auto args = node.optional_child("args")) {
    // A single string is one argument: "--controller esn" would reach the service as one.
    if (!args->is_sequence() && args->as<std::string>().find_first_of(" \t") != std::string::npos)
      args->fail("expected a list of arguments, e.g. [--controller, esn]; one string is one argument, got '" +
                 args->as<std::string>() + "'");
    for (const auto& a : one_or_many(*args)) {
      const std::string text = a.as<std::string>();
      for (const auto& owned : launcher_owned_options()) {
        if (text == owned || text.rfind(owned + "=", 0) == 0)
          a.fail("'" + owned + "' is set by the launcher from the manifest's top level; set it there");
      }
      s.args.push_back(text);
    }
  }
  if (const auto cfg = node.optional_child("config")) {
    if (!cfg->is_map()) cfg->fail("expected a mapping of option name to file, e.g. {learner-config: learner.yaml}");
    for (const auto& entry : cfg->yaml()) {
      const std::string option = entry.first.as<std::string>();
      const Node file = cfg->child(option);
      if (!name_ok(option, false)) file.fail("option '" + option + "': expected lower-case letters, digits and '-'");
      const auto& owned = launcher_owned_options();
      if (std::find(owned.begin(), owned.end(), "--" + option) != owned.end())
        file.fail("'--" + option + "' is set by the launcher from the manifest's top level");
      s.config_files.push_back({option, existing_file(file, base_dir, "config file")});
    }
  }
  if (const auto cpu = node.optional_child("cpu")) s.cpus = parse_cpus(*cpu, options.cpu_count);
  if (const auto prio = node.optional_child("priority")) s.priority = parse_priority(*prio);
  if (const auto env = node.optional_child("env")) {
    if (!env->is_map()) env->fail("expected a mapping of variable name to value");
    for (const auto& entry : env->yaml()) {
      const std::string var = entry.first.as<std::string>();
      const Node value = env->child(var);
      const bool ok = !var.empty() && !(var[0] >= '0' && var[0] <= '9') &&
                      std::all_of(var.begin(), var.end(), [](char c) {
                        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                      });
      if (!ok) value.fail("'" + var + "' is not a valid environment variable name");
      s.env.push_back({var, value.as<std::string>()});
    }
  }
  if (const auto restart = node.optional_child("restart")) s.restart = parse_restart(*restart);
  const std::string ready = node.choice_or("ready", "heartbeat", {"heartbeat", "started"});
  s.ready = ready == "heartbeat" ? Readiness::kHeartbeat : Readiness::kStarted;
  config::read_fields<ServiceSpec>(node, kServiceFields, s);
  config::validate_at(node.has("silence_timeout_s") ? node.child("silence_timeout_s") : node, s);
  if (const auto after = node.optional_child("after")) {
    s.after_where = after->where();
    for (const auto& a : one_or_many(*after)) s.after.push_back(a.as<std::string>());
  }
  return s;
}

std::array<double, 3> three_numbers(const Node& parent, const std::string& key, double limit) {
  const auto v = parent.numbers(key, 3);
  for (double x : v)
    if (!(std::abs(x) <= limit)) parent.child(key).fail("expected 3 numbers within +-" + std::to_string(int(limit)));
  return {v[0], v[1], v[2]};
}

FleetVehicle parse_vehicle(const Node& e, const LoadOptions& options) {
  e.expect_keys({"id", "seed", "offset_ned_m", "controller", "cpu"});
  FleetVehicle v;
  v.where = e.where();
  v.vehicle_id = static_cast<std::uint32_t>(whole_number(e.child("id"), params::closed(0.0, 4294967295.0)));
  if (e.has("seed")) v.seed = static_cast<std::uint64_t>(whole_number(e.child("seed"), kSeedRange));
  if (e.has("offset_ned_m")) v.offset_ned_m = three_numbers(e, "offset_ned_m", 1e5);
  if (e.has("controller")) v.controller = e.choice("controller", sim::kControllerNames);
  if (const auto cpu = e.optional_child("cpu")) {
    if (!cpu->is_map()) cpu->fail("expected a mapping of service name -> CPU id(s), e.g. {plant: [0], controller: [1]}");
    for (const auto& entry : cpu->yaml()) {
      const std::string service = entry.first.as<std::string>();
      v.cpus[service] = parse_cpus(cpu->child(service), options.cpu_count);
    }
  }
  return v;
}

// `vehicles:` a count (ids 1..N, vehicle i moved (i - 1) x vehicle_spacing_ned_m) or a
// list of entries with their own overrides.
Fleet parse_fleet(const Node& root, const LoadOptions& options) {
  Fleet f;
  const Node vehicles = root.child("vehicles");
  if (vehicles.is_sequence()) {
    if (root.has("vehicle_spacing_ned_m"))
      root.child("vehicle_spacing_ned_m").fail("only with 'vehicles: N' (a list gives each vehicle's offset_ned_m)");
    for (const auto& e : vehicles.elements()) {
      FleetVehicle v = parse_vehicle(e, options);
      for (const auto& other : f.vehicles)
        if (other.vehicle_id == v.vehicle_id)
          e.child("id").fail("vehicle id " + std::to_string(v.vehicle_id) + " is already used at " + other.where);
      f.vehicles.push_back(std::move(v));
    }
    if (f.vehicles.empty()) vehicles.fail("expected at least one vehicle");
  } else {
    const auto count = static_cast<std::uint32_t>(whole_number(vehicles, kFleetSizeRange));
    const std::array<double, 3> spacing = root.has("vehicle_spacing_ned_m")
                                              ? three_numbers(root, "vehicle_spacing_ned_m", 1e4)
                                              : kDefaultVehicleSpacing_ned_m;
    for (std::uint32_t i = 0; i < count; ++i) {
      FleetVehicle v;
      v.vehicle_id = i + 1;
      v.where = vehicles.where();
      for (int a = 0; a < 3; ++a) v.offset_ned_m[a] = spacing[a] * i;
      f.vehicles.push_back(v);
    }
  }
  config::read_fields<Fleet>(root, kFleetFields, f);
  const std::string learners =
      root.choice_or("learners", kLearnerPlacementNames[0], {kLearnerPlacementNames[0], kLearnerPlacementNames[1]});
  f.learners = learners == kLearnerPlacementNames[1] ? LearnerPlacement::kShared : LearnerPlacement::kPerVehicle;
  return f;
}

Manifest parse(const Node& root, const std::string& base_dir, const LoadOptions& options) {
  root.expect_keys(manifest_keys());
  Manifest m;
  m.source_file = root.file();
  m.description = root.get_or<std::string>("description", "");
  if (const auto c = root.optional_child("cyclonedds_config"))
    m.cyclonedds_config = existing_file(*c, base_dir, "Cyclone DDS configuration");
  if (const auto sec = root.optional_child("security")) {
    // Only resolved here: `trustfly security init --manifest` reads the manifest before
    // the directory exists; `trustfly up` checks its files before starting anything.
    const std::string text = sec->as<std::string>();
    if (text.empty()) sec->fail("expected a directory made by `trustfly security init`");
    m.security_dir = fs::absolute(fs::path(base_dir) / text).lexically_normal().string();
  }
  m.mode = root.choice_or("mode", "lockstep", {"lockstep", "realtime"}) == "lockstep" ? RunMode::kLockstep
                                                                                         : RunMode::kRealtime;
  m.scenario_path = existing_file(root.child("scenario"), base_dir, "scenario file");
  config::read_fields<Manifest>(root, kManifestFields, m);
  if (root.has("seed")) m.seed = static_cast<std::uint64_t>(whole_number(root.child("seed"), kSeedRange));
  if (root.has("duration_s")) m.duration_s = config::number_in(root.child("duration_s"), kManifestDurationRange);
  if (root.has("peer_timeout_s"))
    m.peer_timeout_s = config::number_in(root.child("peer_timeout_s"), kManifestPeerTimeoutRange);

  if (const auto roles = root.optional_child("foreign_roles")) {
    for (const auto& r : one_or_many(*roles)) {
      const std::string topic = r.as<std::string>();
      const auto& known = options.known_topics;
      if (!known.empty() && std::find(known.begin(), known.end(), topic) == known.end())
        r.fail("unknown topic '" + topic + "'; expected one of: " + join(known));
      if (std::find(m.foreign_roles.begin(), m.foreign_roles.end(), topic) != m.foreign_roles.end())
        r.fail("topic '" + topic + "' listed twice");
      m.foreign_roles.push_back(topic);
    }
  }

  const Node services = root.child("services");
  if (services.is_sequence()) {
    for (const auto& entry : services.elements()) m.services.push_back(parse_service(entry, "", base_dir, options));
  } else if (services.is_map()) {
    for (const auto& entry : services.yaml()) {
      const std::string key = entry.first.as<std::string>();
      m.services.push_back(parse_service(services.child(key), key, base_dir, options));
    }
  } else {
    services.fail("expected a list or a mapping of services");
  }
  if (m.services.empty() && m.foreign_roles.empty()) services.fail("expected at least one service");
  for (std::size_t i = 0; i < m.services.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (m.services[j].name == m.services[i].name)
        throw config::ConfigError(m.services[i].where + ": service name '" + m.services[i].name +
                                  "' is already used at " + m.services[j].where);
      if (m.services[i].executable == kPlantExecutable && m.services[j].executable == kPlantExecutable)
        throw config::ConfigError(m.services[i].where + ": a second plant ('" + m.services[i].name +
                                  "'); one plant owns simulation time, the first is at " + m.services[j].where);
    }
  }
  start_order(m);  // unknown `after` names and cycles are errors now, not at start time
  if (root.has("vehicles")) {
    m.fleet = parse_fleet(root, options);
    for (const auto& v : m.fleet->vehicles) {
      for (const auto& [service, cpus] : v.cpus) {
        const ServiceSpec* s = m.find(service);
        if (s == nullptr)
          throw config::ConfigError(v.where + ": cpu: no service '" + service + "' in this manifest");
        if (is_fleet_wide(*s))
          throw config::ConfigError(v.where + ": cpu: '" + service +
                                    "' serves every vehicle (started once); place it in its own entry");
        if (is_shared_learner(m, *s))
          throw config::ConfigError(v.where + ": cpu: '" + service +
                                    "' is one process serving every vehicle (learners: shared); place it in its own "
                                    "entry");
      }
    }
    if (!m.security_dir.empty())
      root.child("vehicles").fail("a fleet with DDS Security is not supported yet (identities are per service name)");
  } else {
    for (const char* key : {"vehicle_spacing_ned_m", "near_miss_radius_m", "learners"})
      if (root.has(key)) root.child(key).fail("only with 'vehicles:' (a fleet manifest)");
  }
  return m;
}

}  // namespace

const std::vector<std::string>& manifest_keys() {
  static const std::vector<std::string> keys{"description",   "domain",         "cyclonedds_config", "security",   "mode",
                                             "scenario",      "seed",           "duration_s",        "peer_timeout_s",
                                             "services",      "foreign_roles",  "foreign_timeout_s", "stop_timeout_s",
                                             "vehicles",      "vehicle_spacing_ned_m", "near_miss_radius_m", "learners"};
  return keys;
}

const std::vector<std::string>& service_keys() {
  static const std::vector<std::string> keys{"name",    "executable", "args",  "config",          "cpu",
                                             "priority", "env",       "restart", "ready", "ready_timeout_s", "silence_timeout_s", "after"};
  return keys;
}

Manifest load_manifest(const std::string& path, const LoadOptions& options) {
  const Node root = Node::load_file(path);
  return parse(root, fs::path(path).parent_path().string(), options);
}

Manifest load_manifest_text(const std::string& text, const std::string& name, const std::string& base_dir,
                            const LoadOptions& options) {
  const Node root = Node::load_string(text, name);
  if (!root.is_map()) throw config::ConfigError(name + ": expected a YAML mapping at the top level");
  return parse(root, base_dir, options);
}

}  // namespace tf::deploy
