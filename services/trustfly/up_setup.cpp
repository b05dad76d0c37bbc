#include "up_setup.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <ctime>
#include <thread>

#include <spdlog/spdlog.h>

#include "tf/deploy/executables.hpp"
#include "tf/deploy/fleet_run.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/security_options.hpp"

namespace tf::cli {
namespace {

namespace fs = std::filesystem;

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

// runs/<UTC time>, or runs/<UTC time>-2, -3 ... when two launchers start in one second.
fs::path new_run_directory(const fs::path& parent) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  fs::create_directories(parent);
  for (int n = 1;; ++n) {
    const fs::path dir = parent / (n == 1 ? std::string(stamp) : std::string(stamp) + "-" + std::to_string(n));
    if (fs::create_directory(dir)) return dir;
  }
}

// A fresh private directory under the system's temporary directory.
fs::path scratch_directory() {
  std::string pattern = (fs::temp_directory_path() / "trustfly-dry-run-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch directory " + pattern);
  return pattern;
}

// The launcher loads the scenario too: a bad scenario fails here, before any process
// starts, and its trajectory is the reference of the metrics.
UpVehicle load_vehicle(const deploy::Manifest& m, const std::string& scenario_path, std::uint32_t vehicle_id,
                       std::optional<std::uint64_t> vehicle_seed) {
  UpVehicle v;
  v.vehicle_id = vehicle_id;
  v.spec = scenario::load_scenario(scenario_path);
  if (m.duration_s) v.spec.duration_s = *m.duration_s;
  if (m.peer_timeout_s) v.spec.peer_timeout_s = *m.peer_timeout_s;
  v.seed = vehicle_seed.value_or(m.seed.value_or(v.spec.seed));
  return v;
}

}  // namespace

std::string command_line(const launch::ChildSpec& c) {
  std::string line = c.executable.string();
  for (const auto& a : c.args) line += " " + a;
  return line;
}

std::string placement(const deploy::ServiceSpec& s) {
  std::string out;
  if (!s.cpus.empty()) {
    out += "cpu ";
    for (std::size_t i = 0; i < s.cpus.size(); ++i) out += (i ? "," : "") + std::to_string(s.cpus[i]);
  }
  if (s.priority) {
    out += std::string(out.empty() ? "" : ", ") +
           (s.priority->kind == deploy::Priority::Kind::kFifo ? "SCHED_FIFO " : "nice ") +
           std::to_string(s.priority->value);
  }
  return out.empty() ? "unpinned" : out;
}

dds::ParticipantOptions UpSetup::participant_options() const {
  dds::ParticipantOptions p{manifest.domain_id,
                            manifest.cyclonedds_config.empty() ? std::string() : "file://" + manifest.cyclonedds_config};
  p.security = launcher_security;
  // Not scoped to a vehicle: the launcher measures every vehicle of a fleet.
  return p;
}

