#include "tf/service/listener_steps.hpp"

#include <utility>

namespace tf::service {

ListenerSteps::ListenerSteps(dds::OrderedWrites& out, std::chrono::nanoseconds flush_timeout, Loop loop)
    : out_(out), flush_timeout_(flush_timeout), loop_(std::move(loop)) {}

void ListenerSteps::guarded_step(bool on_main) {
  if (failure_ || loop_.done()) return;
  try {
    if (out_.pending()) {
      if (!on_main) return;  // a receive thread must not wait for acknowledgements
      out_.flush(flush_timeout_);
    }
    loop_.step(on_main);
  } catch (...) {
    failure_ = std::current_exception();
  }
  if (!on_main && (failure_ || loop_.done() || out_.pending())) wake_.notify_all();
}

void ListenerSteps::on_data() {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (lock.owns_lock()) {
    guarded_step(false);
    return;
  }
  pending_.store(true);
  wake_.notify_all();
}

void ListenerSteps::run(const std::function<void()>& start, const std::function<void()>& detach) {
  {
    std::unique_lock lock(mutex_);
    try {
      if (start) start();
    } catch (...) {
      failure_ = std::current_exception();
    }
    guarded_step(true);  // what came before the listeners
    while (!failure_ && !loop_.done()) {
      wake_.wait_for(lock, loop_.wake_interval,
                     [&] { return pending_.load() || failure_ || loop_.done() || out_.pending(); });
      pending_.store(false);
      guarded_step(true);  // what a listener left: a busy mutex, queued writes, a missed trigger
      if (failure_ || loop_.done()) break;
      try {
        if (!loop_.keep_going()) break;
      } catch (...) {
        failure_ = std::current_exception();
      }
    }
  }
  if (detach) detach();
  if (failure_) std::rethrow_exception(failure_);
  out_.flush(flush_timeout_);
}

}  // namespace tf::service
