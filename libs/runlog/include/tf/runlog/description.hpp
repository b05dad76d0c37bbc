#pragma once
// The Metadata record "trustfly_run" of a run log: the scenario and vehicle files' text,
// the controller and the seed, so any recorded run can be rebuilt and flown again.
#include <cstdint>
#include <filesystem>
#include <string>

#include "tf/mcap/writer.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::runlog {

/// What the Metadata record "trustfly_run" holds (all values text).
struct RunDescription {
  std::string scenario_name;
  std::string scenario_file;  ///< as given on the command line
  std::string scenario_yaml;  ///< the file's text
  std::string vehicle_ref;    ///< the scenario's `vehicle:` value
  std::string vehicle_yaml;   ///< the vehicle file's text
  std::string controller;
  std::uint64_t seed = 0;
  double duration_s = 0.0;  ///< as flown (a --duration override applied)
  double control_period_s = 0.0;
  std::uint32_t vehicle_id = 0;
};

inline constexpr const char* kRunMetadataName = "trustfly_run";

mcap::Metadata to_metadata(const RunDescription& run);
/// Throws std::runtime_error naming `file` and the missing or malformed key.
RunDescription run_description(const mcap::Metadata& metadata, const std::string& file);

/// Reads the scenario and vehicle files of a scenario path into a description.
RunDescription describe_run(const std::string& scenario_file, const sim::ScenarioSpec& spec,
                            const std::string& controller, std::uint64_t seed);

/// Writes the description's scenario and vehicle under `scratch_dir` (and nowhere else,
/// whatever path the scenario names its vehicle by) and loads it, with the recorded
/// duration; errors name the log file.
sim::ScenarioSpec rebuild_scenario(const RunDescription& run, const std::filesystem::path& scratch_dir,
                                   const std::string& log_file);

/// round(t 1e9) ns, clamped at 0.
std::uint64_t sim_time_ns(double time_s);

}  // namespace tf::runlog
