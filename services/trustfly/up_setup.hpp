#pragma once
// `trustfly up`, before anything starts: the manifest with the command line's overrides,
// a fleet expanded into its vehicles' sets, the scenario (a bad one fails here), the run
// directory, the DDS Security files checked, every service's command line; and the
// --dry-run plan.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tf/dds/participant.hpp"
#include "tf/deploy/manifest.hpp"
#include "tf/launch/processes.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::cli {

struct UpOptions {
  std::string manifest;
  bool json = false;
  std::string log_dir;
  std::string run_dir;  // where recording services write (TRUSTFLY_RUN_DIR); default runs/<UTC time>
  std::optional<std::uint32_t> domain;
  std::optional<double> duration_s;
  std::optional<std::uint64_t> seed;
  bool dry_run = false;
  std::string security_dir;  // overrides the manifest's `security:`
};

/// One vehicle the launcher measures: its scenario (the reference of its metrics) and seed
/// (a fleet's: its own, else the manifest's, else the scenario's, as `trustfly sim --fleet`).
struct UpVehicle {
  std::uint32_t vehicle_id = 0;
  sim::ScenarioSpec spec;
  std::uint64_t seed = 0;
};

struct UpSetup {
  deploy::Manifest manifest;          ///< a fleet's: expanded (every vehicle's services)
  std::vector<UpVehicle> vehicles;    ///< one, or a fleet's in the manifest's order
  std::vector<launch::ChildSpec> children;  ///< per manifest.services entry
  std::filesystem::path run_dir;      ///< empty: the set records nothing and is no fleet
  dds::SecurityFiles launcher_security;

  bool lockstep() const { return manifest.mode == deploy::RunMode::kLockstep; }
  dds::ParticipantOptions participant_options() const;
};

/// Throws with a message naming the file and key on a bad manifest or scenario.
UpSetup load_up(const UpOptions& options);

/// The --dry-run output: the start order with each service's command line.
void print_plan(const UpSetup& setup, const std::vector<std::size_t>& order);

/// "cpu 0,1, SCHED_FIFO 80", or "unpinned".
std::string placement(const deploy::ServiceSpec& s);
/// The executable and its arguments, space separated.
std::string command_line(const launch::ChildSpec& c);

}  // namespace tf::cli
