// Two real processes over loopback: every topic type round-trips field by field, raw
// CDR taken and re-published arrives intact, and a silent writer trips the deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/raw.hpp"

using namespace std::chrono_literals;
namespace tfd = tf::dds;
using tf::testing::ChildProcess;

namespace {
const std::string kPeer = TRUSTFLY_ROUNDTRIP_PEER;
constexpr std::uint64_t kCount = 10;

using tf::testing::keep_all_no_deadline;
}  // namespace

TEST(DdsProcesses, EveryTopicTypeRoundTripsEveryFieldExactly) {
  const auto domain = std::to_string(tf::testing::test_domain_id());
  ChildProcess reader({kPeer, "read-all", domain, "42", std::to_string(kCount)});
  ChildProcess writer({kPeer, "write-all", domain, "42", std::to_string(kCount)});
  EXPECT_EQ(writer.wait(60s), 0);
  EXPECT_EQ(reader.wait(60s), 0);
}

TEST(DdsProcesses, RawCdrTakenAndRepublishedArrivesIntact) {
  // writer --(domain A, typed)--> this process: raw take --(domain B, raw write)--> reader
  const auto domain_a = tf::testing::test_domain_id(1);
  const auto domain_b = tf::testing::test_domain_id(2);
  ChildProcess reader({kPeer, "read-all", std::to_string(domain_b), "7", std::to_string(kCount)});
  ChildProcess writer({kPeer, "write-all", std::to_string(domain_a), "7", std::to_string(kCount)});
  tfd::Participant in({domain_a, {}});
  tfd::Participant out({domain_b, {}});
  // As the peers' (roundtrip_peer.cpp): every sample, served to a reader that matches late.
  tfd::QosOverrides every_sample = keep_all_no_deadline();
  every_sample.late_joiner_depth = static_cast<std::int32_t>(kCount);
  every_sample.max_blocking = std::chrono::seconds(10);
  for (const auto& spec : tfd::topic_table()) {
    tfd::RawReader raw_in(in, spec, every_sample);
    tfd::RawWriter raw_out(out, spec, every_sample);
    ASSERT_TRUE(raw_out.wait_for_readers(1, 30s)) << spec.name;
    std::uint64_t forwarded = 0;
    const auto give_up = std::chrono::steady_clock::now() + 30s;
    while (forwarded < kCount && std::chrono::steady_clock::now() < give_up) {
      raw_in.wait(200ms);
      raw_in.take_each([&](const tfd::RawSample& s) {
        ASSERT_GE(s.cdr.size(), 4u);
        raw_out.write(s.cdr, s.source_timestamp_ns);
        ++forwarded;
      });
    }
    EXPECT_EQ(forwarded, kCount) << spec.name;
    tfd::check(dds_wait_for_acks(raw_out.handle(), DDS_SECS(10)), "acks");
  }
  EXPECT_EQ(writer.wait(60s), 0);
  EXPECT_EQ(reader.wait(60s), 0);
}

TEST(DdsProcesses, SilentWriterTripsRequestedDeadline) {
  const auto domain = tf::testing::test_domain_id(3);
  tfd::Participant participant({domain, {}});
  tfd::QosOverrides overrides;
  overrides.deadline = std::chrono::nanoseconds(50ms);
  tfd::Reader<trustfly_ServiceHeartbeat> reader(participant, tfd::topic_spec("heartbeat"), overrides);
  ChildProcess writer({kPeer, "heartbeat-then-stop", std::to_string(domain)});

  std::uint64_t received = 0;
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  while (received < 100 && std::chrono::steady_clock::now() < give_up) {
    reader.wait(100ms);
    received += reader.take_each([](const trustfly_ServiceHeartbeat&, const dds_sample_info_t&) {});
    if (writer.wait(0ms)) break;
  }
  ASSERT_GT(received, 0u) << "no heartbeat arrived";
  const auto misses_while_writing = reader.deadline_missed_status().total_count;
  // The writer is now silent for 3 s: at 50 ms per period the deadline must fire.
  std::this_thread::sleep_for(1s);
  const auto misses_after = reader.deadline_missed_status().total_count;
  EXPECT_GT(misses_after, misses_while_writing + 5)
      << "received " << received << " samples; misses before " << misses_while_writing;
  EXPECT_EQ(writer.wait(30s), 0);
}
