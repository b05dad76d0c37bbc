#pragma once
// One thread sleeping until any of several readers has data (or another thread wakes it),
// instead of polling each reader in turn.
#include <chrono>
#include <vector>

#include "tf/dds/endpoint.hpp"
#include "tf/dds/entity.hpp"
#include "tf/dds/participant.hpp"

namespace tf::dds {

class Waitset {
 public:
  explicit Waitset(const Participant& participant);
  ~Waitset();
  Waitset(const Waitset&) = delete;
  Waitset& operator=(const Waitset&) = delete;

  /// Wakes wait() whenever `reader` holds a sample (read or not). The reader must
  /// outlive this waitset.
  void attach(const EndpointBase& reader);
  /// Adds a guard condition: wake() from any thread ends the current or next wait().
  void attach_guard();
  void wake();

  /// Sleeps until a reader has data, wake() was called or `timeout` passed; true
  /// unless it timed out.
  bool wait(std::chrono::nanoseconds timeout);

 private:
  dds_entity_t participant_;
  Entity waitset_;
  std::vector<Entity> conditions_;
  Entity guard_;
};

}  // namespace tf::dds
