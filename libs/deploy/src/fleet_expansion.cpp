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

std::string vehicle_service_name(const std::string& template_name, std::uint32_t vehicle_id) {
  return template_name + "-v" + std::to_string(vehicle_id);
}

ExpandedFleet expand_fleet(const Manifest& m, const std::string& scenario_dir) {
  if (!m.fleet) throw std::invalid_argument("expand_fleet: the manifest has no 'vehicles:'");
  ExpandedFleet out;
  out.manifest = m;
  out.manifest.services.clear();
  auto per_vehicle_name = [&](const std::string& name, std::uint32_t id) {
    const ServiceSpec* s = m.find(name);
    return s != nullptr && !is_fleet_wide(*s) ? vehicle_service_name(name, id) : name;
  };
  for (const FleetVehicle& v : m.fleet->vehicles) {
    ScenarioFile file;
    file.vehicle_id = v.vehicle_id;
    file.path = (std::filesystem::path(scenario_dir) / ("vehicle-" + std::to_string(v.vehicle_id) + ".yaml")).string();
    file.text = vehicle_scenario_yaml(m.scenario_path, {v.vehicle_id, v.offset_ned_m});
    for (const ServiceSpec& t : m.services) {
      if (is_fleet_wide(t)) continue;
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
  const std::string plants = std::to_string(m.fleet->vehicles.size());
  for (const ServiceSpec& t : m.services) {
    if (!is_fleet_wide(t)) continue;
    ServiceSpec s = t;
    // A fleet-wide service's `after:` a per-vehicle one waits for every vehicle's copy.
    s.after.clear();
    for (const auto& a : t.after) {
      const ServiceSpec* dep = m.find(a);
      if (dep == nullptr || is_fleet_wide(*dep)) {
        s.after.push_back(a);
        continue;
      }
      for (const FleetVehicle& v : m.fleet->vehicles) s.after.push_back(vehicle_service_name(a, v.vehicle_id));
    }
    if (t.executable == kLoggerExecutable) set_option(s.args, "--stop-count", plants);
    out.manifest.services.push_back(std::move(s));
  }
  return out;
}

}  // namespace tf::deploy
