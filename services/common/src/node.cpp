#include "tf/service/node.hpp"

#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tf/dds/vehicle_scope.hpp"
#include "tf/service/listener_steps.hpp"

namespace tf::service {
namespace {

std::chrono::nanoseconds seconds_ns(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

void sleep_until(Node::Clock::time_point t, std::chrono::nanoseconds busy_wait) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>((t - busy_wait).time_since_epoch()).count();
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  // steady_clock is CLOCK_MONOTONIC on Linux/libstdc++.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !stop_requested()) {
  }
  while (busy_wait.count() > 0 && Node::Clock::now() < t) {
  }
}

}  // namespace

Node::Node(const CommonOptions& common, std::string name, bool answer_in_listener, const ParticipantFor& options,
           bool serve_scenario_vehicle)
    : common_(common),
      spec_(load_scenario_for(common)),
      seed_(run_seed(common, spec_)),
      in_listener_(answer_in_listener && common.mode != "realtime"),
      participant_(std::make_unique<dds::Participant>(options ? options(spec_, seed_) : participant_options(common))),
      heartbeat_(std::make_unique<Heartbeat>(*participant_, std::move(name), spec_.vehicle_id)) {
  // Other vehicles' samples never reach this service.
  if (serve_scenario_vehicle) participant_->serve_vehicle(spec_.vehicle_id);
}

Node::~Node() = default;

dds::QosOverrides Node::step_writer_qos(dds::QosOverrides qos) const {
  if (in_listener_) qos.max_blocking = dds::kNeverBlock;
  return qos;
}

std::chrono::nanoseconds Node::peer_timeout() const { return seconds_ns(spec_.peer_timeout_s); }
std::chrono::nanoseconds Node::silence_timeout() const { return seconds_ns(spec_.peer_timeout_s + 5.0); }

void Node::finished(const std::string& detail, const std::string& tail) {
  heartbeat_->set_state(trustfly_SERVICE_STATE_FINISHED,
                        detail + dds::foreign_vehicle_note(participant_->foreign_vehicle_samples_dropped()) + tail);
}

void Node::running(const std::string& detail) {
  heartbeat_->set_state(trustfly_SERVICE_STATE_RUNNING, detail.empty() ? common_.mode : detail);
}

dds::Waitset& Node::waitset() {
  if (!waitset_) {
    waitset_ = std::make_unique<dds::Waitset>(*participant_);
    for (const auto& input : inputs_) waitset_->attach(*input.reader);
  }
  return *waitset_;
}

void Node::run_steps(Steps steps, const std::function<void()>& start) {
  if (in_listener_) {
    run_in_listeners(steps, start);
  } else {
    if (start) start();
    run_on_main(steps);
  }
  waitset_.reset();  // before the readers go
}

void Node::run_on_main(Steps& steps) {
  dds::Waitset& inputs = waitset();
  steps.step(true);  // what came before
  while (!steps.done()) {
    if (stop_requested()) {
      if (!steps.stop_quietly) throw std::runtime_error("stopped by signal");
      stopped_ = true;
      return;
    }
    const bool input = inputs.wait(steps.wake_interval);
    if (steps.watch && !steps.watch(input)) continue;
    steps.step(true);
  }
}

void Node::run_in_listeners(Steps& steps, const std::function<void()>& start) {
  ListenerSteps::Loop loop;
  loop.step = steps.step;
  loop.done = steps.done;
  loop.keep_going = [&] {
    if (stop_requested()) {
      if (!steps.stop_quietly) throw std::runtime_error("stopped by signal");
      stopped_ = true;
      return false;
    }
    if (steps.watch) steps.watch(false);
    return true;
  };
  loop.wake_interval = std::chrono::duration_cast<std::chrono::milliseconds>(steps.wake_interval);
  ListenerSteps schedule(out_, silence_timeout(), std::move(loop));
  auto listen = [&](bool on) {
    for (auto& input : inputs_) {
      if (on) {
        input.listen([&schedule] { schedule.on_data(); });
      } else {
        input.listen({});  // waits for a running callback
      }
    }
  };
  schedule.run(
      [&] {
        if (start) start();  // before the listeners: nothing can step earlier
        listen(true);
      },
      [&] { listen(false); });
  if (out_.deferred() > 0) spdlog::info("{} writes waited for the main thread", out_.deferred());
}

void Node::wait_for_input(Clock::time_point until) {
  const auto now = Clock::now();
  if (now < until) waitset().wait(until - now);
}

void Node::run_ticks(std::chrono::nanoseconds busy_wait, const std::function<bool(Clock::time_point)>& tick) {
  const auto period = seconds_ns(spec_.control_period_s);
  auto tick_at = Clock::now();
  while (true) {
    if (stop_requested()) throw std::runtime_error("stopped by signal");
    const auto next_tick = tick_at + period;
    if (!tick(next_tick)) break;
    sleep_until(next_tick, busy_wait);
    const auto woke = Clock::now();
    ticks_.wakeup_jitter.add(std::chrono::duration<double>(woke - next_tick).count());
    if (woke - next_tick > period) {
      // Far behind (the process was stopped or starved): restart the schedule rather
      // than integrating a burst of steps to catch up.
      ++ticks_.overruns;
      tick_at = woke;
    } else {
      tick_at = next_tick;
    }
  }
  waitset_.reset();
}

void lock_memory() {
  // MCL_ONFAULT: lock pages as they are touched rather than populating every mapping now
  // (each thread's 8 MB stack would otherwise become resident). The loop's heap is fixed
  // before it starts, so after the first steps nothing faults.
  if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) {
    spdlog::warn("mlockall failed ({}): page faults may delay the real-time loop", std::strerror(errno));
    return;
  }
  constexpr std::size_t kStack_bytes = 256 * 1024;
  unsigned char stack[kStack_bytes];
  std::memset(stack, 0, sizeof stack);
  asm volatile("" : : "r"(stack) : "memory");  // keep the writes: the point is touching the pages
}

}  // namespace tf::service
