// trustfly-plant: the 6-DoF plant service; it owns simulation time.
//  lockstep: publish state k, wait for the command and the disturbance of step k
//            (matched by sequence number), integrate one period, publish state k+1.
//  realtime: advance on the wall clock at the control rate, holding the newest command
//            and disturbance; count late commands, measure loop latency and wake-up jitter.
// A command or disturbance the plant cannot use (sim::PlantInputs) is refused, counted
// (log and heartbeat detail) and treated as lost; a crash (a touch-down too fast or too
// tilted) is logged when it happens and reported in the FINISHED heartbeat.
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/matched.hpp"
#include "tf/dds/ordered_writes.hpp"
#include "tf/service/listener_steps.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/latency_histogram.hpp"
#include "tf/sim/plant_inputs.hpp"
#include "tf/sim/summary.hpp"
#include "tf/sim/roles.hpp"

namespace {

using namespace tf;
using std::chrono::duration_cast;
using std::chrono::nanoseconds;
using Clock = std::chrono::steady_clock;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

struct PlantEndpoints {
  /// estimated (state_source: estimated): the sensor samples go out instead of a
  /// measured state, for trustfly-estimator.
  PlantEndpoints(const dds::Participant& p, const dds::QosOverrides& qos, const dds::QosOverrides& writer_qos,
                 bool estimated)
      : truth(p, dds::topic_spec("state_true"), writer_qos),
        measured(p, dds::topic_spec("state_measured"), writer_qos),
        command(p, dds::topic_spec("actuator_command"), qos),
        wrench(p, dds::topic_spec("disturbance_wrench"), qos) {
    if (estimated) {
      samples.emplace(p, dds::topic_spec("sensor_samples"), writer_qos);
      // Never read: its matches tell which participant writes the estimate (the stream's
      // QoS, so that it matches; one sample kept).
      auto newest = qos;
      newest.history_depth = 1;
      estimate_probe.emplace(p, dds::topic_spec("state_estimated"), newest);
    }
  }

