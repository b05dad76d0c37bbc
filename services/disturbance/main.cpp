// trustfly-disturbance: computes the disturbance wrench (wind, gusts, turbulence,
// lumped forces/torques, ground-effect ratio) from each true state and publishes it with
// the same step number. Switches ground-effect model when told on the selection topic.
// A received state with a non-finite field, or a selection of an unknown model, is
// refused (counted in the heartbeat's detail and the log), never used.
#include <spdlog/spdlog.h>


#include "tf/bridge/messages.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/ordered_writes.hpp"
#include "tf/service/listener_steps.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;

int run(const service::CommonOptions& common, bool answer_in_listener) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant(service::participant_options(common));
  participant.serve_vehicle(spec.vehicle_id);  // other vehicles' samples never reach this service
  service::Heartbeat heartbeat(participant, "disturbance", spec.vehicle_id);
  // Lockstep: answer in a data-available listener on Cyclone's receive thread (below),
  // whose writes must never block (dds::OrderedWrites).
  const bool in_listener = common.mode != "realtime" && answer_in_listener;
  const auto qos = service::stream_qos(common, spec);
  auto writer_qos = qos;
  if (in_listener) writer_qos.max_blocking = dds::kNeverBlock;
  dds::Reader<trustfly_VehicleState> truth_reader(participant, dds::topic_spec("state_true"), qos);
  dds::Writer<trustfly_DisturbanceWrench> wrench_writer(participant, dds::topic_spec("disturbance_wrench"), writer_qos);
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
  dds::OrderedWrites out;  // listener path: writes that would block wait for the main thread
  std::uint64_t states_refused = 0, selections_refused = 0;
  auto refused = [&](std::uint64_t& count, const char* what, std::uint64_t step) {
    ++count;
    if ((count & (count - 1)) != 0) return;  // logged at powers of two: visible, never a flood
    spdlog::warn("step {}: {} refused ({} so far)", step, what, count);
    heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING,
                        fmt::format("{}; refused: {} states, {} selections", common.mode, states_refused,
                                    selections_refused));
  };
  auto take_selection = [&] {
    if (auto selection = selection_reader.take_latest()) {
      if (selection->model != trustfly_GROUND_EFFECT_NONE && selection->model != trustfly_GROUND_EFFECT_CHEESEMAN_BENNETT &&
          selection->model != trustfly_GROUND_EFFECT_CONYERS) {
        refused(selections_refused, "ground-effect selection of an unknown model", selection->step);
        return;
      }
      const auto model = static_cast<disturbance::GroundEffectModel>(static_cast<int>(selection->model));
      disturbance.select_ground_effect(model);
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
    if (m.step != next_step) {
      spdlog::warn("state step {} arrived while expecting {}; answering it", m.step, next_step);
    }
    const auto& wrench = disturbance.compute(m.sim_time_s, bridge::rigid_body_state(m));
    const bridge::Stamp stamp{m.vehicle_id, m.step, m.sim_time_s, core::wall_time_ns()};
    if (in_listener) {
      out.write(wrench_writer, bridge::to_message(stamp, wrench, storage));
    } else {
      wrench_writer.write(bridge::to_message(stamp, wrench, storage));
    }
    heartbeat.set_progress(m.step, m.sim_time_s);
    // RUNNING at the first state, as the plant and the controller say.
    if (next_step == 0) heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
    next_step = m.step + 1;
  };
  auto silent = [&] {
    return std::runtime_error("no sample on topic 'trustfly/state/true' (the plant) for " +
                              std::to_string(spec.peer_timeout_s + 5.0) + " s");
  };

  // Lockstep: answer each true state in a data-available listener, on Cyclone's receive
  // thread, instead of waking this thread for it. This thread watches for the end, a
  // signal and the peer timeout, and sends a write that would have blocked the receive
  // thread (the acknowledgements that release it arrive there). The listener only tries
  // the mutex: its holder may be this thread waiting for those acknowledgements.
  if (in_listener) {
    service::ListenerSteps::Loop loop;
    loop.step = [&](bool) {
      take_selection();
      // One state at a time: a queued write holds `storage` until it is sent.
      while (next_step <= last_step && !out.pending() &&
             truth_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) { answer(m); },
                                    1) > 0) {
        last_sample = std::chrono::steady_clock::now();
      }
    };
    loop.done = [&] { return next_step > last_step; };
    loop.keep_going = [&] {
      if (service::stop_requested()) throw std::runtime_error("stopped by signal");
      if (std::chrono::steady_clock::now() - last_sample > timeout) throw silent();
      return true;
    };
    service::ListenerSteps schedule(out, timeout, std::move(loop));
    schedule.run([&] { truth_reader.on_data_available([&] { schedule.on_data(); }); },
              [&] { truth_reader.on_data_available({}); });  // waits for a running callback
  }

  while (next_step <= last_step) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    take_selection();
    if (!truth_reader.wait(std::chrono::milliseconds(100))) {
      if (std::chrono::steady_clock::now() - last_sample > timeout) throw silent();
      continue;
    }
    last_sample = std::chrono::steady_clock::now();
    truth_reader.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) { answer(m); });
  }
  dds_wait_for_acks(wrench_writer.handle(), DDS_SECS(2));
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED,
                      "scenario ended" + dds::foreign_vehicle_note(participant.foreign_vehicle_samples_dropped()));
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
