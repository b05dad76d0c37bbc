#include "recorder.hpp"

#include <set>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tf/core/wall_clock.hpp"
#include "tf/dds/qos.hpp"
#include "tf/service/mcap_channels.hpp"
#include "tf/service/service_runtime.hpp"

namespace tf::logger {
namespace {

/// Keep every sample, request no deadline (a slow topic is not an error for a
/// recorder); reliability, durability and liveliness stay as the table says, so the
/// logger matches every writer that follows the table.
dds::QosOverrides recording_qos() {
  dds::QosOverrides o;
  o.history_depth = 0;
  o.deadline = std::chrono::nanoseconds(0);
  return o;
}

}  // namespace

void RecorderOptions::validate() const {
  if (out.empty()) throw std::invalid_argument("RecorderOptions.out: expected an output file path");
  if (!(flush_interval_s > 0.0 && flush_interval_s <= 3600.0))
    throw std::invalid_argument("RecorderOptions.flush_interval_s: expected (0, 3600] s, got " +
                                std::to_string(flush_interval_s));
  if (topics.empty()) throw std::invalid_argument("RecorderOptions.topics: expected at least one topic");
  mcap::WriterOptions w;
  w.chunk_size_bytes = chunk_size_bytes;
  w.validate();
}

bool is_per_step_topic(const dds::TopicSpec& spec) {
  static const std::set<std::string_view> kPerStep{"state_true",         "state_measured",    "actuator_command",
                                                   "disturbance_wrench", "residual_estimate", "controller_status",
                                                   "sensor_samples",     "state_estimated"};
  return kPerStep.count(spec.id) > 0;
}

struct Recorder::Topic {
  Topic(const dds::Participant& p, const dds::TopicSpec& s, const dds::QosOverrides& qos)
      : spec(&s), reader(p, s, qos) {}
  const dds::TopicSpec* spec;
  dds::RawReader reader;
  std::uint16_t channel_id = 0;
  bool per_step = false;
  bool heartbeat = false;
  TopicCounters counters;
  struct WriterTrack {
    std::uint64_t last_step = 0;
    std::uint64_t heard_at = 0;  ///< samples of this topic before its newest one
  };
  std::map<dds_instance_handle_t, WriterTrack> writers;  // at most kMaxTrackedWriters
};

Recorder::Recorder(const dds::Participant& participant, RecorderOptions options)
    : options_((options.validate(), std::move(options))),
      participant_(participant),
      writer_(options_.out, [&] {
        mcap::WriterOptions w;
        w.chunk_size_bytes = options_.chunk_size_bytes;
        w.library = "trustfly-logger";
        return w;
      }()),
      waitset_(participant) {
  // Schemas and channels exactly as every trustfly log writer registers them.
  service::TopicChannels channels(writer_);
  for (const auto& [name, metadata] : options_.metadata) writer_.write_metadata(name, metadata);
  for (const dds::TopicSpec* spec : options_.topics) {
    dds::QosOverrides qos = recording_qos();
    if (options_.lockstep && is_per_step_topic(*spec)) qos.late_joiner_depth = service::kLockstepLateJoinerDepth;
    auto topic = std::make_unique<Topic>(participant, *spec, qos);
    topic->channel_id = channels.channel(*spec);
    topic->per_step = is_per_step_topic(*spec);
    topic->heartbeat = spec->id == "heartbeat";
    waitset_.attach(topic->reader);
    topics_.push_back(std::move(topic));
  }
}

Recorder::~Recorder() = default;

void Recorder::track_step(Topic& t, dds_instance_handle_t writer, std::uint64_t step) {
  auto it = t.writers.find(writer);
  if (it == t.writers.end()) {
    if (t.writers.size() >= kMaxTrackedWriters) {
      // Forget the writer heard least recently (one linear pass, only when a new writer
      // appears with the map full).
      auto oldest = t.writers.begin();
      for (auto w = t.writers.begin(); w != t.writers.end(); ++w)
        if (w->second.heard_at < oldest->second.heard_at) oldest = w;
      t.writers.erase(oldest);
      ++t.counters.writers_forgotten;
    }
    t.writers.emplace(writer, Topic::WriterTrack{step, t.counters.samples});
    ++t.counters.writers_seen;
    return;
  }
  Topic::WriterTrack& w = it->second;
  if (step > w.last_step + 1) {
    ++t.counters.gaps;
    t.counters.missing_steps += step - w.last_step - 1;
    spdlog::warn("{}: gap after step {}: next sample from that writer is step {} ({} missing)", t.spec->name,
                 w.last_step, step, step - w.last_step - 1);
  }
  w.last_step = step;
  w.heard_at = t.counters.samples;
}

std::size_t Recorder::drain(Topic& t) {
  std::size_t taken = 0;
  while (true) {
    const std::size_t n = t.reader.take_each([&](const dds::RawSample& s) {
      // Read per sample, after the take: a clock read before it can precede the arrival.
      const std::int64_t receive_ns = core::wall_time_ns();
      writer_.write_message(t.channel_id, static_cast<std::uint64_t>(receive_ns),
                            static_cast<std::uint64_t>(s.source_timestamp_ns < 0 ? 0 : s.source_timestamp_ns), s.cdr);
      ++t.counters.samples;
      t.counters.bytes += s.cdr.size();
      if (t.per_step) {
        if (const auto stamp = dds::peek_stamp(s.cdr)) track_step(t, s.publication_handle, stamp->step);
      }
      if (t.heartbeat && options_.on_heartbeat) {
        if (const auto beat = dds::peek_heartbeat(s.cdr)) options_.on_heartbeat(*beat);
      }
    });
    taken += n;
    if (n == 0) break;
  }
  return taken;
}

std::size_t Recorder::poll(std::chrono::nanoseconds timeout) {
  if (finished_) throw std::logic_error("Recorder::poll after finish()");
  waitset_.wait(timeout);
  std::size_t taken = 0;
  for (auto& t : topics_) taken += drain(*t);
  total_samples_ += taken;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= options_.flush_interval_s) {
    writer_.flush();
    last_flush_ = now;
  }
  return taken;
}

void Recorder::finish() {
  if (finished_) return;
  for (auto& t : topics_) total_samples_ += drain(*t);
  for (auto& t : topics_) t->counters.lost_by_dds = t->reader.sample_lost_status().total_count;
  writer_.close();
  finished_ = true;
}

std::vector<std::pair<const dds::TopicSpec*, TopicCounters>> Recorder::counters() const {
  std::vector<std::pair<const dds::TopicSpec*, TopicCounters>> out;
  for (const auto& t : topics_) {
    TopicCounters c = t->counters;
    if (!finished_) c.lost_by_dds = t->reader.sample_lost_status().total_count;
    out.emplace_back(t->spec, c);
  }
  return out;
}

}  // namespace tf::logger
