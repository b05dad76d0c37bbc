#pragma once
// The DDS side of `trustfly replay`: one raw-CDR writer per selected channel with the QoS
// the recording names, fed in log-time order with the recorded source timestamps.
//
// Delivery: the writers keep all samples (history does not take part in QoS matching,
// and keep-last would let a slow reliable reader miss samples under --fast). A keep-all
// writer holds every sample until each reliable reader has acknowledged it, and a write
// blocks (up to ack_timeout_s) once the unacknowledged data reaches Cyclone's writer
// high-water mark: that bounded window is the flow control of --fast, so the file goes
// out as fast as the slowest reliable reader takes it and nothing is dropped. --batch N
// adds an explicit wait for every acknowledgement after each N messages (a smaller
// window, at ~100 ms per wait: Cyclone's readers acknowledge on the writer's heartbeat).
// At the end (and on a stop, briefly) the player waits for the last acknowledgements.
//
// Acknowledged means in the reader's history, not processed: a keep-last subscriber
// that takes slower than the file goes out still loses samples. --pace-topic T paces by
// the subscriber's own progress instead: a message stamped with step s goes out only
// once T (the subscriber's per-step output, e.g. the learner's residual or the
// controller's command) has delivered step s - pace_lag. With lag 1 one step is in
// flight at a time, so even a keep-last-1 reader sees every step.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "replay_plan.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dds/raw.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::cli {

struct PlayerOptions {
  double rate = 1.0;            ///< playback speed, x recorded time (ignored with fast)
  bool fast = false;            ///< as fast as reliable delivery allows
  bool loop = false;            ///< start over at the end until stopped
  double start_offset_s = 0.0;  ///< skip this much log time from the file's first message
  std::uint32_t wait_for_readers = 1;  ///< readers each topic should have before starting
  double wait_timeout_s = 10.0;        ///< how long to wait for them
  std::uint32_t batch = 0;             ///< fast: messages between explicit acknowledgement waits (0: none)
  double ack_timeout_s = 30.0;         ///< longest wait for acknowledgements (or a blocked write, or pacing)
  std::string pace_topic;              ///< pace by this topic's step stamps ("" : no pacing)
  std::uint32_t pace_lag = 1;          ///< steps the replay may run ahead of the pace topic
  /// Only these vehicles' samples (by each sample's vehicle_id key); empty: every vehicle.
  std::vector<std::uint32_t> vehicles;
  /// Throws std::invalid_argument naming the option and the accepted range.
  void validate() const;
};

struct TopicResult {
  std::string topic;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint32_t readers = 0;  ///< matched when the replay started
};

struct ReplayResult {
  std::vector<TopicResult> topics;   ///< in plan order
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  /// Samples of the selected topics left out by --vehicle (other vehicles'), over the loops.
  std::uint64_t other_vehicles_skipped = 0;
  double wall_s = 0.0;               ///< first write to the last acknowledgement
  double log_span_s = 0.0;           ///< log time covered, summed over the loops
  std::uint32_t loops = 0;           ///< complete passes over the file
  bool stopped = false;              ///< ended by the stop request
};

class Player {
 public:
  Player(const dds::Participant& participant, const ReplayPlan& plan, const PlayerOptions& options);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  /// Waits (up to wait_timeout_s) until every topic with messages to send has
  /// wait_for_readers matched readers; returns the topics that have fewer.
  std::vector<std::string> wait_for_readers(const std::function<bool()>& stop_requested);

  /// Publishes the file's selected messages; returns early (stopped = true) when
  /// stop_requested() turns true. Throws std::runtime_error naming the topic when a
  /// write or the acknowledgements time out, or a message is not XCDR1 (PLAIN_CDR) data.
  ReplayResult run(const mcap::Reader& reader, const std::function<bool()>& stop_requested);

 private:
  struct Slot;
  Slot* slot_of(std::uint16_t channel_id) const { return by_channel_[channel_id]; }
  /// True when every reliable reader of `slots` acknowledged all; false on a stop request
  /// or (unless throw_on_timeout) after timeout_s.
  bool wait_for_acks(const std::vector<Slot*>& slots, double timeout_s, bool throw_on_timeout,
                     const std::function<bool()>& stop_requested);

  /// Blocks until the pace topic has delivered `step` (or a later one) in this pass.
  /// False on a stop request; throws after ack_timeout_s.
  bool wait_for_pace(std::uint64_t step, const std::function<bool()>& stop_requested);

  const ReplayPlan& plan_;
  PlayerOptions options_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<Slot*> by_channel_;  ///< channel id -> slot (nullptr: not replayed)
  std::unique_ptr<dds::RawReader> pace_reader_;
  std::optional<std::uint64_t> paced_step_;  ///< newest step seen on the pace topic this pass
};

}  // namespace tf::cli
