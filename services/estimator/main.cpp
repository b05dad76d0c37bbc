// trustfly-estimator: the flight computer's state estimator (state_source: estimated).
// Fuses each sensor batch of the plant (trustfly/sensors/samples: the IMU samples and
// aiding fixes of one control period) with the library's error-state Kalman filter
// (sim::EstimatorRole) and publishes the estimate with the same step number on
// trustfly/state/estimated, which the controller and the learner fly on. A batch that is
// not the next step's (wrong ticks, not finite, unknown kind) is refused (counted in the
// heartbeat's detail and the log), never fused.
#include <fstream>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/estimator_role.hpp"

namespace {

using namespace tf;

// The estimate per step as exact trace rows (the estimated state in the measured
// columns, the rest zero), for the lockstep equivalence check.
class EstimateTrace {
 public:
  explicit EstimateTrace(const std::string& path) : path_(path) {
    if (path_.empty()) return;
    out_.open(path_);
    if (!out_) throw std::runtime_error("cannot open the trace file " + path_ + " for writing");
    sim::write_exact_trace_header(out_);
  }
  void write(std::uint64_t step, double time_s, const dynamics::RigidBodyState& estimate) {
    if (path_.empty()) return;
    sim::StepRecord row;
    row.step = step;
    row.time_s = time_s;
    row.measured = estimate;
    sim::write_exact_trace_row(out_, row);
  }
  void finish() {
    if (path_.empty()) return;
    out_.close();
    if (!out_) throw std::runtime_error("cannot write the trace to " + path_);
  }

 private:
  std::string path_;
  std::ofstream out_;
};

int run(const service::CommonOptions& common, const std::string& trace_path) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  if (spec.state_source != sim::StateSource::kEstimated) {
    throw std::runtime_error("scenario '" + spec.name + "' (" + common.scenario_path +
                             "): state_source is not 'estimated'; nothing to estimate");
  }
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant(service::participant_options(common));
  participant.serve_vehicle(spec.vehicle_id);  // other vehicles' samples never reach this estimator
  service::Heartbeat heartbeat(participant, "estimator", spec.vehicle_id);
  const auto qos = service::stream_qos(common, spec);
  dds::Reader<trustfly_SensorSamples> samples_reader(participant, dds::topic_spec("sensor_samples"), qos);
  dds::Writer<trustfly_VehicleState> estimate_writer(participant, dds::topic_spec("state_estimated"), qos);
  sim::EstimatorRole estimator(spec, seed);
  EstimateTrace trace(trace_path);
  spdlog::info("scenario '{}', seed {}, {} IMU ticks per step, DDS domain {}", spec.name, seed,
               estimator.imu_ticks_per_step(), common.domain_id);
  heartbeat.set_state(trustfly_SERVICE_STATE_READY, "waiting for the plant");

  const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(spec.peer_timeout_s + 5.0));
  const std::uint64_t last_step = spec.step_count();
  sensors::SensorBatch batch;
  auto last_sample = std::chrono::steady_clock::now();
  std::uint64_t refused = 0;
  auto answer = [&](const trustfly_SensorSamples& m) {
    bridge::sensor_batch(m, batch);
    std::string problem = m.step != estimator.steps() ? "step " + std::to_string(m.step) + " while expecting " +
                                                            std::to_string(estimator.steps())
                                                      : estimator.batch_problem(batch);
    if (!problem.empty()) {
      ++refused;
      if ((refused & (refused - 1)) == 0) {  // logged at powers of two: visible, never a flood
        spdlog::warn("sensor batch refused ({} so far): {}", refused, problem);
        heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING,
                            fmt::format("{}; refused {} sensor batches", common.mode, refused));
      }
      return;
    }
    estimator.consume(batch);
    const bridge::Stamp stamp{m.vehicle_id, m.step, m.sim_time_s, core::wall_time_ns()};
    estimate_writer.write(bridge::to_message(stamp, estimator.estimate(), estimator.extras()));
    trace.write(m.step, m.sim_time_s, estimator.estimate());
    heartbeat.set_progress(m.step, m.sim_time_s);
    if (m.step == 0) heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);
  };

  while (estimator.steps() <= last_step) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    if (!samples_reader.wait(std::chrono::milliseconds(100))) {
      if (std::chrono::steady_clock::now() - last_sample > timeout) {
        throw std::runtime_error("no sample on topic 'trustfly/sensors/samples' (the plant) for " +
                                 std::to_string(spec.peer_timeout_s + 5.0) + " s");
      }
      continue;
    }
    last_sample = std::chrono::steady_clock::now();
    samples_reader.take_each([&](const trustfly_SensorSamples& m, const dds_sample_info_t&) { answer(m); });
  }
  estimate_writer.wait_for_acks(std::chrono::seconds(2));
  trace.finish();
  const auto& counters = estimator.estimator().filter().counters();
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED,
                      fmt::format("scenario ended; fused {} fixes ({} late); refused {} batches", counters.fused,
                                  counters.delayed_fused, refused));
  spdlog::info("estimated {} steps; fused {} aiding measurements ({} late, {} too old); refused {} sensor batches",
               estimator.steps(), counters.fused, counters.delayed_fused, counters.refused_too_old, refused);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-estimator: error-state Kalman filter on the plant's sensor samples", "trustfly-estimator"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "estimator");
  std::string trace_path;
  app.add_option("--trace", trace_path, "write the exact (hex-float) estimate of every step to this file");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("estimator", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("estimator", [&] { return run(common, trace_path); });
}
