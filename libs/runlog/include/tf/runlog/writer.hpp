#pragma once
// The one writer of trustfly run logs from an embedded run (`trustfly sim --out`,
// `trustfly dataset`): the MCAP file a distributed run's logger records (same topics,
// schemas, channel metadata from channels.hpp, raw CDR from tf::dds::encode), plus the
// Metadata record "trustfly_run" (description.hpp) when the run has one.
//
// Times are derived from simulation time only, so the same scenario and seed give the
// same file, byte for byte: log time = publish time = source_wall_time_ns = round(t_k
// 1e9) ns for every sample of step k (t_0 = 0: the log starts at the epoch).
//
// As a step observer (on_step), per step k, in this order: state/true, state/measured,
// disturbance/wrench, actuator/command, controller/status, reference/setpoint (the
// scenario trajectory the controller tracked); with a learning controller also, as
// trustfly-learner publishes them, learner/esn_weights whenever the learner retrained
// (5.3; trained through k-1) and learner/residual: the prediction y[k] (5.12) and the
// label (5.5) of step k-1. From a finished run's rows (write_rows): state/true,
// state/measured, disturbance/wrench and actuator/command, the topics the rows keep.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/mcap/writer.hpp"
#include "tf/runlog/channels.hpp"
#include "tf/runlog/description.hpp"
#include "tf/sim/run_record.hpp"
#include "tf/sim/step_observer.hpp"
#include "trustfly.h"

namespace tf::runlog {

class RunLogWriter final : public sim::StepObserver {
 public:
  /// A log with the run's description; `library` names the writer in the MCAP header.
  RunLogWriter(const std::filesystem::path& path, const RunDescription& run, const std::string& library = "trustfly-sim");
  /// A log without a description (a run that is not one scenario file, e.g. a data set).
  RunLogWriter(const std::filesystem::path& path, std::uint32_t vehicle_id, const std::string& library);

  void on_step(const sim::StepView& view) override;
  /// The rows of a finished run. The plant's acceleration, which a row does not keep,
  /// is the forward difference of the true velocity over `control_period_s`.
  void write_rows(const std::vector<sim::StepRecord>& rows, double control_period_s);
  /// Finalises the file.
  void finish();
  std::uint64_t messages() const { return writer_.statistics().message_count; }

 private:
  RunLogWriter(const std::filesystem::path& path, std::uint32_t vehicle_id, const std::string& library,
               const RunDescription* run);
  template <class Message>
  void write(const char* topic_id, const Message& message, std::uint64_t time_ns);

  mcap::Writer writer_;
  TopicChannels channels_;
  std::uint32_t vehicle_id_;
  std::vector<trustfly_WrenchComponent> component_storage_;
  std::vector<double> weight_storage_;
  std::uint64_t last_snapshot_version_ = 0;
};

}  // namespace tf::runlog
