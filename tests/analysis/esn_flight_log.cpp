#include "esn_flight_log.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/step_messages.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/mcap/writer.hpp"
#include "tf/runlog/channels.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/roles.hpp"

namespace tf::testing {
namespace {

// The logger's channels and schemas (tf::runlog::TopicChannels), CDR at the sample's
// simulation time.
class LogWriter {
 public:
  explicit LogWriter(const std::filesystem::path& file) : writer_(file), channels_(writer_) {}

  std::uint16_t channel(std::string_view topic_id) { return channels_.channel(dds::topic_spec(topic_id)); }
  template <class Message>
  void write(std::uint16_t channel, double time_s, const Message& m) {
    const auto cdr = dds::encode(m);
    const auto ns = static_cast<std::uint64_t>(std::llround(time_s * 1e9));
    writer_.write_message(channel, ns, ns, cdr);
  }
  void close() { writer_.close(); }

 private:
  mcap::Writer writer_;
  runlog::TopicChannels channels_;
};

}  // namespace

EsnFlightLog write_esn_flight_log(const sim::ScenarioSpec& spec, std::uint64_t run_seed,
                                  const std::filesystem::path& mcap_file, const std::string& controller) {
  sim::PlantRole plant(spec, run_seed);
  sim::DisturbanceRole disturbance(spec, run_seed);
  sim::ControllerRole control(spec, controller, run_seed);
  if (!control.learning()) throw std::invalid_argument("write_esn_flight_log: '" + controller + "' does not learn");

  LogWriter log(mcap_file);
  const std::uint16_t measured_ch = log.channel("state_measured");
  const std::uint16_t true_ch = log.channel("state_true");
  const std::uint16_t wrench_ch = log.channel("disturbance_wrench");
  const std::uint16_t command_ch = log.channel("actuator_command");
  const std::uint16_t weights_ch = log.channel("esn_weights");

  EsnFlightLog out;
  const std::uint64_t steps = spec.step_count();
  out.inputs.resize(esn::kQuadrotorInputCount, static_cast<Eigen::Index>(steps + 1));
  std::uint64_t published_version = 0;
  std::vector<trustfly_WrenchComponent> component_storage;
  std::vector<double> weight_storage;  // what the snapshot message points into
  std::vector<std::vector<double>> readouts;
  for (std::uint64_t k = 0; k <= steps; ++k) {
    const double t = plant.time_s();
    const bridge::Stamp stamp{spec.vehicle_id, k, t, 0};
    log.write(true_ch, t, bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
    log.write(measured_ch, t, bridge::to_message(stamp, plant.measured(), plant.measured_extras()));
    const bridge::DisturbanceWrench& wrench = disturbance.compute(t, plant.truth());
    log.write(wrench_ch, t, bridge::to_message(stamp, wrench, component_storage));
    const bridge::ActuatorCommand& command = control.compute(t, plant.measured());

    const sim::LearningController& learning = *control.learning();
    out.features.push_back(learning.compensator().reservoir().features());
    esn::encode_input(sim::esn_state_sample(k, plant.measured()), out.inputs.col(static_cast<Eigen::Index>(k)));

    const esn::Learner& learner = learning.learner();
    if (learner.version() != published_version && learner.has_readout()) {
      published_version = learner.version();
      log.write(weights_ch, t, bridge::esn_snapshot_message(stamp, learner, weight_storage));
      readouts.push_back(weight_storage);
      ++out.snapshots;
    }
    ++out.steps;
    if (k == steps) break;
    log.write(command_ch, t, bridge::to_message(stamp, command));
    plant.advance(command.rotor_speed_cmd_radps, wrench.total);
  }
  log.close();
  if (!readouts.empty()) {
    out.readout_rows.resize(static_cast<Eigen::Index>(readouts.size()), static_cast<Eigen::Index>(readouts[0].size()));
    for (std::size_t i = 0; i < readouts.size(); ++i) {
      out.readout_rows.row(static_cast<Eigen::Index>(i)) =
          Eigen::Map<const Eigen::RowVectorXd>(readouts[i].data(), static_cast<Eigen::Index>(readouts[i].size()));
    }
  }
  out.reservoir_fingerprint = control.learning()->learner().fingerprint();
  return out;
}

}  // namespace tf::testing
