#pragma once
// `trustfly sim --out`: an embedded run written as the MCAP log a distributed run's
// logger would record (same topics, schemas, channel metadata, raw CDR from
// tf::dds::encode), plus a Metadata record "trustfly_run" with the scenario text and the
// seed, so tools can rebuild the run's configuration.
//
// Times are derived from simulation time only, so the same scenario and seed give the
// same file, byte for byte: log time = publish time = source_wall_time_ns = round(t_k
// 1e9) ns for every sample of step k (t_0 = 0: the log starts at the epoch).
//
// Per step k, in this order: state/true, state/measured, disturbance/wrench,
// actuator/command, controller/status, reference/setpoint (the scenario trajectory the
// controller tracked); with a learning controller also, as trustfly-learner publishes
// them, learner/esn_weights whenever the learner retrained (5.3; trained through k-1)
// and learner/residual: the prediction y[k] (5.12) and the label (5.5) of step k-1.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tf/mcap/writer.hpp"
#include "tf/service/mcap_channels.hpp"
#include "tf/service/step_messages.hpp"
#include "tf/sim/step_observer.hpp"

namespace tf::service {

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

class RunLogWriter final : public sim::StepObserver {
 public:
  RunLogWriter(const std::filesystem::path& path, const RunDescription& run);
  void on_step(const sim::StepView& view) override;
  /// Finalises the file.
  void finish();
  std::uint64_t messages() const { return writer_.statistics().message_count; }

 private:
  template <class Message>
  void write(const dds::TopicSpec& topic, const Message& message, std::uint64_t time_ns);

  mcap::Writer writer_;
  TopicChannels channels_;
  std::uint32_t vehicle_id_;
  std::vector<trustfly_WrenchComponent> component_storage_;
  std::vector<double> weight_storage_;
  std::uint64_t last_snapshot_version_ = 0;
};

}  // namespace tf::service
