#include "tf/runlog/description.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "tf/scenario/scenario_loader.hpp"

namespace tf::runlog {
namespace {

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

std::uint64_t sim_time_ns(double time_s) {
  if (!(time_s > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

mcap::Metadata to_metadata(const RunDescription& r) {
  return {{"scenario_name", r.scenario_name},
          {"scenario_file", r.scenario_file},
          {"scenario_yaml", r.scenario_yaml},
          {"vehicle_ref", r.vehicle_ref},
          {"vehicle_yaml", r.vehicle_yaml},
          {"controller", r.controller},
          {"seed", std::to_string(r.seed)},
          {"duration_s", exact(r.duration_s)},
          {"control_period_s", exact(r.control_period_s)},
          {"vehicle_id", std::to_string(r.vehicle_id)}};
}

RunDescription run_description(const mcap::Metadata& m, const std::string& file) {
  auto get = [&](const char* key) -> const std::string& {
    const auto it = m.find(key);
    if (it == m.end())
      throw std::runtime_error(file + ": metadata '" + kRunMetadataName + "' has no key '" + key + "'");
    return it->second;
  };
  auto number = [&](const char* key) {
    const std::string& text = get(key);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
      throw std::runtime_error(file + ": metadata '" + kRunMetadataName + "' key '" + key +
                               "': expected a number, got '" + text + "'");
    return v;
  };
  auto integer = [&](const char* key) {
    const std::string& text = get(key);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno != 0)
      throw std::runtime_error(file + ": metadata '" + kRunMetadataName + "' key '" + key +
                               "': expected an unsigned integer, got '" + text + "'");
    return static_cast<std::uint64_t>(v);
  };
  RunDescription r;
  r.scenario_name = get("scenario_name");
  r.scenario_file = get("scenario_file");
  r.scenario_yaml = get("scenario_yaml");
  r.vehicle_ref = get("vehicle_ref");
  r.vehicle_yaml = get("vehicle_yaml");
  r.controller = get("controller");
  r.seed = integer("seed");
  r.duration_s = number("duration_s");
  r.control_period_s = number("control_period_s");
  r.vehicle_id = static_cast<std::uint32_t>(integer("vehicle_id"));
  return r;
}

RunDescription describe_run(const std::string& scenario_file, const sim::ScenarioSpec& spec,
                            const std::string& controller, std::uint64_t seed) {
  RunDescription r;
  r.scenario_name = spec.name;
  r.scenario_file = scenario_file;
  r.scenario_yaml = read_text(scenario_file);
  r.vehicle_ref = spec.vehicle_name;
  r.vehicle_yaml = read_text(scenario::resolve_vehicle_path(scenario_file, spec.vehicle_name));
  r.controller = controller;
  r.seed = seed;
  r.duration_s = spec.duration_s;
  r.control_period_s = spec.control_period_s;
  r.vehicle_id = spec.vehicle_id;
  return r;
}

sim::ScenarioSpec rebuild_scenario(const RunDescription& run, const std::filesystem::path& scratch_dir,
                                   const std::string& log_file) {
  // configs/scenarios/ and configs/vehicles/ side by side, as in the repository, so a
  // vehicle named by name or by a relative path inside the tree resolves as it did and
  // the copy loads on its own. A vehicle the scenario named by an absolute path, or by a
  // relative one leading out of the tree, is written inside the tree and loaded from
  // there: nothing a log says is written outside scratch_dir.
  const auto root = std::filesystem::absolute(scratch_dir).lexically_normal();
  const auto scenario_path = root / "configs" / "scenarios" / "scenario.yaml";
  auto vehicle_path = std::filesystem::path(scenario::resolve_vehicle_path(scenario_path, run.vehicle_ref));
  const auto relative = vehicle_path.lexically_relative(root);
  std::optional<std::string> vehicle_file;
  if (relative.empty() || *relative.begin() == ".." || vehicle_path == scenario_path) {
    vehicle_path = root / "recorded-vehicle.yaml";
    vehicle_file = vehicle_path.string();
  }
  write_text(scenario_path, run.scenario_yaml);
  write_text(vehicle_path, run.vehicle_yaml);
  try {
    sim::ScenarioSpec spec = scenario::load_scenario(scenario_path.string(), vehicle_file);
    spec.duration_s = run.duration_s;
    spec.source_file = run.scenario_file;
    return spec;
  } catch (const std::exception& e) {
    throw std::runtime_error(log_file + ": the recorded scenario does not load: " + e.what());
  }
}

}  // namespace tf::runlog
