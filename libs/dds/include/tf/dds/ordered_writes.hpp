#pragma once
// Writes from a data-available listener, which runs on one of Cyclone's receive threads.
//
// A reliable write blocks while its writer holds more unacknowledged data than Cyclone's
// WHC high-water mark (Internal/Watermarks), until acknowledgements come in, for at most
// the QoS max_blocking. The acknowledgements arrive on the writer's participant's unicast
// socket, i.e. on the unicast receive thread ("recvUC"). With data by unicast (the
// built-in configuration: General/AllowMulticast spdp) that thread also delivers the
// listener's own input, so a listener that blocked in a write there would wait for
// itself until max_blocking (a fast replay into one controller did exactly that).
//
// So the writers a listener uses get max_blocking 0 (`kNeverBlock`) and go through an
// OrderedWrites: a write that would have blocked is not lost but queued, with every
// write after it, in order, and a thread that may wait (the service's main thread)
// sends them with flush(), retrying while the acknowledgements come in on the receive
// thread, which is free again. In a lockstep run with peers that keep up nothing is
// ever queued; deferred() counts what was.
//
// The queue holds shallow copies of the samples: whatever a sample points to (its
// sequences and strings) must stay unchanged until pending() is false. The services do
// not start their next step while a write is pending.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "tf/dds/endpoint.hpp"

namespace tf::dds {

/// max_blocking for writers used from a listener.
inline constexpr std::chrono::nanoseconds kNeverBlock{0};

class OrderedWrites {
 public:
  /// Writes now if nothing is queued and the writer need not wait; queues otherwise.
  /// Not thread-safe: callers serialise (the services hold their step mutex).
  template <class T>
  void write(Writer<T>& writer, const T& sample) {
    if (queue_.empty() && writer.try_write(sample)) return;
    queue_.push_back({[&writer, sample] { return writer.try_write(sample); }, writer.spec().name});
    ++deferred_;
  }

  bool pending() const { return !queue_.empty(); }
  /// Writes that had to wait for flush() since the start.
  std::uint64_t deferred() const { return deferred_; }

  /// Sends the queued writes in order, retrying every `retry` until each has gone out.
  /// Throws std::runtime_error naming the topic when one has not gone out within
  /// `timeout` (its readers did not acknowledge). Call only from a thread that is not a
  /// receive thread.
  void flush(std::chrono::nanoseconds timeout, std::chrono::microseconds retry = std::chrono::microseconds(200)) {
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    while (!queue_.empty()) {
      if (queue_.front().write()) {
        queue_.pop_front();
        continue;
      }
      if (std::chrono::steady_clock::now() > give_up)
        throw std::runtime_error("writing on topic '" + std::string(queue_.front().topic) +
                                 "': its readers did not acknowledge within " +
                                 std::to_string(std::chrono::duration<double>(timeout).count()) + " s");
      std::this_thread::sleep_for(retry);
    }
  }

 private:
  struct Queued {
    std::function<bool()> write;
    std::string_view topic;  // the topic table's static text
  };
  std::deque<Queued> queue_;
  std::uint64_t deferred_ = 0;
};

}  // namespace tf::dds
