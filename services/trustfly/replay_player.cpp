#include "replay_player.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "tf/dds/cdr_peek.hpp"
#include "tf/dds/raw.hpp"
#include "tf/mcap/log_time_order.hpp"

namespace tf::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStopCheck = std::chrono::milliseconds(50);  // how often blocking waits look at the stop request

std::chrono::nanoseconds seconds_ns(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

void require_range(bool ok, const std::string& field, const std::string& expected, double got) {
  if (!ok) throw std::invalid_argument("replay option " + field + ": expected " + expected + ", got " + std::to_string(got));
}

/// The first two bytes of the encapsulation header: 0x0000 CDR_BE or 0x0001 CDR_LE, the
/// XCDR1 (PLAIN_CDR) that Cyclone writes for trustfly's @final types.
bool is_plain_cdr(std::span<const std::byte> cdr) {
  return cdr.size() >= 4 && cdr[0] == std::byte{0} && (cdr[1] == std::byte{0} || cdr[1] == std::byte{1});
}

/// The `step` of the stamp every trustfly type starts with (idl/trustfly.idl: uint32
/// vehicle_id, then uint64 step at payload offset 8), in the sample's byte order.
std::optional<std::uint64_t> stamp_step(std::span<const std::byte> cdr) {
  constexpr std::size_t kAt = 4 + 8;
  if (cdr.size() < kAt + 8) return std::nullopt;
  const bool little_endian = cdr[1] == std::byte{1};
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(cdr[kAt + i]) << (8 * (little_endian ? i : 7 - i));
  return v;
}

// --pace-topic: messages go out in step order (within a look-ahead window), not in log
// time order. A logger whose readers matched a lockstep run late receives each stream's
// first steps as one burst of transient-local history, so its log times can put state
// k+1, even k+50, before command k; pacing in log-time order would then wait for an
// output that needs a message still behind it. Within a topic, steps and log times
// increase together, so each topic keeps its recorded order.
class StepOrderedSource {
 public:
  StepOrderedSource(mcap::LogTimeOrder& order, std::size_t window) : order_(order), window_(window) {}

  std::optional<mcap::MessageView> next() {
    while (held_.size() < window_ && !exhausted_) {
      const std::optional<mcap::MessageView> m = order_.next();
      if (!m) {
        exhausted_ = true;
        break;
      }
      Held h{*m, std::vector<std::byte>(m->data.begin(), m->data.end())};
      const std::uint64_t step = stamp_step(m->data).value_or(0);
      held_.emplace(std::make_pair(step, arrival_++), std::move(h));
    }
    if (held_.empty()) return std::nullopt;
    auto first = held_.begin();
    current_ = std::move(first->second);
    held_.erase(first);
    current_.view.data = current_.bytes;
    return current_.view;
  }
  void rewind() {
    order_.rewind();
    held_.clear();
    exhausted_ = false;
  }

 private:
  struct Held {
    mcap::MessageView view;
    std::vector<std::byte> bytes;
  };
  mcap::LogTimeOrder& order_;
  std::size_t window_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, Held> held_;  // (step, arrival) -> message
  std::uint64_t arrival_ = 0;
  bool exhausted_ = false;
  Held current_;
};
constexpr std::size_t kPaceLookAhead = 16384;  // messages; a start-up burst is a few hundred

}  // namespace

void PlayerOptions::validate() const {
  require_range(rate > 0.0 && rate <= 1e6, "--rate", "a speed factor in (0, 1e6]", rate);
  require_range(start_offset_s >= 0.0 && start_offset_s <= 1e9, "--start-offset", "0 .. 1e9 s", start_offset_s);
  require_range(wait_for_readers <= 1000, "--wait-for-readers", "0 .. 1000 readers", wait_for_readers);
  require_range(wait_timeout_s >= 0.0 && wait_timeout_s <= 3600.0, "--wait-timeout", "0 .. 3600 s", wait_timeout_s);
  require_range(batch <= 1'000'000, "--batch", "0 .. 1000000 messages", batch);
  require_range(ack_timeout_s > 0.0 && ack_timeout_s <= 3600.0, "--ack-timeout", "(0, 3600] s", ack_timeout_s);
  require_range(pace_lag <= 1'000'000, "--pace-lag", "0 .. 1000000 steps", pace_lag);
}

