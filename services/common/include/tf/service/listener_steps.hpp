#pragma once
// The lockstep schedule of a service that does its step in DDS data-available listeners,
// on Cyclone's receive thread, instead of waking its main thread for every sample (the
// plant, the disturbance service, the controller and the learner; docs/topics.md,
// "Lockstep throughput").
//
// A listener only *tries* the step mutex: its holder may be the main thread waiting in
// OrderedWrites::flush for acknowledgements that this very receive thread processes. When
// the mutex is taken, or a write is queued, the listener leaves the step to the main
// thread, which wakes on a condition variable (a wake-up lost to the race between its
// predicate and its wait costs at most one wake interval). The main thread also sends the
// queued writes, and after each wake-up asks the service whether to go on (signals, peer
// timeouts).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>

#include "tf/dds/ordered_writes.hpp"

namespace tf::service {

class ListenerSteps {
 public:
  struct Loop {
    /// Takes and answers what is available, the step mutex held. `on_main`: called by the
    /// main thread (which may wait); false on a receive thread (which must not). It need
    /// not check for queued writes first: ListenerSteps does.
    std::function<void(bool on_main)> step;
    /// True once the run's last step is answered.
    std::function<bool()> done;
    /// On the main thread after a wake-up that did not end the run: throw to fail the run
    /// (a peer timeout, a signal), return false to end it quietly.
    std::function<bool()> keep_going;
    /// How long the main thread sleeps when nothing wakes it.
    std::chrono::milliseconds wake_interval{100};
  };

  ListenerSteps(dds::OrderedWrites& out, std::chrono::nanoseconds flush_timeout, Loop loop);

  /// For Reader::on_data_available: steps now if the mutex is free, or hands over.
  void on_data();

  /// The main thread's part, until the run is done. `start` runs first with the mutex
  /// held (publish state 0, attach the listeners); `detach` after it is released (remove
  /// the listeners: that waits for a running callback). Then the run's failure is
  /// rethrown, or the last queued writes are sent.
  void run(const std::function<void()>& start, const std::function<void()>& detach);

 private:
  void guarded_step(bool on_main);  // with mutex_ held

  dds::OrderedWrites& out_;
  std::chrono::nanoseconds flush_timeout_;
  Loop loop_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::exception_ptr failure_;
  std::atomic<bool> pending_{false};  // a listener found the mutex taken
};

}  // namespace tf::service
