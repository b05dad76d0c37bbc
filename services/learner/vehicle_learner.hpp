#pragma once
// One vehicle's learner inside trustfly-learner: its scenario and seed, its ESN (reservoir,
// training window, readout), its readers and writers, the pairing of its states with
// their commands, its input checks, counters and heartbeat. A process runs one of these
// (the default, one learner per vehicle) or several (--vehicles: one process serving a
// fleet's vehicles, docs/fleets.md); nothing is shared between two of them but the
// participant and the thread that steps them, so each vehicle's readouts are exactly
// what its own learner would publish.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "endpoints.hpp"
#include "input_checks.hpp"
#include "pairing.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/esn/learner.hpp"
#include "tf/service/node.hpp"

namespace tf::learner {

/// The vehicle filters of one vehicle's readers on an unscoped participant (the same
/// check as a scoped participant's, tf/dds/vehicle_scope.hpp): Cyclone keeps their
/// addresses, so they live on the heap for as long as the readers.
struct VehicleFilters {
  explicit VehicleFilters(std::uint32_t vehicle_id);
  std::uint64_t foreign_dropped() const { return scope->foreign_dropped.load(std::memory_order_relaxed); }
  std::shared_ptr<dds::VehicleScope> scope;
  dds::ScopedFilter states, commands;
  dds_topic_filter state_filter{}, command_filter{};
};

class VehicleLearner {
 public:
  using Clock = std::chrono::steady_clock;

  struct Setup {
    sim::ScenarioSpec spec;  ///< this vehicle's scenario (its vehicle_id, offset)
    std::uint64_t seed = 0;  ///< the run seed (the reservoir's is learner_seed(seed))
    /// This vehicle's heartbeat (the node's for a one-vehicle learner).
    service::Heartbeat* heartbeat = nullptr;
    /// Heads the heartbeat's detail: the mode, and which vehicles the process serves.
    std::string mode_detail;
    /// After "scenario ended" in the FINISHED detail: "; vehicle 2 of 1,2,3" when the
    /// process serves several, else empty.
    std::string finished_note;
    /// Scope the readers with own filters (the participant serves several vehicles).
    bool own_filters = false;
    std::uint64_t snapshot_interval = 1;
  };

  VehicleLearner(service::Node& node, Setup setup);

  std::uint32_t vehicle_id() const { return spec_.vehicle_id; }
  LearnerEndpoints& endpoints() { return io_; }
  service::Heartbeat& heartbeat() { return *setup_.heartbeat; }
  const std::string& mode_detail() const { return setup_.mode_detail; }
  /// The start-up log line.
  void log_start(const std::string& mode, std::uint32_t domain_id) const;

  /// Learns from every state whose command is in (or given up on in real time), publishes;
  /// stops at a write still queued (node.writes_pending()).
  void step();
  bool finished() const { return finished_; }
  /// Throws when this vehicle's peers went silent (see the main loop's watch).
  void watch();

  /// Waits (at most 2 s per writer) until the readers acknowledged what it published.
  void drain_writers();
  /// The FINISHED heartbeat (with the count of other vehicles' samples its readers
  /// dropped) and the last log line.
  void finish(bool stopped, std::uint64_t writes_deferred);

 private:
  void drain();
  bool learn(const StatePairing::Pair& pair);

  service::Node& node_;
  Setup setup_;
  const sim::ScenarioSpec& spec_;
  sim::LearningControllerParams params_;
  esn::Learner learner_;
  dynamics::Mixer mixer_;
  std::unique_ptr<VehicleFilters> filters_;  // before io_: its readers hold the addresses
  LearnerEndpoints io_;
  std::chrono::nanoseconds command_patience_;
  StatePairing pairing_;
  InputChecks checks_;
  std::uint64_t processed_ = 0, trained_ = 0, inexact_ = 0, published_ = 0;
  std::uint64_t published_version_ = 0;  // newest readout version on the wire
  double last_step_time_s_ = 0.0;        // duration of the step that trained it
  bool running_ = false, finished_ = false;
  Clock::time_point last_input_ = Clock::now(), front_since_ = last_input_;
  std::uint64_t front_step_ = ~std::uint64_t{0};
};

}  // namespace tf::learner