struct Player::Slot {
  Slot(const dds::Participant& participant, const ReplayChannel& c, const dds::QosOverrides& overrides)
      : spec(offered(c.spec)), writer(participant, spec, overrides), result{c.topic, 0, 0, 0},
        has_messages(c.messages_in_file > 0) {}
  /// The recorded QoS, offered as transient-local: that offer matches readers asking for
  /// volatile and for transient-local alike (lockstep services may ask for the latter on
  /// the volatile table topics, to catch up when they match late), and a volatile reader
  /// gets no history from it. The recording cannot say which durability its writers
  /// actually offered, only the table's.
  static dds::TopicSpec offered(dds::TopicSpec s) {
    s.durability = dds::Durability::kTransientLocal;
    return s;
  }
  dds::TopicSpec spec;  // the writer keeps a pointer to it: declared first, destroyed last
  dds::RawWriter writer;
  TopicResult result;
  bool has_messages;
  bool written_since_ack = false;

  std::uint32_t matched_readers() const {
    dds_publication_matched_status_t s{};
    dds::check(dds_get_publication_matched_status(writer.handle(), &s), "reading the matched status of " + result.topic);
    return s.current_count;
  }
};

Player::Player(const dds::Participant& participant, const ReplayPlan& plan, const PlayerOptions& options)
    : plan_(plan), options_(options), by_channel_(std::numeric_limits<std::uint16_t>::max() + 1u, nullptr) {
  options_.validate();
  dds::QosOverrides overrides;
  overrides.history_depth = 0;  // keep all (see the header); the recorded depth stays in the metadata
  overrides.max_blocking = seconds_ns(options_.ack_timeout_s);
  for (const auto& c : plan.channels) {
    slots_.push_back(std::make_unique<Slot>(participant, c, overrides));
    by_channel_[c.channel_id] = slots_.back().get();
  }
  if (!options_.pace_topic.empty()) {
    const dds::TopicSpec* row = dds::find_topic_by_name(options_.pace_topic);
    if (row == nullptr)
      throw std::invalid_argument("--pace-topic '" + options_.pace_topic + "' is not a trustfly topic (`trustfly topics`)");
    for (const auto& c : plan.channels)
      if (c.topic == options_.pace_topic)
        throw std::invalid_argument("--pace-topic '" + options_.pace_topic +
                                    "' is also in the replay (it must be the subscriber's output); leave it out with --topics");
    dds::QosOverrides keep_all;
    keep_all.history_depth = 0;
    keep_all.deadline = std::chrono::nanoseconds(0);
    pace_reader_ = std::make_unique<dds::RawReader>(participant, *row, keep_all);
  }
}

Player::~Player() = default;

