#include "topic_streams.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include "tf/idl/idl_text.hpp"

namespace tf::viewer {

foxglove_ws::Channel channel_for(const dds::TopicSpec& spec, std::uint32_t id) {
  foxglove_ws::Channel c;
  c.id = id;
  c.topic = std::string(spec.name);
  c.encoding = "cdr";
  c.schema_name = std::string(spec.type_name);
  c.schema = std::string(idl::trustfly_idl_text());
  c.schema_encoding = "omgidl";
  return c;
}

namespace {

/// The table's QoS without a deadline: a viewer requesting one would only report misses
/// it cannot act on, and a reader without one matches writers with or without.
dds::QosOverrides viewing_qos() {
  dds::QosOverrides o;
  o.deadline = std::chrono::nanoseconds(0);
  return o;
}

}  // namespace

struct TopicStreams::Stream {
  Stream(const dds::Participant& p, const dds::TopicSpec& s, std::uint32_t id)
      : spec(&s), reader(p, s, viewing_qos()), channel(channel_for(s, id)) {}
  const dds::TopicSpec* spec;
  dds::RawReader reader;
  foxglove_ws::Channel channel;
  bool advertised = false;
};

TopicStreams::TopicStreams(const dds::Participant& participant, foxglove_ws::Server& server)
    : server_(server), waitset_(participant) {
  waitset_.attach_guard();
  const auto table = dds::topic_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    auto s = std::make_unique<Stream>(participant, table[i], static_cast<std::uint32_t>(i + 1));
    waitset_.attach(s->reader);
    streams_.push_back(std::move(s));
  }
  thread_ = std::thread([this] { run(); });
}

TopicStreams::~TopicStreams() {
  running_ = false;
  waitset_.wake();
  if (thread_.joinable()) thread_.join();
}

void TopicStreams::refresh_advertisements() {
  std::size_t count = 0;
  for (auto& s : streams_) {
    const bool has_writers = s->reader.matched_status().current_count > 0;
    if (has_writers && !s->advertised) {
      server_.advertise(s->channel);
      spdlog::info("advertising {} (a writer appeared)", s->spec->name);
    } else if (!has_writers && s->advertised) {
      server_.unadvertise(s->channel.id);
      spdlog::info("unadvertising {} (its last writer left)", s->spec->name);
    }
    s->advertised = has_writers;
    count += has_writers ? 1 : 0;
  }
  advertised_ = count;
}

void TopicStreams::run() {
  using Clock = std::chrono::steady_clock;
  auto last_refresh = Clock::now() - std::chrono::seconds(1);
  while (running_) {
    // Matching is polled: a writer appearing or leaving is seen within 100 ms.
    if (Clock::now() - last_refresh >= std::chrono::milliseconds(100)) {
      refresh_advertisements();
      last_refresh = Clock::now();
    }
    waitset_.wait(std::chrono::milliseconds(100));
    for (auto& s : streams_) {
      // A sample whose writer matched between two refreshes goes out once advertised.
      if (!s->advertised && s->reader.matched_status().current_count > 0) refresh_advertisements();
      const std::size_t n = s->reader.take_each([&](const dds::RawSample& sample) {
        if (s->advertised) {
          const auto ts = sample.source_timestamp_ns < 0 ? 0 : static_cast<std::uint64_t>(sample.source_timestamp_ns);
          server_.publish(s->channel.id, ts, sample.cdr);
        }
      });
      samples_ += n;
    }
  }
}

}  // namespace tf::viewer
