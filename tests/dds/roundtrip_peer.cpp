// Peer process for the DDS integration tests (tests/dds/dds_process_test.cpp).
//
//   roundtrip_peer write-all DOMAIN SEED COUNT   write COUNT seeded samples on every topic
//   roundtrip_peer read-all DOMAIN SEED COUNT    receive them and compare every field
//   roundtrip_peer heartbeat-then-stop DOMAIN    write heartbeats at 100 Hz for 1 s, then
//                                                stay alive 3 s without writing
//   roundtrip_peer read-steps DOMAIN COUNT       receive COUNT measured states, steps 0..COUNT-1
//                                                in order (tests/dds/ordered_writes_test.cpp)
// Exit code 0 on success; problems are printed to stderr.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "../support/keep_all_qos.hpp"
#include "sample_fields.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/type_dispatch.hpp"

using namespace std::chrono_literals;
namespace tfd = tf::dds;

namespace {

constexpr auto kMatchTimeout = 20s;

// The participant options: TRUSTFLY_TEST_UNICAST_DATA=1 selects the built-in variant with
// data by unicast (the lockstep services'), for loopback_only_test.sh.
tfd::ParticipantOptions participant_options(std::uint32_t domain) {
  tfd::ParticipantOptions o{domain, {}};
  const char* unicast = std::getenv("TRUSTFLY_TEST_UNICAST_DATA");
  o.unicast_data = unicast != nullptr && std::string_view(unicast) == "1";
  return o;
}

std::uint64_t sample_seed(std::uint64_t seed, std::size_t topic_index, std::uint64_t i) {
  return seed * 1'000'003ULL + topic_index * 10'007ULL + i;
}

template <class T>
T make_sample(std::uint64_t seed, std::size_t topic_index, std::uint64_t i) {
  T sample{};
  tfd::testing::Filler filler(sample_seed(seed, topic_index, i));
  tfd::testing::for_each_field(sample, sample, filler);
  sample.step = i;  // lets the reader know which sample to regenerate
  return sample;
}

// Keep-all; the writer serves its samples to a reader that matches it late (the writer's
// match can complete before the reader's, and a volatile reader takes only what is written
// after its own) and waits for acknowledgements as long as a lockstep stream does (a burst
// of 12 kB SensorSamples filled Cyclone's writer history and a write gave up after the
// default 100 ms while a lost fragment was resent).
tfd::QosOverrides every_sample_qos(std::uint64_t count) {
  tfd::QosOverrides o = tf::testing::keep_all_no_deadline();
  o.late_joiner_depth = static_cast<std::int32_t>(count);
  o.max_blocking = std::chrono::seconds(10);
  return o;
}

int write_all(std::uint32_t domain, std::uint64_t seed, std::uint64_t count) {
  tfd::Participant participant(participant_options(domain));
  const auto table = tfd::topic_table();
  std::vector<dds_entity_t> writers;
  std::vector<std::shared_ptr<void>> keep_alive;
  for (std::size_t t = 0; t < table.size(); ++t) {
    tfd::dispatch_by_type(table[t].type_name, [&](auto tag) {
      using T = typename decltype(tag)::type;
      auto writer = std::make_shared<tfd::Writer<T>>(participant, table[t], every_sample_qos(count));
      if (!writer->wait_for_readers(1, kMatchTimeout)) {
        std::fprintf(stderr, "no reader matched on %s\n", std::string(table[t].name).c_str());
        std::exit(3);
      }
      for (std::uint64_t i = 0; i < count; ++i) {
        T sample = make_sample<T>(seed, t, i);
        writer->write(sample);
        dds_sample_free(&sample, tfd::TypeTraits<T>::descriptor(), DDS_FREE_CONTENTS);
      }
      writers.push_back(writer->handle());
      keep_alive.push_back(writer);
    });
  }
  for (dds_entity_t w : writers) tfd::check(dds_wait_for_acks(w, DDS_SECS(10)), "waiting for acks");
  return 0;
}

int read_all(std::uint32_t domain, std::uint64_t seed, std::uint64_t count) {
  tfd::Participant participant(participant_options(domain));
  const auto table = tfd::topic_table();
  int failures = 0;
  for (std::size_t t = 0; t < table.size(); ++t) {
    tfd::dispatch_by_type(table[t].type_name, [&](auto tag) {
      using T = typename decltype(tag)::type;
      tfd::Reader<T> reader(participant, table[t], every_sample_qos(count));
      std::map<std::uint64_t, int> seen;
      const auto give_up = std::chrono::steady_clock::now() + kMatchTimeout;
      while (seen.size() < count && std::chrono::steady_clock::now() < give_up) {
        reader.wait(200ms);
        reader.take_each([&](const T& received, const dds_sample_info_t&) {
          T expected = make_sample<T>(seed, t, received.step);
          tfd::testing::Comparer comparer;
          tfd::testing::for_each_field(const_cast<T&>(received), expected, comparer);
          if (!comparer.mismatch().empty()) {
            std::fprintf(stderr, "%s step %llu: field %s differs\n", std::string(table[t].name).c_str(),
                         static_cast<unsigned long long>(received.step), comparer.mismatch().c_str());
            ++failures;
          }
          ++seen[received.step];
          dds_sample_free(&expected, tfd::TypeTraits<T>::descriptor(), DDS_FREE_CONTENTS);
        });
      }
      if (seen.size() != count) {
        std::fprintf(stderr, "%s: received %zu of %llu distinct samples\n", std::string(table[t].name).c_str(),
                     seen.size(), static_cast<unsigned long long>(count));
        ++failures;
      }
      for (const auto& [step, times] : seen) {
        if (times != 1) {
          std::fprintf(stderr, "%s: step %llu received %d times\n", std::string(table[t].name).c_str(),
                       static_cast<unsigned long long>(step), times);
          ++failures;
        }
      }
      std::printf("%s %s: %zu samples, every field equal\n", std::string(table[t].name).c_str(),
                  std::string(table[t].type_name).c_str(), seen.size());
    });
  }
  return failures == 0 ? 0 : 1;
}

// Reads `count` measured states (keep-all, reliable) and checks that they are steps
// 0..count-1, in order, each once (ordered_writes_test).
int read_steps(std::uint32_t domain, std::uint64_t count) {
  tfd::Participant participant(participant_options(domain));
  tfd::QosOverrides keep_all;
  keep_all.deadline = std::chrono::nanoseconds(0);
  keep_all.history_depth = 0;
  tfd::Reader<trustfly_VehicleState> reader(participant, tfd::topic_spec("state_measured"), keep_all);
  std::uint64_t next = 0;
  const auto give_up = std::chrono::steady_clock::now() + kMatchTimeout;
  while (next < count && std::chrono::steady_clock::now() < give_up) {
    reader.wait(200ms);
    bool in_order = true;
    reader.take_each([&](const trustfly_VehicleState& s, const dds_sample_info_t&) {
      if (s.step != next) {
        std::fprintf(stderr, "state_measured: step %llu where %llu was due\n", static_cast<unsigned long long>(s.step),
                     static_cast<unsigned long long>(next));
        in_order = false;
      }
      next = s.step + 1;
    });
    if (!in_order) return 1;
  }
  std::printf("state_measured: %llu of %llu steps, in order\n", static_cast<unsigned long long>(next),
              static_cast<unsigned long long>(count));
  return next == count ? 0 : 1;
}

int heartbeat_then_stop(std::uint32_t domain) {
  tfd::Participant participant(participant_options(domain));
  tfd::QosOverrides overrides;
  overrides.deadline = std::chrono::nanoseconds(50ms);
  tfd::Writer<trustfly_ServiceHeartbeat> writer(participant, tfd::topic_spec("heartbeat"), overrides);
  if (!writer.wait_for_readers(1, kMatchTimeout)) return 3;
  trustfly_ServiceHeartbeat beat{};
  std::strcpy(beat.service_name, "deadline-test");
  for (int i = 0; i < 100; ++i) {
    beat.step = static_cast<std::uint64_t>(i);
    writer.write(beat);
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(3s);  // alive but silent: the reader's deadline must fire
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 3) throw std::invalid_argument("usage: roundtrip_peer ROLE DOMAIN [SEED COUNT]");
    const std::string role = argv[1];
    const auto domain = static_cast<std::uint32_t>(std::stoul(argv[2]));
    if (role == "heartbeat-then-stop") return heartbeat_then_stop(domain);
    if (role == "read-steps" && argc == 4) return read_steps(domain, std::stoull(argv[3]));
    if (argc < 5) throw std::invalid_argument("write-all/read-all need SEED COUNT");
    const auto seed = std::stoull(argv[3]);
    const auto count = std::stoull(argv[4]);
    if (role == "write-all") return write_all(domain, seed, count);
    if (role == "read-all") return read_all(domain, seed, count);
    throw std::invalid_argument("unknown role " + role);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roundtrip_peer: %s\n", e.what());
    return 2;
  }
}
