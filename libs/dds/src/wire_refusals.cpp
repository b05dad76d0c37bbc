#include "tf/dds/wire_refusals.hpp"

#include <dds/dds.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

#include "tf/dds/topic_table.hpp"

namespace tf::dds::wire_refusals {
namespace {

// Cyclone 0.10.2's wording (src/core/ddsi/src/q_receive.c): "dropping oversize (%u > %u)
// sample %llu from remote writer <guid> <topic>/<type>" and "... deserialization
// <topic>/<type> failed (<why>)".
constexpr std::string_view kOversizeMarker = "dropping oversize (";
constexpr std::string_view kMalformedMarker = "deserialization ";
constexpr std::string_view kMalformedEnd = " failed";

enum Reason : std::size_t { kOversize = 0, kMalformed = 1, kReasons = 2 };
// Slot per table topic, and a last one for topics outside the table (or unparsable).
constexpr std::size_t kMaxTopics = 32;

struct Table {
  std::size_t topics = 0;
  std::array<std::string, kMaxTopics> name_and_type;  // "<topic>/<type>" as Cyclone prints it
  std::array<std::array<std::string, kReasons>, kMaxTopics + 1> text;
  std::array<std::array<std::atomic<std::uint64_t>, kReasons>, kMaxTopics + 1> counts{};
  std::atomic<const char*> last{""};

  Table() {
    const auto table = topic_table();
    topics = table.size() < kMaxTopics ? table.size() : kMaxTopics;
    for (std::size_t i = 0; i <= topics; ++i) {
      const std::string topic = i < topics ? std::string(table[i].name) : std::string("a topic outside the table");
      if (i < topics) name_and_type[i] = topic + "/" + std::string(table[i].type_name);
      text[i][kOversize] = "oversize sample on " + topic;
      text[i][kMalformed] = "malformed sample on " + topic;
    }
  }
  std::size_t topic_slot(std::string_view message) const {
    for (std::size_t i = 0; i < topics; ++i)
      if (message.find(name_and_type[i]) != std::string_view::npos) return i;
    return topics;
  }
};

Table& table() {
  static Table t;
  return t;
}

void sink(void*, const dds_log_data_t* data) {
  const std::string_view message(data->message, data->size);
  const bool refusal = count_message(message);
  if (refusal) {
    // Printed for the first few of each kind, then every 1000th (counted always).
    const std::uint64_t n = all().total();
    if (n > 3 && n % 1000 != 0) return;
  }
  std::fwrite(data->message - data->hdrsize, 1, data->hdrsize + data->size + 1, stderr);
  std::fflush(stderr);
}

}  // namespace

bool count_message(std::string_view message) {
  Reason reason;
  std::string_view subject;
  if (const auto at = message.find(kOversizeMarker); at != std::string_view::npos) {
    reason = kOversize;
    subject = message.substr(at);
  } else if (const auto begin = message.find(kMalformedMarker); begin != std::string_view::npos &&
                                                                  message.find(kMalformedEnd, begin) != std::string_view::npos) {
    reason = kMalformed;
    subject = message.substr(begin, message.find(kMalformedEnd, begin) - begin);
  } else {
    return false;
  }
  Table& t = table();
  const std::size_t slot = t.topic_slot(subject);
  t.counts[slot][reason].fetch_add(1, std::memory_order_relaxed);
  t.last.store(t.text[slot][reason].c_str(), std::memory_order_relaxed);
  return true;
}

void install() {
  static std::once_flag once;
  std::call_once(once, [] {
    (void)table();  // built before the first message can arrive
    dds_set_log_sink(sink, nullptr);
  });
}

Counts on_topic(std::string_view topic_name) {
  Table& t = table();
  const auto spec = topic_table();
  for (std::size_t i = 0; i < t.topics; ++i) {
    if (spec[i].name == topic_name)
      return {t.counts[i][kOversize].load(std::memory_order_relaxed),
              t.counts[i][kMalformed].load(std::memory_order_relaxed)};
  }
  return {};
}

Counts all() {
  Table& t = table();
  Counts c;
  for (std::size_t i = 0; i <= t.topics; ++i) {
    c.oversize += t.counts[i][kOversize].load(std::memory_order_relaxed);
    c.malformed += t.counts[i][kMalformed].load(std::memory_order_relaxed);
  }
  return c;
}

const char* last() { return table().last.load(std::memory_order_relaxed); }

}  // namespace tf::dds::wire_refusals
