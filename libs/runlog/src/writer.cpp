#include "tf/runlog/writer.hpp"

#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/bridge/step_messages.hpp"
#include "tf/dds/cdr_codec.hpp"

namespace tf::runlog {
namespace {

mcap::WriterOptions writer_options(const std::string& library) {
  mcap::WriterOptions o;
  o.library = library;
  return o;
}

}  // namespace

RunLogWriter::RunLogWriter(const std::filesystem::path& path, std::uint32_t vehicle_id, const std::string& library,
                           const RunDescription* run)
    : writer_(path, writer_options(library)), channels_(writer_), vehicle_id_(vehicle_id) {
  if (run != nullptr) writer_.write_metadata(kRunMetadataName, to_metadata(*run));
  for (const char* id : {"state_true", "state_measured", "disturbance_wrench", "actuator_command"})
    channels_.channel(dds::topic_spec(id));
}

RunLogWriter::RunLogWriter(const std::filesystem::path& path, const RunDescription& run, const std::string& library)
    : RunLogWriter(path, run.vehicle_id, library, &run) {
  for (const char* id : {"controller_status", "reference_setpoint"}) channels_.channel(dds::topic_spec(id));
}

RunLogWriter::RunLogWriter(const std::filesystem::path& path, std::uint32_t vehicle_id, const std::string& library)
    : RunLogWriter(path, vehicle_id, library, nullptr) {}

template <class Message>
void RunLogWriter::write(const char* topic_id, const Message& message, std::uint64_t time_ns) {
  const std::vector<std::byte> cdr = dds::encode(message);
  writer_.write_message(channels_.channel(dds::topic_spec(topic_id)), time_ns, time_ns, cdr);
}

void RunLogWriter::on_step(const sim::StepView& v) {
  const std::uint64_t t_ns = sim_time_ns(v.time_s);
  const bridge::Stamp stamp{vehicle_id_, v.step, v.time_s, static_cast<std::int64_t>(t_ns)};
  write("state_true", bridge::to_message(stamp, v.plant.truth(), v.plant.truth_extras()), t_ns);
  write("state_measured", bridge::to_message(stamp, v.plant.measured(), v.plant.measured_extras()), t_ns);
  write("disturbance_wrench", bridge::to_message(stamp, v.wrench, component_storage_), t_ns);
  write("actuator_command", bridge::to_message(stamp, v.command), t_ns);
  write("controller_status", bridge::controller_status_message(stamp, v.control, v.command, false), t_ns);
  write("reference_setpoint", bridge::to_message(stamp, v.control.reference()), t_ns);

  const sim::LearningController* learning = v.control.learning();
  if (learning == nullptr) return;
  // The learner's two topics, in the learner service's order: the snapshot of a retrain
  // first, then the residual report that announces its version.
  const esn::Learner& learner = learning->learner();
  if (learner.version() != last_snapshot_version_) {
    write("esn_weights", bridge::esn_snapshot_message(stamp, learner, weight_storage_), t_ns);
    last_snapshot_version_ = learner.version();
  }
  const sim::LearningStatus& ls = learning->learning_status();
  bridge::ResidualReport residual;
  residual.prediction = ls.prediction;
  residual.label_valid = ls.label_valid && ls.label_step + 1 == v.step;
  if (residual.label_valid) residual.label = ls.label;
  residual.snapshot_version = learner.version();
  write("residual_estimate", bridge::to_message(stamp, residual), t_ns);
}

void RunLogWriter::write_rows(const std::vector<sim::StepRecord>& rows, double control_period_s) {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const sim::StepRecord& row = rows[k];
    const bool last = k + 1 == rows.size();
    const std::uint64_t t_ns = sim_time_ns(row.time_s);
    const bridge::Stamp stamp{vehicle_id_, row.step, row.time_s, static_cast<std::int64_t>(t_ns)};
    bridge::VehicleStateExtras extras;
    extras.rotor_speed_radps = row.rotor_speed_radps;
    extras.mass_kg = row.true_mass_kg;
    if (!last)
      extras.acceleration_ned_mps2 = (rows[k + 1].truth.velocity_ned_mps - row.truth.velocity_ned_mps) / control_period_s;
    write("state_true", bridge::to_message(stamp, row.truth, extras), t_ns);
    write("state_measured", bridge::to_message(stamp, row.measured, extras), t_ns);
    bridge::DisturbanceWrench wrench;
    wrench.total = row.disturbance;
    write("disturbance_wrench", bridge::to_message(stamp, wrench, component_storage_), t_ns);
    // The last row has no command: the run ended before one was applied.
    if (!last) write("actuator_command", bridge::to_message(stamp, row.command), t_ns);
  }
}

void RunLogWriter::finish() { writer_.close(); }

}  // namespace tf::runlog