UpSetup load_up(const UpOptions& options) {
  UpSetup u;
  deploy::LoadOptions lo;
  lo.cpu_count = std::max(1u, std::thread::hardware_concurrency());
  for (const auto& t : dds::topic_table()) lo.known_topics.emplace_back(t.name);
  deploy::Manifest& m = u.manifest;
  m = deploy::load_manifest(options.manifest, lo);
  if (options.domain) m.domain_id = *options.domain;
  if (options.duration_s) m.duration_s = *options.duration_s;
  if (options.seed) m.seed = *options.seed;
  if (!options.security_dir.empty()) m.security_dir = fs::absolute(options.security_dir).lexically_normal().string();
  // A secured set: every identity is checked before anything starts (the plugins' own
  // error at a service's start is far less clear).
  if (!m.security_dir.empty()) {
    for (const auto& s : m.services) service::security_files({m.security_dir, s.name}, m.domain_id);
    u.launcher_security = service::security_files({m.security_dir, "launcher"}, m.domain_id);
  }
  if (m.fleet) {
    // A fleet (tf/deploy/fleet_expansion.hpp): the vehicles' scenario files go into the run
    // directory (made now, also without a logger) and the manifest becomes the expanded set.
    // A dry run checks them in a scratch directory it removes: it starts and leaves nothing.
    const fs::path scenario_dir = options.dry_run ? scratch_directory()
                                  : options.run_dir.empty() ? new_run_directory("runs")
                                                            : fs::path(options.run_dir);
    if (!options.dry_run) u.run_dir = scenario_dir;
    fs::create_directories(scenario_dir);
    const auto remove_scratch = [&] {
      if (options.dry_run) fs::remove_all(scenario_dir);
    };
    try {
      const deploy::ExpandedFleet fleet = deploy::expand_fleet(m, fs::absolute(scenario_dir).string());
      deploy::write_scenario_files(fleet.scenarios);
      m = fleet.manifest;
      spdlog::info("fleet of {} vehicles: {} services, vehicle scenarios in {}{}", m.fleet->vehicles.size(),
                   m.services.size(), scenario_dir.string(), options.dry_run ? " (dry run: removed after the check)" : "");
      for (std::size_t i = 0; i < fleet.scenarios.size(); ++i) {
        const auto& v = m.fleet->vehicles[i];
        u.vehicles.push_back(load_vehicle(m, fleet.scenarios[i].path, v.vehicle_id, v.seed));
      }
    } catch (...) {
      remove_scratch();
      throw;
    }
    remove_scratch();
  } else {
    u.vehicles.push_back(load_vehicle(m, m.scenario_path, 0, std::nullopt));
    u.vehicles.back().vehicle_id = u.vehicles.back().spec.vehicle_id;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the trustfly executable (/proc/self/exe): " + ec.message());
  for (const auto& s : m.services) {
    launch::ChildSpec c;
    c.name = s.name;
    c.executable = deploy::find_executable(s.executable, self);
    c.args = deploy::service_arguments(m, s);
    c.cpus = s.cpus;
    c.priority = s.priority;
    c.env = s.env;
    u.children.push_back(std::move(c));
  }
  // Recording services (the logger) write into the run directory, handed to every
  // service as TRUSTFLY_RUN_DIR; made only when the set records and not for --dry-run.
  const bool records = std::any_of(m.services.begin(), m.services.end(),
                                   [](const deploy::ServiceSpec& s) { return s.executable == "trustfly-logger"; });
  if (records && !options.dry_run) {
    if (u.run_dir.empty()) u.run_dir = options.run_dir.empty() ? new_run_directory("runs") : fs::path(options.run_dir);
    fs::create_directories(u.run_dir);
    for (auto& c : u.children) c.env.push_back({"TRUSTFLY_RUN_DIR", u.run_dir.string()});
    spdlog::info("recording into {}", (u.run_dir / "run.mcap").string());
  }
  return u;
}

void print_plan(const UpSetup& u, const std::vector<std::size_t>& order) {
  const deploy::Manifest& m = u.manifest;
  const UpVehicle& v = u.vehicles.front();
  std::printf("%s: DDS domain %u, %s, scenario %s (%llu steps), seed %llu\n", m.source_file.c_str(), m.domain_id,
              deploy::to_string(m.mode), m.scenario_path.c_str(), static_cast<unsigned long long>(v.spec.step_count()),
              static_cast<unsigned long long>(v.seed));
  for (const auto& role : m.foreign_roles)
    std::printf("  wait for a foreign writer of %s (at most %s)\n", role.c_str(), seconds(m.foreign_timeout_s).c_str());
  for (std::size_t n = 0; n < order.size(); ++n) {
    const auto& s = m.services[order[n]];
    std::string after;
    for (const auto& a : s.after) after += (after.empty() ? "" : ", ") + a;
    std::printf("  %zu. %s [%s; ready: %s; restart: %s%s]%s\n     %s\n", n + 1, s.name.c_str(), placement(s).c_str(),
                deploy::to_string(s.ready), deploy::to_string(s.restart.policy),
                s.restart.policy == deploy::RestartPolicy::kOnFailure
                    ? (", at most " + std::to_string(s.restart.max_restarts)).c_str()
                    : "",
                after.empty() ? "" : (" after " + after).c_str(), command_line(u.children[order[n]]).c_str());
  }
}

}  // namespace tf::cli
