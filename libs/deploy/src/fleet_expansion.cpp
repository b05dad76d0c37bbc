#include "tf/deploy/fleet_expansion.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "tf/deploy/executables.hpp"
#include "tf/deploy/vehicle_scenario.hpp"

namespace tf::deploy {
namespace {

// Sets `--option value` in args: replaces the value if the option is there, else appends.
void set_option(std::vector<std::string>& args, const std::string& option, const std::string& value) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == option && i + 1 < args.size()) {
      args[i + 1] = value;
      return;
    }
    if (args[i].rfind(option + "=", 0) == 0) {
      args[i] = option + "=" + value;
      return;
    }
  }
  args.insert(args.end(), {option, value});
}

}  // namespace

bool is_fleet_wide(const ServiceSpec& service) {
  return service.executable == kLoggerExecutable || service.executable == kViewerExecutable;
}

bool is_shared_learner(const Manifest& m, const ServiceSpec& service) {
  return m.fleet && m.fleet->learners == LearnerPlacement::kShared && service.executable == kLearnerExecutable;
}

std::string vehicle_service_name(const std::string& template_name, std::uint32_t vehicle_id) {
  return template_name + "-v" + std::to_string(vehicle_id);
}

ExpandedFleet expand_fleet(const Manifest& m, const std::string& scenario_dir) {
  if (!m.fleet) throw std::invalid_argument("expand_fleet: the manifest has no 'vehicles:'");
  ExpandedFleet out;
  out.manifest = m;
  out.manifest.services.clear();
  // Started once (under the template's name): the fleet-wide services and shared learners.
  auto started_once = [&](const ServiceSpec& s) { return is_fleet_wide(s) || is_shared_learner(m, s); };
  auto per_vehicle_name = [&](const std::string& name, std::uint32_t id) {
    const ServiceSpec* s = m.find(name);
    return s != nullptr && !started_once(*s) ? vehicle_service_name(name, id) : name;
  };
  // A service started once waits for every vehicle's copy of a per-vehicle one it names.
  auto after_every_vehicle = [&](const ServiceSpec& t) {
    std::vector<std::string> after;
    for (const auto& a : t.after) {
      const ServiceSpec* dep = m.find(a);
      if (dep == nullptr || started_once(*dep)) {
        after.push_back(a);
        continue;
      }
      for (const FleetVehicle& v : m.fleet->vehicles) after.push_back(vehicle_service_name(a, v.vehicle_id));
    }
    return after;
  };
  for (const FleetVehicle& v : m.fleet->vehicles) {
    ScenarioFile file;
    file.vehicle_id = v.vehicle_id;
    file.path = (std::filesystem::path(scenario_dir) / ("vehicle-" + std::to_string(v.vehicle_id) + ".yaml")).string();
    file.text = vehicle_scenario_yaml(m.scenario_path, {v.vehicle_id, v.offset_ned_m});
    for (const ServiceSpec& t : m.services) {
      if (started_once(t)) continue;
      ServiceSpec s = t;
      s.name = vehicle_service_name(t.name, v.vehicle_id);
      s.identity = t.identity.empty() ? t.name : t.identity;
      s.vehicle_id = v.vehicle_id;
      s.scenario_path = file.path;
      s.seed = v.seed ? v.seed : m.seed;
      if (const auto it = v.cpus.find(t.name); it != v.cpus.end()) s.cpus = it->second;
      if (v.controller && t.executable == kControllerExecutable) set_option(s.args, "--controller", *v.controller);
      for (auto& a : s.after) a = per_vehicle_name(a, v.vehicle_id);
      out.manifest.services.push_back(std::move(s));
    }
    out.scenarios.push_back(std::move(file));
  }
  for (const ServiceSpec& t : m.services) {
    if (!is_shared_learner(m, t)) continue;
    ServiceSpec s = t;
    s.identity = t.identity.empty() ? t.name : t.identity;
    s.scenario_path = (std::filesystem::path(scenario_dir) / "vehicle-{id}.yaml").string();
    s.after = after_every_vehicle(t);
    std::string ids;
    for (const FleetVehicle& v : m.fleet->vehicles) {
      ids += (ids.empty() ? "" : ",") + std::to_string(v.vehicle_id);
      if (v.seed)
        s.args.insert(s.args.end(), {"--vehicle-seed", std::to_string(v.vehicle_id) + "=" + std::to_string(*v.seed)});
    }
    set_option(s.args, "--vehicles", ids);
    out.manifest.services.push_back(std::move(s));
  }
  const std::string plants = std::to_string(m.fleet->vehicles.size());
  for (const ServiceSpec& t : m.services) {
    if (!is_fleet_wide(t)) continue;
    ServiceSpec s = t;
    s.after = after_every_vehicle(t);
    if (t.executable == kLoggerExecutable) set_option(s.args, "--stop-count", plants);
    out.manifest.services.push_back(std::move(s));
  }
  return out;
}

}  // namespace tf::deploy