  void publish(const sim::PlantRole& plant, std::uint32_t vehicle_id) {
    const bridge::Stamp stamp{vehicle_id, plant.step(), plant.time_s(), core::wall_time_ns()};
    truth.write(bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
    write_measured(plant, stamp, [](auto& writer, const auto& m) { writer.write(m); });
  }
  /// The measured state, or with the estimator the sensor samples.
  template <class Write>
  void write_measured(const sim::PlantRole& plant, const bridge::Stamp& stamp, Write&& write) {
    if (samples) {
      write(*samples, bridge::to_message(stamp, *plant.sensor_batch(), imu_storage, aiding_storage));
    } else {
      write(measured, bridge::to_message(stamp, plant.measured(), plant.measured_extras()));
    }
  }
  /// The same through `out` (from a listener: never blocks). The measured state first:
  /// its readers (controller, learner) run on the other core, while the disturbance
  /// service, which reads the true state, shares the plant's core and would otherwise
  /// preempt the plant before the controller's state is out.
  void publish(const sim::PlantRole& plant, std::uint32_t vehicle_id, dds::OrderedWrites& out) {
    const bridge::Stamp stamp{vehicle_id, plant.step(), plant.time_s(), core::wall_time_ns()};
    write_measured(plant, stamp, [&](auto& writer, const auto& m) { out.write(writer, m); });
    out.write(truth, bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
  }

  // Volatile topics: state 0 must not go out before the peers listen. "Some reader is
  // matched" is not enough (a logger may be that reader): the participant that writes
  // the wrench must be among the readers of the true state, and the one that writes the
  // command among the readers of the measured state.
  void wait_for_peers(nanoseconds timeout) {
    require(command.wait_for_writers(1, timeout),
            "no writer of 'trustfly/actuator/command' (the controller) appeared within the peer timeout");
    require(wrench.wait_for_writers(1, timeout),
            "no writer of 'trustfly/disturbance/wrench' (the disturbance service) appeared within the peer timeout");
    const auto give_up = Clock::now() + timeout;
    auto listening = [&](const auto& writer, const auto& peer_reader) {
      return dds::includes_all(dds::matched_participants(writer.handle()),
                               dds::matched_participants(peer_reader.handle()));
    };
    while (!listening(truth, wrench)) {
      require(Clock::now() < give_up,
              "the disturbance service's reader of 'trustfly/state/true' did not appear within the peer timeout");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (samples) {
      // The estimator's own estimate reaches a late controller (lockstep streams keep
      // their first steps for late joiners); the plant needs the estimator listening.
      require(estimate_probe->wait_for_writers(1, timeout),
              "no writer of 'trustfly/state/estimated' (trustfly-estimator) appeared within the peer timeout");
      while (!listening(*samples, *estimate_probe)) {
        require(Clock::now() < give_up,
                "the estimator's reader of 'trustfly/sensors/samples' did not appear within the peer timeout");
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      return;
    }
    while (!listening(measured, command)) {
      require(Clock::now() < give_up,
              "the controller's reader of 'trustfly/state/measured' did not appear within the peer timeout");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  // Recorders (a logger) are not peers of the lockstep: nothing waits for them, and a
  // lockstep run outruns the 64-state late-joiner history within milliseconds. So the
  // plant can be told to wait for them too: every participant heard beating as one of
  // `services` must read both state topics before state 0 goes out.
  void wait_for_recorders(const dds::Participant& p, const std::vector<std::string>& services,
                          nanoseconds timeout) {
    if (services.empty()) return;
    dds::QosOverrides keep_all;
    keep_all.history_depth = 0;
    keep_all.deadline = nanoseconds(0);
    dds::Reader<trustfly_ServiceHeartbeat> beats(p, dds::topic_spec("heartbeat"), keep_all);
    std::map<std::string, std::vector<dds_guid_t>> heard;  // service -> its participants
    const auto give_up = Clock::now() + timeout;
    for (;;) {
      beats.take_each([&](const trustfly_ServiceHeartbeat& beat, const dds_sample_info_t& info) {
        const std::string name = beat.service_name;
        if (std::find(services.begin(), services.end(), name) == services.end()) return;
        if (beat.state == trustfly_SERVICE_STATE_FINISHED || beat.state == trustfly_SERVICE_STATE_FAILED) return;
        if (const auto guid = dds::publishing_participant(beats.handle(), info.publication_handle))
          if (!dds::includes_all(heard[name], {*guid})) heard[name].push_back(*guid);
      });
      std::string missing;
      for (const auto& name : services) {
        const auto& who = heard[name];
        if (who.empty()) {
          missing = "no heartbeat of '" + name + "'";
        } else if (!dds::includes_all(dds::matched_participants(truth.handle()), who) ||
                   !dds::includes_all(dds::matched_participants(measured.handle()), who)) {
          missing = "'" + name + "' does not read both 'trustfly/state/true' and 'trustfly/state/measured'";
        }
        if (!missing.empty()) break;
      }
      if (missing.empty()) return;
      require(Clock::now() < give_up, "--wait-for-recorders: " + missing + " within the peer timeout");
      beats.wait(std::chrono::milliseconds(5));
    }
  }

  dds::Writer<trustfly_VehicleState> truth;
  dds::Writer<trustfly_VehicleState> measured;
  dds::Reader<trustfly_ActuatorCommand> command;
  dds::Reader<trustfly_DisturbanceWrench> wrench;
  std::optional<dds::Writer<trustfly_SensorSamples>> samples;
  std::optional<dds::Reader<trustfly_VehicleState>> estimate_probe;
  std::vector<trustfly_ImuSample> imu_storage;        // a queued write holds them until it is sent
  std::vector<trustfly_AidingSample> aiding_storage;
};

// The exact trace, streamed a row per step as the run goes (the plant keeps no rows:
// its memory does not grow with the run's length). Opened before the run so a bad path
// fails before anything flies.
class TraceStream {
 public:
  explicit TraceStream(const std::string& path) : path_(path) {
    if (path_.empty()) return;
    out_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    out_.open(path_);
    require(static_cast<bool>(out_), "cannot open the trace file " + path_ + " for writing");
    sim::write_exact_trace_header(out_);
  }
  void write(const sim::StepRecord& row) {
    if (!path_.empty()) sim::write_exact_trace_row(out_, row);
  }
  void finish() {
    if (path_.empty()) return;
    out_.flush();
    require(static_cast<bool>(out_), "cannot write the trace to " + path_);
    out_.close();
    spdlog::info("wrote the exact trace to {}", path_);
  }

 private:
  std::string path_;
  std::vector<char> buffer_ = std::vector<char>(1u << 16);
  std::ofstream out_;
};

sim::StepRecord record_of(const sim::PlantRole& plant) {
  sim::StepRecord row = sim::make_step_record(plant.step(), plant.time_s(), plant.truth(), plant.measured(), {});
  row.rotor_speed_radps = plant.plant().rotor_speed_radps();
  row.true_mass_kg = plant.plant().mass_kg();
  return row;
}

// The plant's inputs as refused, and its crash, as they happen: a log line when a count
// reaches a power of two (every attack is visible, none floods the log) and the counts in
// the heartbeat's detail.
class InputWatch {
 public:
  InputWatch(const dynamics::RotorParams& rotor, service::Heartbeat& heartbeat, std::string mode)
      : inputs_(rotor), heartbeat_(heartbeat), mode_(std::move(mode)) {}

  bool accept(const trustfly_ActuatorCommand& m) { return seen(inputs_.accept(m), inputs_.commands_refused(), m.step, "command"); }
  bool accept(const trustfly_DisturbanceWrench& m) {
    return seen(inputs_.accept(m), inputs_.wrenches_refused(), m.step, "disturbance");
  }
  /// After each step: logs the crash once.
  void after_step(const sim::PlantRole& plant) {
    if (crash_logged_ || !plant.plant().crash()) return;
    crash_logged_ = true;
    spdlog::warn("{}", sim::crash_text(*plant.plant().crash()));
  }
  /// "; refused ..." when something was refused, else "".
  std::string refusals() const {
    if (inputs_.commands_refused() + inputs_.wrenches_refused() == 0) return "";
    return fmt::format("; refused {} commands, {} disturbances", inputs_.commands_refused(), inputs_.wrenches_refused());
  }

 private:
  bool seen(bool accepted, std::uint64_t count, std::uint64_t step, const char* what) {
    if (accepted || (count & (count - 1)) != 0) return accepted;
    spdlog::warn("step {}: {} refused (not finite or out of range), treated as lost; {} so far", step, what, count);
    heartbeat_.set_state(trustfly_SERVICE_STATE_RUNNING, mode_ + refusals());
    return false;
  }
  sim::PlantInputs inputs_;
  service::Heartbeat& heartbeat_;
  std::string mode_;
  bool crash_logged_ = false;
};

void run_lockstep(const sim::ScenarioSpec& spec, sim::PlantRole& plant, PlantEndpoints& io, nanoseconds timeout,
                  service::Heartbeat& heartbeat, TraceStream& trace, InputWatch& watch) {
  const std::uint64_t steps = spec.step_count();
  for (std::uint64_t k = 0; k <= steps; ++k) {
    io.publish(plant, spec.vehicle_id);
    heartbeat.set_progress(k, plant.time_s());
    sim::StepRecord row = record_of(plant);
    if (k == steps) {
      trace.write(row);
      break;
    }
    row.command = service::wait_for_step_if(
        io.command, k, timeout, [&](const trustfly_ActuatorCommand& m) { return watch.accept(m); },
        [](const trustfly_ActuatorCommand& m) { return bridge::actuator_command(m); });
    row.disturbance = service::wait_for_step_if(
        io.wrench, k, timeout, [&](const trustfly_DisturbanceWrench& m) { return watch.accept(m); },
        [](const trustfly_DisturbanceWrench& m) { return bridge::disturbance_total(m); });
    plant.advance(row.command.rotor_speed_cmd_radps, row.disturbance);
    watch.after_step(plant);
    trace.write(row);
  }
}

// The same steps, driven by data-available listeners of the command and the wrench on
// Cyclone's receive thread instead of waking this thread for each input: when both
// inputs of step k are in, the listener integrates and publishes state k+1 itself. This
// thread publishes state 0 and then only watches for the end, a signal and the peer
// timeout, and sends the state writes that would have blocked the receive thread
// (dds::OrderedWrites; the writers have max_blocking 0). The listeners only try the
// mutex: its holder may be this thread waiting for acknowledgements that the receive
// thread processes. Inputs of other steps are dropped, as wait_for_step does.
void run_lockstep_in_listeners(const sim::ScenarioSpec& spec, sim::PlantRole& plant, PlantEndpoints& io,
                               nanoseconds timeout, service::Heartbeat& heartbeat, TraceStream& trace,
                               InputWatch& watch) {
  const std::uint64_t steps = spec.step_count();
  dds::OrderedWrites out;
  bool done = false;
  sim::StepRecord row;
  std::optional<bridge::ActuatorCommand> command;
  std::optional<dynamics::DisturbanceInput> wrench;
  auto published_at = Clock::now();
  auto publish = [&] {  // state plant.step()
    io.publish(plant, spec.vehicle_id, out);
    published_at = Clock::now();
    heartbeat.set_progress(plant.step(), plant.time_s());
    row = record_of(plant);
    if (plant.step() == steps) {
      trace.write(row);
      done = true;
    }
  };
  service::ListenerSteps::Loop loop;
  loop.step = [&](bool) {
    while (!done && !out.pending()) {
      const std::uint64_t k = plant.step();
      io.command.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
        if (m.step == k && !command && watch.accept(m)) command = bridge::actuator_command(m);
      });
      io.wrench.take_each([&](const trustfly_DisturbanceWrench& m, const dds_sample_info_t&) {
        if (m.step == k && !wrench && watch.accept(m)) wrench = bridge::disturbance_total(m);
      });
      if (!command || !wrench) break;
      row.command = *command;
      row.disturbance = *wrench;
      plant.advance(row.command.rotor_speed_cmd_radps, row.disturbance);
      watch.after_step(plant);
      trace.write(row);
      command.reset();
      wrench.reset();
      publish();
    }
  };
  loop.done = [&] { return done; };
  loop.keep_going = [&] {
    if (service::stop_requested())
      throw std::runtime_error("stopped while waiting for the inputs of step " + std::to_string(plant.step()));
    if (Clock::now() - published_at > timeout) {
      const std::string topic = !command ? "trustfly/actuator/command" : "trustfly/disturbance/wrench";
      throw std::runtime_error("no sample for step " + std::to_string(plant.step()) + " on topic '" + topic +
                               "' within " + std::to_string(std::chrono::duration<double>(timeout).count()) +
                               " s (is its publisher running?)");
    }
    return true;
  };
  service::ListenerSteps schedule(out, timeout, std::move(loop));
  schedule.run(
      [&] {
        publish();  // state 0, before the listeners: nothing can answer it earlier
        io.command.on_data_available([&] { schedule.on_data(); });
        io.wrench.on_data_available([&] { schedule.on_data(); });
      },
      [&] {
        io.command.on_data_available({});  // waits for a running callback
        io.wrench.on_data_available({});
      });
  if (out.deferred() > 0) spdlog::info("{} state writes waited for the main thread", out.deferred());
}

struct RealtimeOptions {
  /// Sleep until this long before each tick, then spin on the clock: the kernel's
  /// wake-up latency (tens of us on this VM) lands before the tick instead of after it.
  nanoseconds busy_wait{0};
};

// Constant memory, whatever the run's length: counters and fixed histograms.
struct RealtimeReport {
  std::uint64_t late_commands = 0;   // no command of step k by the tick of step k+1
  std::uint64_t missing_wrench = 0;  // same for the disturbance
  std::uint64_t overruns = 0;        // ticks that started more than one period late
  sim::LatencyHistogram loop_latency;   // state k published -> command k received
  sim::LatencyHistogram wakeup_jitter;  // tick lateness
  sim::LatencyHistogram publish_time;   // writing the two states (where a stall would show)
};

// Keeps every page the process touches resident (no major fault, no reclaim under the
// other engineers' builds) and touches the stack the loop will use. MCL_ONFAULT: lock
// pages as they are touched rather than populating every mapping now (each thread's
// 8 MB stack would otherwise become resident: the 32 MB memory goal). The loop's heap
// is fixed before it starts, so after the first steps nothing faults. Needs
// CAP_IPC_LOCK or a sufficient RLIMIT_MEMLOCK; a failure is a warning.
void lock_memory() {
  if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) {
    spdlog::warn("mlockall failed ({}): page faults may delay the real-time loop", std::strerror(errno));
    return;
  }
  constexpr std::size_t kStack_bytes = 256 * 1024;
  unsigned char stack[kStack_bytes];
  std::memset(stack, 0, sizeof stack);
  asm volatile("" : : "r"(stack) : "memory");  // keep the writes: the point is touching the pages
}

void sleep_until(Clock::time_point t, nanoseconds busy_wait) {
  const auto ns = duration_cast<nanoseconds>((t - busy_wait).time_since_epoch()).count();
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  // steady_clock is CLOCK_MONOTONIC on Linux/libstdc++.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !service::stop_requested()) {
  }
  while (busy_wait.count() > 0 && Clock::now() < t) {
  }
}

// One waitset over the command and the wrench readers, so the loop sleeps until either
// arrives (instead of waking every 200 us to look at the wrench).
class StepInputs {
 public:
  explicit StepInputs(const dds::Participant& participant, PlantEndpoints& io)
      : waitset_(dds::check(dds_create_waitset(participant.handle()), "creating the plant's input waitset")),
        command_(dds::check(dds_create_readcondition(io.command.handle(), DDS_ANY_STATE),
                            "creating a read condition on 'trustfly/actuator/command'")),
        wrench_(dds::check(dds_create_readcondition(io.wrench.handle(), DDS_ANY_STATE),
                           "creating a read condition on 'trustfly/disturbance/wrench'")) {
    dds::check(dds_waitset_attach(waitset_.handle(), command_.handle(), 0), "attaching the command condition");
    dds::check(dds_waitset_attach(waitset_.handle(), wrench_.handle(), 1), "attaching the wrench condition");
  }
  ~StepInputs() {
    dds_waitset_detach(waitset_.handle(), command_.handle());
    dds_waitset_detach(waitset_.handle(), wrench_.handle());
  }
  StepInputs(const StepInputs&) = delete;
  StepInputs& operator=(const StepInputs&) = delete;
  void wait(nanoseconds timeout) { dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count()); }

 private:
  dds::Entity waitset_, command_, wrench_;
};

std::string us(double s) { return fmt::format("{:.1f}", s * 1e6); }

std::string realtime_detail(const RealtimeReport& r) {
  const auto jitter = r.wakeup_jitter.summary();
  // "latency" is state -> command; the heartbeat's detail holds 127 characters, so it stays terse.
  const auto latency = r.loop_latency.summary();
  return fmt::format("realtime: {} late, {} overruns; jitter p50/p99/max {}/{}/{} us; latency p50/p99/max {}/{}/{} us",
                     r.late_commands, r.overruns, us(jitter.p50_s), us(jitter.p99_s), us(jitter.max_s),
                     us(latency.p50_s), us(latency.p99_s), us(latency.max_s));
}

void run_realtime(const sim::ScenarioSpec& spec, sim::PlantRole& plant, PlantEndpoints& io, StepInputs& inputs,
                  const RealtimeOptions& options, service::Heartbeat& heartbeat, TraceStream& trace,
                  RealtimeReport& report, InputWatch& watch) {
  const auto period = duration_cast<nanoseconds>(std::chrono::duration<double>(spec.control_period_s));
  const std::uint64_t steps = spec.step_count();
  const auto status_every_steps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1.0 / spec.control_period_s));
  bridge::ActuatorCommand held_command;
  held_command.rotor_speed_cmd_radps = plant.plant().rotor_speed_radps();  // until the first command
  dynamics::DisturbanceInput held_wrench;
  auto tick = Clock::now();
  for (std::uint64_t k = 0; k <= steps; ++k) {
    if (service::stop_requested()) throw std::runtime_error("stopped by signal");
    const auto published_at = Clock::now();
    io.publish(plant, spec.vehicle_id);
    report.publish_time.add(std::chrono::duration<double>(Clock::now() - published_at).count());
    heartbeat.set_progress(k, plant.time_s());
    sim::StepRecord row = record_of(plant);
    if (k == steps) {
      trace.write(row);
      break;
    }
    // Collect what arrives until the next tick; the newest command wins.
    const auto next_tick = tick + period;
    bool command_on_time = false, wrench_on_time = false;
    while (true) {
      io.command.take_each([&](const trustfly_ActuatorCommand& m, const dds_sample_info_t&) {
        if (!watch.accept(m)) return;  // lost: the last valid command stays held
        held_command = bridge::actuator_command(m);  // controller ids fit the string's inline buffer
        if (m.step == k && !command_on_time) {
          command_on_time = true;
          report.loop_latency.add(std::chrono::duration<double>(Clock::now() - published_at).count());
        }
      });
      io.wrench.take_each([&](const trustfly_DisturbanceWrench& m, const dds_sample_info_t&) {
        if (!watch.accept(m)) return;
        held_wrench = bridge::disturbance_total(m);
        wrench_on_time = wrench_on_time || m.step == k;
      });
      const auto now = Clock::now();
      if (now >= next_tick || (command_on_time && wrench_on_time)) break;
      inputs.wait(next_tick - now);
    }
    if (!command_on_time) ++report.late_commands;
    if (!wrench_on_time) ++report.missing_wrench;
    row.command = held_command;
    row.disturbance = held_wrench;
    plant.advance(held_command.rotor_speed_cmd_radps, held_wrench);
    watch.after_step(plant);
    trace.write(row);

    if ((k + 1) % status_every_steps == 0) {
      // Once a second, the figures so far in the heartbeat's detail (`trustfly status`).
      heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, realtime_detail(report) + watch.refusals());
    }
    sleep_until(next_tick, options.busy_wait);
    const auto woke = Clock::now();
    report.wakeup_jitter.add(std::chrono::duration<double>(woke - next_tick).count());
    if (woke - next_tick > period) {
      // Far behind (the process was stopped or starved): restart the schedule rather than
      // integrating a burst of steps to catch up.
      ++report.overruns;
      tick = woke;
    } else {
      tick = next_tick;
    }
  }
}

