// trustfly-disturbance: computes the disturbance wrench (wind, gusts, turbulence,
// lumped forces/torques, ground-effect ratio) from each true state and publishes it with
// the same step number. Switches ground-effect model when told on the selection topic.
#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;

int run(const service::CommonOptions& common) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant({common.domain_id, common.dds_config});
  service::Heartbeat heartbeat(participant, "disturbance", spec.vehicle_id);
  const auto qos = service::stream_qos(common, spec);
  dds::Reader<trustfly_VehicleState> truth_reader(participant, dds::topic_spec("state_true"), qos);
  dds::Writer<trustfly_DisturbanceWrench> wrench_writer(participant, dds::topic_spec("disturbance_wrench"), qos);
  dds::Reader<trustfly_GroundEffectSelection> selection_reader(participant, dds::topic_spec("ground_effect_selection"));
  sim::DisturbanceRole disturbance(spec, seed);
  spdlog::info("scenario '{}', seed {}, {} source(s), DDS domain {}", spec.name, seed, spec.disturbances.size(),
               common.domain_id);
  heartbeat.set_state(trustfly_SERVICE_STATE_READY, "waiting for the plant");

  const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(spec.peer_timeout_s + 5.0));
  const std::uint64_t last_step = spec.step_count();
  std::vector<trustfly_WrenchComponent> storage;
  std::uint64_t next_step = 0;
  auto last_sample = std::chrono::steady_clock::now();
  while (next_step <= last_step) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    if (auto selection = selection_reader.take_latest()) {
      const auto model = static_cast<disturbance::GroundEffectModel>(static_cast<int>(selection->model));
      disturbance.select_ground_effect(model);
      spdlog::info("ground-effect model set to {} from the selection topic", static_cast<int>(selection->model));
    }
    if (!truth_reader.wait(std::chrono::milliseconds(100))) {
      if (std::chrono::steady_clock::now() - last_sample > timeout)
        throw std::runtime_error("no sample on topic 'trustfly/state/true' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s");
      continue;
    }
    last_sample = std::chrono::steady_clock::now();
    truth_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      if (m.step != next_step) {
        spdlog::warn("state step {} arrived while expecting {}; answering it", m.step, next_step);
      }
      const auto& wrench = disturbance.compute(m.sim_time_s, bridge::rigid_body_state(m));
      const bridge::Stamp stamp{m.vehicle_id, m.step, m.sim_time_s, core::wall_time_ns()};
      wrench_writer.write(bridge::to_message(stamp, wrench, storage));
      heartbeat.set_progress(m.step, m.sim_time_s);
      if (next_step == 0) heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);  // as the plant and the controller say
      next_step = m.step + 1;
    });
  }
  dds_wait_for_acks(wrench_writer.handle(), DDS_SECS(2));
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, "scenario ended");
  spdlog::info("answered {} states; scenario ended", next_step);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-disturbance: wind, turbulence, lumped wrench and ground-effect service",
               "trustfly-disturbance"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common);
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("disturbance", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("disturbance", [&] { return run(common); });
}
