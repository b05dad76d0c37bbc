#pragma once
// The frame of every per-step service (plant, disturbance, controller, learner): its
// scenario, DDS participant and heartbeat, and how its steps are scheduled. A service
// supplies its role (which readers start a step, what one step takes, computes and
// writes, when the run is done, what counts as a silent peer); the node runs it:
//
//  - lockstep in listeners (the default of most services): the step runs in the readers'
//    data-available listeners, on Cyclone's receive thread, so an answer costs no thread
//    wake-up. Its writes then never block (dds::OrderedWrites: a write that would wait
//    for acknowledgements, which arrive on that very thread, is queued and sent by the
//    main thread), and the listeners only try the step mutex (service::ListenerSteps);
//  - lockstep or real time on the main thread: it sleeps on one waitset over the same
//    readers and runs the step after each wake-up;
//  - real time on the clock (the plant): run_ticks, one step per control period.
//
// Either way the main thread watches for the end, SIGINT/SIGTERM and the peer timeouts,
// and finish() drains the writers before the FINISHED heartbeat.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tf/dds/ordered_writes.hpp"
#include "tf/dds/waitset.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/latency_histogram.hpp"

namespace tf::service {

class Node {
 public:
  using Clock = std::chrono::steady_clock;
  /// The participant's options, when a service needs other than participant_options().
  using ParticipantFor = std::function<dds::ParticipantOptions(const sim::ScenarioSpec&, std::uint64_t seed)>;

  /// Loads the scenario (command-line overrides applied), joins the domain serving the
  /// scenario's vehicle only and starts the heartbeat of `name`. `answer_in_listener`: lockstep steps run in listeners
  /// (real time always runs on the main thread). `serve_scenario_vehicle` false: the
  /// participant is not scoped to the scenario's vehicle (a service serving several
  /// vehicles scopes each of its readers itself, e.g. the shared learner).
  Node(const CommonOptions& common, std::string name, bool answer_in_listener, const ParticipantFor& options = {},
       bool serve_scenario_vehicle = true);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Chooses the thread of the lockstep steps once the scenario is known; before any
  /// writer of the steps is created (their QoS depends on it).
  void set_in_listener(bool answer_in_listener) { in_listener_ = answer_in_listener && !realtime(); }

  const CommonOptions& common() const { return common_; }
  const sim::ScenarioSpec& spec() const { return spec_; }
  std::uint64_t seed() const { return seed_; }
  bool realtime() const { return common_.mode == "realtime"; }
  bool in_listener() const { return in_listener_; }
  const dds::Participant& participant() const { return *participant_; }
  Heartbeat& heartbeat() { return *heartbeat_; }

  /// The QoS of a per-step stream in this run's mode.
  dds::QosOverrides stream_qos() const { return service::stream_qos(common_, spec_); }
  /// `qos` for a writer the steps use: never blocking when they run in listeners.
  dds::QosOverrides step_writer_qos(dds::QosOverrides qos) const;
  /// The scenario's lockstep.peer_timeout_s, and the longer silence after which a
  /// running peer counts as gone.
  std::chrono::nanoseconds peer_timeout() const;
  std::chrono::nanoseconds silence_timeout() const;

  /// Heartbeat state changes; an empty detail says the mode.
  void ready(const std::string& detail) { heartbeat_->set_state(trustfly_SERVICE_STATE_READY, detail); }
  void running(const std::string& detail = "");
  void progress(std::uint64_t step, double sim_time_s) { heartbeat_->set_progress(step, sim_time_s); }

  /// A write of the step: queued behind earlier ones when it would block a listener.
  template <class T>
  void write(dds::Writer<T>& writer, const T& sample) {
    if (in_listener_) {
      out_.write(writer, sample);
    } else {
      writer.write(sample);
    }
  }
  /// A step's write is still queued: the step must not start the next one (a queued
  /// sample may point into the role's buffers).
  bool writes_pending() const { return out_.pending(); }
  std::uint64_t writes_deferred() const { return out_.deferred(); }