int run(const service::CommonOptions& common, const std::string& trace_path, const RealtimeOptions& options,
        const std::vector<std::string>& recorders, bool in_listeners) {
  const sim::ScenarioSpec spec = service::load_scenario_for(common);
  const std::uint64_t seed = service::run_seed(common, spec);
  dds::Participant participant(service::participant_options(common));
  participant.serve_vehicle(spec.vehicle_id);  // other vehicles' samples never reach this plant
  spdlog::info("scenario '{}' ({}), seed {}, {} steps of {} s, {} mode, DDS domain {} ({})", spec.name,
               common.scenario_path, seed, spec.step_count(), spec.control_period_s, common.mode, common.domain_id,
               dds::describe_config_choice(service::participant_options(common)));
  service::Heartbeat heartbeat(participant, "plant", spec.vehicle_id);
  const bool listeners = common.mode != "realtime" && in_listeners;
  const auto qos = service::stream_qos(common, spec);
  auto writer_qos = qos;
  if (listeners) writer_qos.max_blocking = dds::kNeverBlock;  // see run_lockstep_in_listeners
  const bool estimated = spec.state_source == sim::StateSource::kEstimated;
  PlantEndpoints io(participant, qos, writer_qos, estimated);
  const auto timeout = duration_cast<nanoseconds>(std::chrono::duration<double>(spec.peer_timeout_s));
  io.wait_for_peers(timeout);
  io.wait_for_recorders(participant, recorders, timeout);
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, common.mode);

  // With state_source: estimated the filter runs in trustfly-estimator.
  sim::PlantRole plant(spec, seed, estimated ? sim::EstimatorPlacement::kExternal : sim::EstimatorPlacement::kInPlant);
  InputWatch watch(spec.vehicle.rotor, heartbeat, common.mode);
  TraceStream trace(trace_path);
  const auto wall_start = Clock::now();
  const std::uint64_t steps = spec.step_count();
  std::string finished = "scenario ended";
  if (common.mode == "realtime") {
    lock_memory();
    StepInputs inputs(participant, io);
    RealtimeReport r;
    run_realtime(spec, plant, io, inputs, options, heartbeat, trace, r, watch);
    const auto latency = r.loop_latency.summary();
    const auto jitter = r.wakeup_jitter.summary();
    const auto publish = r.publish_time.summary();
    spdlog::info("real time at {:.0f} Hz: {} late commands, {} missing disturbances, {} overruns of {} steps",
                 1.0 / spec.control_period_s, r.late_commands, r.missing_wrench, r.overruns, steps);
    spdlog::info("loop latency state->command p50 {} us, p99 {} us, max {} us ({} samples)", us(latency.p50_s),
                 us(latency.p99_s), us(latency.max_s), latency.count);
    spdlog::info("wake-up jitter p50 {} us, p99 {} us, max {} us (busy-wait tail {} us)", us(jitter.p50_s),
                 us(jitter.p99_s), us(jitter.max_s), options.busy_wait.count() / 1000);
    spdlog::info("publishing the states p50 {} us, p99 {} us, max {} us", us(publish.p50_s), us(publish.p99_s),
                 us(publish.max_s));
    // The FINISHED heartbeat carries the figures to `trustfly up`'s summary.
    finished = realtime_detail(r);
  } else if (listeners) {
    run_lockstep_in_listeners(spec, plant, io, timeout, heartbeat, trace, watch);
  } else {
    run_lockstep(spec, plant, io, timeout, heartbeat, trace, watch);
  }
  // The FINISHED heartbeat says how the run ended for the vehicle (`trustfly up` prints it).
  if (const auto& crash = plant.plant().crash()) finished = sim::crash_text(*crash) + "; " + finished;
  finished += watch.refusals() + dds::foreign_vehicle_note(participant.foreign_vehicle_samples_dropped());
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  spdlog::info("scenario finished: {} steps in {:.3f} s wall ({:.0f} steps/s, {:.1f}x real time)", steps, wall_s,
               static_cast<double>(steps) / wall_s, spec.duration_s / wall_s);
  trace.finish();
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, finished);
  // Let the peers see the final state before the writers go away.
  dds_wait_for_acks(io.truth.handle(), DDS_SECS(2));
  dds_wait_for_acks(io.measured.handle(), DDS_SECS(2));
  if (io.samples) dds_wait_for_acks(io.samples->handle(), DDS_SECS(2));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-plant: 6-DoF quadrotor plant service (owns simulation time)", "trustfly-plant"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "plant");
  std::string trace_path;
  app.add_option("--trace", trace_path, "write the exact (hex-float) trace of the run to this file");
  double busy_wait_us = 0.0;
  app.add_option("--busy-wait-us", busy_wait_us,
                 "real time: sleep until this long before each tick, then spin on the clock (0: sleep only)")
      ->check(CLI::Range(0.0, 500.0))
      ->capture_default_str();
  std::vector<std::string> recorders;
  app.add_option("--wait-for-recorders", recorders,
                 "service names (e.g. logger) whose participants must read both state topics before state 0, "
                 "so a recording holds the run from its first step")
      ->delimiter(',');
  bool in_listeners = true;
  app.add_option("--answer-in-listener", in_listeners,
                 "lockstep: integrate and publish on Cyclone's receive thread when both inputs of a step are in "
                 "(one wake-up less per step); false: on the main thread")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  RealtimeOptions options;
  options.busy_wait = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double, std::micro>(busy_wait_us));
  tf::core::init_logging("plant", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("plant", [&] { return run(common, trace_path, options, recorders, in_listeners); });
}
