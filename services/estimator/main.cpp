// trustfly-estimator: the flight computer's state estimator (state_source: estimated).
// Fuses each sensor batch of the plant (trustfly/sensors/samples: the IMU samples and
// aiding fixes of one control period) with the library's error-state Kalman filter
// (sim::EstimatorRole) and publishes the estimate with the same step number on
// trustfly/state/estimated, which the controller and the learner fly on. A batch that is
// not the next step's (wrong ticks, not finite, unknown kind) is refused (counted in the
// heartbeat's detail and the log), never fused.
//
// Real time: a batch can be lost on the wire (the best-effort stream overwrites what a
// descheduled reader did not take in time). A batch up to one second ahead of the next
// step is then taken: the filter coasts over the lost steps on the last IMU sample
// (EstimatorRole::consume_after_loss) and the lost batches are counted and reported, so
// one lost batch never stops the estimate. If the plant's last batches are lost, the run
// ends when the plant has been silent for the peer timeout. In lockstep every batch
// arrives, and one that is not the next step's is refused.
#include <bit>
#include <fstream>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/node.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/estimator_role.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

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

// Refused and lost batches: counted, logged at powers of two (visible, never a flood),
// and said in the heartbeat's detail.
class BatchTally {
 public:
  explicit BatchTally(service::Node& node) : node_(node) {}
  void refused(const std::string& problem) {
    if (power_of_two(++refused_)) {
      spdlog::warn("sensor batch refused ({} so far): {}", refused_, problem);
      node_.running(detail());
    }
  }
  void lost(std::uint64_t count, std::uint64_t before_step) {
    if (count == 0) return;
    const std::uint64_t before = lost_;
    lost_ += count;
    if (std::bit_floor(lost_) > before) {  // a power of two reached
      spdlog::warn("{} sensor batch(es) lost before step {} ({} so far): the filter coasted over them", count,
                   before_step, lost_);
      node_.running(detail());
    }
  }
  std::string detail() const {
    std::string d = node_.common().mode;
    if (lost_ > 0) d += fmt::format("; lost {} sensor batches (coasted)", lost_);
    if (refused_ > 0) d += fmt::format("; refused {} sensor batches", refused_);
    return d;
  }
  std::uint64_t refused_count() const { return refused_; }
  std::uint64_t lost_count() const { return lost_; }

 private:
  static bool power_of_two(std::uint64_t n) { return (n & (n - 1)) == 0; }
  service::Node& node_;
  std::uint64_t refused_ = 0;
  std::uint64_t lost_ = 0;
};

int run(const service::CommonOptions& common, const std::string& trace_path, bool answer_in_listener) {
  service::Node node(common, "estimator", answer_in_listener);
  const sim::ScenarioSpec& spec = node.spec();
  if (spec.state_source != sim::StateSource::kEstimated) {
    throw std::runtime_error("scenario '" + spec.name + "' (" + common.scenario_path +
                             "): state_source is not 'estimated'; nothing to estimate");
  }
  const bool realtime = node.realtime();
  dds::Reader<trustfly_SensorSamples> samples_reader(node.participant(), dds::topic_spec("sensor_samples"),
                                                     node.stream_qos());
  dds::Writer<trustfly_VehicleState> estimate_writer(node.participant(), dds::topic_spec("state_estimated"),
                                                     node.step_writer_qos(node.stream_qos()));
  sim::EstimatorRole estimator(spec, node.seed());
  EstimateTrace trace(trace_path);
  BatchTally tally(node);
  spdlog::info("scenario '{}', seed {}, {} IMU ticks per step, {} mode, DDS domain {}", spec.name, node.seed(),
               estimator.imu_ticks_per_step(), common.mode, common.domain_id);
  node.ready("waiting for the plant");

  const std::uint64_t last_step = spec.step_count();
  sensors::SensorBatch batch;
  auto last_sample = Clock::now();
  bool done = false;
  auto answer = [&](const trustfly_SensorSamples& m) {
    bridge::sensor_batch(m, batch);
    // Lockstep: only the next step's batch. Real time: a later one too (lost batches).
    const std::string problem =
        realtime ? estimator.batch_problem_after_loss(batch, m.step)
                 : (m.step != estimator.steps() ? "step " + std::to_string(m.step) + " while expecting " +
                                                      std::to_string(estimator.steps())
                                                : estimator.batch_problem(batch));
    if (!problem.empty()) {
      tally.refused(problem);
      return;
    }
    const bool first = estimator.steps() == 0;
    tally.lost(estimator.consume_after_loss(batch, m.step), m.step);
    const bridge::Stamp stamp{m.vehicle_id, m.step, m.sim_time_s, core::wall_time_ns()};
    node.write(estimate_writer, bridge::to_message(stamp, estimator.estimate(), estimator.extras()));
    trace.write(m.step, m.sim_time_s, estimator.estimate());
    node.progress(m.step, m.sim_time_s);
    if (first) node.running(tally.detail());
    done = estimator.steps() > last_step;
  };

  service::Node::Steps role;
  role.step = [&](bool) {
    while (!done && !node.writes_pending()) {
      const auto taken = samples_reader.take_each(
          [&](const trustfly_SensorSamples& m, const dds_sample_info_t&) { answer(m); }, 1);
      if (taken == 0) break;
      last_sample = Clock::now();
    }
  };
  role.done = [&] { return done; };
  role.watch = [&](bool input) {
    if (input) return true;
    const auto silent = Clock::now() - last_sample;
    // Real time: the plant's last batches lost. It has been silent for the peer timeout
    // and what is missing is no more than the longest gap that would have been bridged.
    if (realtime && estimator.steps() > 0 && silent > node.peer_timeout() &&
        last_step + 1 - estimator.steps() <= estimator.max_lost_steps()) {
      tally.lost(last_step + 1 - estimator.steps(), last_step + 1);
      done = true;
      return false;
    }
    if (silent > node.silence_timeout()) {
      throw std::runtime_error("no sample on topic 'trustfly/sensors/samples' (the plant) for " +
                               std::to_string(spec.peer_timeout_s + 5.0) + " s, after " +
                               std::to_string(estimator.steps()) + " steps");
    }
    return true;
  };
  if (realtime) {
    role.wake_interval = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(spec.control_period_s));
  }
  node.wake_on(samples_reader);
  node.run_steps(std::move(role));

  trace.finish();
  const auto& counters = estimator.estimator().filter().counters();
  node.finish(fmt::format("scenario ended; fused {} fixes ({} late); lost {} batches; refused {} batches",
                          counters.fused, counters.delayed_fused, tally.lost_count(), tally.refused_count()),
              estimate_writer);
  spdlog::info("estimated {} steps; fused {} aiding measurements ({} late, {} too old); lost {} and refused {} "
               "sensor batches",
               estimator.steps(), counters.fused, counters.delayed_fused, counters.refused_too_old,
               tally.lost_count(), tally.refused_count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-estimator: error-state Kalman filter on the plant's sensor samples", "trustfly-estimator"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "estimator");
  std::string trace_path;
  app.add_option("--trace", trace_path, "write the exact (hex-float) estimate of every step to this file");
  bool answer_in_listener = true;
  app.add_option("--answer-in-listener", answer_in_listener,
                 "lockstep: fuse and publish on Cyclone's receive thread (one wake-up less per step); "
                 "false: on the main thread")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("estimator", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("estimator", [&] { return run(common, trace_path, answer_in_listener); });
}
