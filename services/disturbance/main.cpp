// trustfly-disturbance: computes the disturbance wrench (wind, gusts, turbulence,
// lumped forces/torques, ground-effect ratio) from each true state and publishes it with
// the same step number. Switches ground-effect model when told on the selection topic.
// A received state with a non-finite field, or a selection of an unknown model, is
// refused (counted in the heartbeat's detail and the log), never used.
#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/node.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

int run(const service::CommonOptions& common, bool answer_in_listener) {
  service::Node node(common, "disturbance", answer_in_listener);
  const sim::ScenarioSpec& spec = node.spec();
  dds::Reader<trustfly_VehicleState> truth_reader(node.participant(), dds::topic_spec("state_true"), node.stream_qos());
  dds::Writer<trustfly_DisturbanceWrench> wrench_writer(node.participant(), dds::topic_spec("disturbance_wrench"),
                                                        node.step_writer_qos(node.stream_qos()));
  dds::Reader<trustfly_GroundEffectSelection> selection_reader(node.participant(),
                                                               dds::topic_spec("ground_effect_selection"));
  sim::DisturbanceRole disturbance(spec, node.seed());
  spdlog::info("scenario '{}', seed {}, {} source(s), DDS domain {}", spec.name, node.seed(), spec.disturbances.size(),
               common.domain_id);
  node.ready("waiting for the plant");

  const std::uint64_t last_step = spec.step_count();
  std::vector<trustfly_WrenchComponent> storage;  // the wrench sample's components
  std::uint64_t next_step = 0;
  auto last_sample = Clock::now();
  std::uint64_t states_refused = 0, selections_refused = 0;
  auto refused = [&](std::uint64_t& count, const char* what, std::uint64_t step) {
    ++count;
    if ((count & (count - 1)) != 0) return;  // logged at powers of two: visible, never a flood
    spdlog::warn("step {}: {} refused ({} so far)", step, what, count);
    node.running(fmt::format("{}; refused: {} states, {} selections", common.mode, states_refused, selections_refused));
  };
  auto take_selection = [&] {
    if (auto selection = selection_reader.take_latest()) {
      if (selection->model != trustfly_GROUND_EFFECT_NONE &&
          selection->model != trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT &&
          selection->model != trustfly_GROUND_EFFECT_CONYERS) {
        refused(selections_refused, "ground-effect selection of an unknown model", selection->step);
        return;
      }
      disturbance.select_ground_effect(static_cast<disturbance::GroundEffectModel>(static_cast<int>(selection->model)));
      spdlog::info("ground-effect model set to {} from the selection topic", static_cast<int>(selection->model));
    }
  };
  auto answer = [&](const trustfly_VehicleState& m) {
    if (!bridge::all_finite(m)) {
      // Not the plant's (it publishes finite states only): the genuine state of this step
      // is answered as usual.
      refused(states_refused, "true state with a non-finite field", m.step);
      return;
    }
    if (m.step != next_step) spdlog::warn("state step {} arrived while expecting {}; answering it", m.step, next_step);
    const auto& wrench = disturbance.compute(m.sim_time_s, bridge::rigid_body_state(m));
    const bridge::Stamp stamp{m.vehicle_id, m.step, m.sim_time_s, core::wall_time_ns()};
    node.write(wrench_writer, bridge::to_message(stamp, wrench, storage));
    node.progress(m.step, m.sim_time_s);
    if (next_step == 0) node.running();  // at the first state, as the plant and the controller say
    next_step = m.step + 1;
  };

  service::Node::Steps role;
  role.step = [&](bool) {
    take_selection();
    // One state at a time: a queued write holds `storage` until it is sent.
    while (next_step <= last_step && !node.writes_pending() &&
           truth_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) { answer(m); }, 1) > 0)
      last_sample = Clock::now();
  };
  role.done = [&] { return next_step > last_step; };
  role.watch = [&](bool input) {
    if (!input && Clock::now() - last_sample > node.silence_timeout())
      throw std::runtime_error("no sample on topic 'trustfly/state/true' (the plant) for " +
                               std::to_string(spec.peer_timeout_s + 5.0) + " s");
    return true;
  };
  node.wake_on(truth_reader);
  node.run_steps(std::move(role));
  node.finish("scenario ended", wrench_writer);
  spdlog::info("answered {} states; refused {} states and {} ground-effect selections; scenario ended", next_step,
               states_refused, selections_refused);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-disturbance: wind, turbulence, lumped wrench and ground-effect service",
               "trustfly-disturbance"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "disturbance");
  bool answer_in_listener = true;
  app.add_option("--answer-in-listener", answer_in_listener,
                 "lockstep: compute and publish each wrench on Cyclone's receive thread (one wake-up less per "
                 "step); false: on the main thread")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("disturbance", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("disturbance", [&] { return run(common, answer_in_listener); });
}