std::vector<std::string> Player::wait_for_readers(const std::function<bool()>& stop_requested) {
  const auto give_up = Clock::now() + seconds_ns(options_.wait_timeout_s);
  std::vector<std::string> short_of_readers;
  for (auto& s : slots_) {
    if (!s->has_messages || options_.wait_for_readers == 0) continue;
    while (s->matched_readers() < options_.wait_for_readers && Clock::now() < give_up && !stop_requested()) {
      const auto left = std::min<Clock::duration>(give_up - Clock::now(), kStopCheck);
      s->writer.wait_for_readers(options_.wait_for_readers, std::max<Clock::duration>(left, Clock::duration::zero()));
    }
  }
  if (pace_reader_) {
    while (pace_reader_->matched_status().current_count == 0 && Clock::now() < give_up && !stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (pace_reader_->matched_status().current_count == 0) short_of_readers.push_back(options_.pace_topic + " (no writer to pace by)");
  }
  for (auto& s : slots_) {
    s->result.readers = s->matched_readers();
    if (s->has_messages && s->result.readers < options_.wait_for_readers) short_of_readers.push_back(s->result.topic);
  }
  return short_of_readers;
}

bool Player::wait_for_acks(const std::vector<Slot*>& slots, double timeout_s, bool throw_on_timeout,
                           const std::function<bool()>& stop_requested) {
  const auto give_up = Clock::now() + seconds_ns(timeout_s);
  for (Slot* s : slots) {
    while (true) {
      const auto slice = std::min<Clock::duration>(give_up - Clock::now(), kStopCheck);
      const dds_return_t rc = dds_wait_for_acks(s->writer.handle(), std::max<std::int64_t>(slice.count(), 0));
      if (rc == DDS_RETCODE_OK) break;
      if (rc != DDS_RETCODE_TIMEOUT) dds::check(rc, "waiting for acknowledgements on '" + s->result.topic + "'");
      if (stop_requested()) return false;
      if (Clock::now() < give_up) continue;
      if (!throw_on_timeout) return false;
      throw std::runtime_error("topic '" + s->result.topic + "': the matched readers did not acknowledge within " +
                                 std::to_string(timeout_s) + " s (--ack-timeout); a reader is not keeping up or hung");
    }
    s->written_since_ack = false;
  }
  return true;
}

bool Player::wait_for_pace(std::uint64_t step, const std::function<bool()>& stop_requested) {
  const auto give_up = Clock::now() + seconds_ns(options_.ack_timeout_s);
  while (true) {
    pace_reader_->take_each([&](const dds::RawSample& s) {
      if (const auto k = stamp_step(s.cdr); k && (!paced_step_ || *k > *paced_step_)) paced_step_ = k;
    });
    if (paced_step_ && *paced_step_ >= step) return true;
    if (stop_requested()) return false;
    if (Clock::now() >= give_up)
      throw std::runtime_error("--pace-topic '" + options_.pace_topic + "': no sample of step " + std::to_string(step) +
                               " within " + std::to_string(options_.ack_timeout_s) + " s (newest: " +
                               (paced_step_ ? std::to_string(*paced_step_) : std::string("none")) +
                               "); is the subscriber running?");
    pace_reader_->wait(kStopCheck);
  }
}

ReplayResult Player::run(const mcap::Reader& reader, const std::function<bool()>& stop_requested) {
  ReplayResult out;
  const auto offset_ns = static_cast<std::uint64_t>(options_.start_offset_s * 1e9);
  std::uint64_t first_log_ns = plan_.log_start_ns;
  if (!reader.summary().statistics) {  // no Statistics record: the first chunk's start
    first_log_ns = std::numeric_limits<std::uint64_t>::max();
    for (const auto& ci : reader.summary().chunk_indexes) first_log_ns = std::min(first_log_ns, ci.message_start_time_ns);
  }
  mcap::LogTimeOrder order(reader, first_log_ns + offset_ns);
  StepOrderedSource by_step(order, kPaceLookAhead);
  const bool step_order = pace_reader_ != nullptr;
  std::vector<Slot*> pending;  // written since the last acknowledgement wait

  // Loop n republishes with the source timestamps shifted by n x (the first pass's span
  // + 1 ns), so readers ordering by source timestamp take every pass as newer.
  std::uint64_t publish_min = std::numeric_limits<std::uint64_t>::max(), publish_max = 0, shift_ns = 0;
  std::uint32_t batch_count = 0;
  std::uint64_t sent_this_pass = 0;
  bool pass_started = false;
  std::uint64_t pass_first_log_ns = 0;
  std::uint64_t pass_last_log_ns = 0;
  std::uint64_t pass_min_log_ns = std::numeric_limits<std::uint64_t>::max();
  Clock::time_point pass_wall_start;
  std::optional<Clock::time_point> first_write;

  while (true) {
    if (stop_requested()) {
      out.stopped = true;
      break;
    }
    const std::optional<mcap::MessageView> m = step_order ? by_step.next() : order.next();
    if (!m) {
      // (Span by the extremes: in step order, log times need not increase.)
      if (pass_last_log_ns > pass_min_log_ns) out.log_span_s += static_cast<double>(pass_last_log_ns - pass_min_log_ns) * 1e-9;
      if (sent_this_pass > 0) ++out.loops;
      if (!options_.loop || sent_this_pass == 0) break;
      if (step_order) {
        by_step.rewind();
      } else {
        order.rewind();
      }
      shift_ns += publish_max - publish_min + 1;
      sent_this_pass = 0;
      pass_started = false;
      pass_min_log_ns = std::numeric_limits<std::uint64_t>::max();
      pass_last_log_ns = 0;
      continue;
    }
    Slot* slot = slot_of(m->channel_id);
    if (slot == nullptr) continue;  // filtered out by --topics
    if (!options_.vehicles.empty()) {  // --vehicle: by the sample's key, before any pacing
      const auto stamp = dds::peek_stamp(m->data);
      if (!stamp || std::find(options_.vehicles.begin(), options_.vehicles.end(), stamp->vehicle_id) ==
                        options_.vehicles.end()) {
        ++out.other_vehicles_skipped;
        continue;
      }
    }
    if (!pass_started) {
      pass_started = true;
      pass_first_log_ns = m->log_time_ns;
      pass_wall_start = Clock::now();
      paced_step_.reset();  // each pass starts again at step 0
    }
    pass_last_log_ns = std::max(pass_last_log_ns, m->log_time_ns);
    pass_min_log_ns = std::min(pass_min_log_ns, m->log_time_ns);
    if (!options_.fast) {
      // Due at the recorded distance from the pass's first message, scaled by --rate.
      const std::uint64_t since_ns = m->log_time_ns > pass_first_log_ns ? m->log_time_ns - pass_first_log_ns : 0;
      const auto due = pass_wall_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                             static_cast<double>(since_ns) * 1e-9 / options_.rate));
      while (Clock::now() < due && !stop_requested()) std::this_thread::sleep_until(std::min(due, Clock::now() + kStopCheck));
      if (stop_requested()) {
        out.stopped = true;
        break;
      }
    }
    if (pace_reader_ && slot->spec.id != "heartbeat") {  // heartbeats carry progress, not a step
      const auto step = stamp_step(m->data);
      if (step && *step >= options_.pace_lag && !wait_for_pace(*step - options_.pace_lag, stop_requested)) {
        out.stopped = true;
        break;
      }
    }
    if (!is_plain_cdr(m->data))
      throw std::runtime_error("topic '" + slot->result.topic + "': message " + std::to_string(m->sequence) +
                               " (log time " + std::to_string(m->log_time_ns) + " ns) is not XCDR1 data (" +
                               std::to_string(m->data.size()) + " bytes, header must be 00 00 or 00 01)");
    if (out.loops == 0) {
      publish_min = std::min(publish_min, m->publish_time_ns);
      publish_max = std::max(publish_max, m->publish_time_ns);
    }
    const std::uint64_t publish_ns = m->publish_time_ns + shift_ns;
    if (publish_ns > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      throw std::runtime_error("topic '" + slot->result.topic + "': publish time " + std::to_string(publish_ns) +
                               " ns does not fit a DDS timestamp");
    if (!first_write) first_write = Clock::now();
    slot->writer.write(m->data, static_cast<std::int64_t>(publish_ns));
    ++slot->result.messages;
    slot->result.bytes += m->data.size();
    ++sent_this_pass;
    if (!slot->written_since_ack) {
      slot->written_since_ack = true;
      pending.push_back(slot);
    }
    if (options_.fast && options_.batch > 0 && ++batch_count >= options_.batch) {
      wait_for_acks(pending, options_.ack_timeout_s, true, stop_requested);
      pending.clear();
      batch_count = 0;
    }
  }
  // Deliver what was written before the writers go away (at most 2 s when stopping).
  std::vector<Slot*> all;
  for (auto& s : slots_) all.push_back(s.get());
  if (out.stopped) {
    wait_for_acks(all, std::min(2.0, options_.ack_timeout_s), false, [] { return false; });
  } else {
    wait_for_acks(all, options_.ack_timeout_s, true, stop_requested);
  }
  const auto end = Clock::now();
  out.wall_s = first_write ? std::chrono::duration<double>(end - *first_write).count() : 0.0;
  for (const auto& s : slots_) {
    out.topics.push_back(s->result);
    out.messages += s->result.messages;
    out.bytes += s->result.bytes;
  }
  return out;
}

}  // namespace tf::cli