  /// A reader whose data starts a step. Call before run_steps.
  template <class T>
  void wake_on(dds::Reader<T>& reader) {
    inputs_.push_back({&reader, [&reader](std::function<void()> callback) {
                         reader.on_data_available(std::move(callback));
                       }});
  }

  struct Steps {
    /// Takes and answers what is available (`on_main`: on the main thread, which may
    /// wait; false in a listener, which must not).
    std::function<void(bool on_main)> step;
    /// True once the run's last step is answered.
    std::function<bool()> done;
    /// On the main thread after each wake-up; `input`: a reader has data (always false
    /// in listener mode). Throw to fail the run (a silent peer); return false to skip the
    /// step this time.
    std::function<bool(bool input)> watch;
    /// How long the main thread sleeps when nothing wakes it.
    std::chrono::nanoseconds wake_interval = std::chrono::milliseconds(100);
    /// A signal ends the run quietly (stopped() is then true) instead of failing it.
    bool stop_quietly = false;
  };
  /// Runs the steps until done (or stopped). `start` runs first, before any listener
  /// can step (e.g. publishing state 0).
  void run_steps(Steps steps, const std::function<void()>& start = {});
  /// A signal ended run_steps quietly.
  bool stopped() const { return stopped_; }

  /// How far behind the clock the ticks of run_ticks were.
  struct TickStats {
    std::uint64_t overruns = 0;          ///< ticks that started more than one period late
    sim::LatencyHistogram wakeup_jitter;  ///< tick lateness, s
  };
  /// Real time: calls tick(next_tick) once per control period, which publishes, gathers
  /// its inputs until next_tick at the latest (wait_for_input) and advances; it returns
  /// false when the run is over. The sleep to each tick ends `busy_wait` early and spins
  /// the rest: the kernel's wake-up latency then lands before the tick, not after it.
  /// A tick more than a period late restarts the schedule rather than catching up.
  void run_ticks(std::chrono::nanoseconds busy_wait, const std::function<bool(Clock::time_point next_tick)>& tick);
  const TickStats& tick_stats() const { return ticks_; }
  /// Sleeps until a reader given to wake_on has data, or `until`.
  void wait_for_input(Clock::time_point until);

  /// The end of the run: waits (at most 2 s each) until every reader acknowledged what
  /// `writers` wrote, then the FINISHED heartbeat with `detail` and, if any, how many
  /// samples of other vehicles were dropped.
  template <class... Writers>
  void finish(const std::string& detail, Writers&... writers) {
    drain(writers...);
    finished(detail);
  }
  /// The two halves of finish(): the FINISHED detail is `detail`, the note about other
  /// vehicles' samples, then `tail`.
  template <class... Writers>
  void drain(Writers&... writers) {
    (writers.wait_for_acks(std::chrono::seconds(2)), ...);
  }
  void finished(const std::string& detail, const std::string& tail = "");

 private:
  struct Input {
    const dds::EndpointBase* reader;
    std::function<void(std::function<void()>)> listen;
  };
  void run_on_main(Steps& steps);
  void run_in_listeners(Steps& steps, const std::function<void()>& start);
  dds::Waitset& waitset();

  CommonOptions common_;
  sim::ScenarioSpec spec_;
  std::uint64_t seed_;
  bool in_listener_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<Heartbeat> heartbeat_;
  dds::OrderedWrites out_;
  std::vector<Input> inputs_;
  std::unique_ptr<dds::Waitset> waitset_;
  bool stopped_ = false;
  TickStats ticks_;
};

/// Keeps every page the process touches resident, so the real-time loop takes no page
/// fault after its first steps, and touches the stack it will use. A failure (no
/// CAP_IPC_LOCK, a small RLIMIT_MEMLOCK) is a warning.
void lock_memory();

}  // namespace tf::service
