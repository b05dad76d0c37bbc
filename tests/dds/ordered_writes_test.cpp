// dds::OrderedWrites against a real second process. The lockstep services write from
// Cyclone's receive thread through never-blocking writers (max_blocking 0): a write that
// would have to wait for acknowledgements must be queued, neither block nor be lost, and
// flush() (from a thread that may wait) must deliver every queued write, in order.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "../support/child_process.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/ordered_writes.hpp"

using namespace std::chrono_literals;
namespace tfd = tf::dds;
using tf::testing::ChildProcess;

TEST(OrderedWrites, QueueWhatWouldBlockWhileTheReaderIsStoppedAndDeliverItInOrder) {
  // With the reading process stopped (SIGSTOP) nothing is acknowledged, so the writer's
  // unacknowledged data passes Cyclone's WHC high-water mark (30 kB at first, at most
  // 500 kB): 4000 states of ~400 bytes are far beyond it.
  constexpr std::uint64_t kSteps = 4000;
  const auto domain = tf::testing::test_domain_id(7);
  tfd::Participant participant({domain, {}});
  tfd::QosOverrides qos;
  qos.deadline = std::chrono::nanoseconds(0);
  qos.history_depth = 0;  // keep-all: nothing may be dropped
  qos.max_blocking = tfd::kNeverBlock;
  tfd::Writer<trustfly_VehicleState> writer(participant, tfd::topic_spec("state_measured"), qos);
  ChildProcess reader({TRUSTFLY_ROUNDTRIP_PEER, "read-steps", std::to_string(domain), std::to_string(kSteps)});
  ASSERT_TRUE(writer.wait_for_readers(1, 30s));
  tfd::OrderedWrites out;
  trustfly_VehicleState state{};
  out.write(writer, state);  // step 0, acknowledged: both sides have matched
  ASSERT_EQ(dds_wait_for_acks(writer.handle(), DDS_SECS(20)), DDS_RETCODE_OK);

  ASSERT_EQ(::kill(reader.pid(), SIGSTOP), 0);
  std::uint64_t first_queued = 0;
  for (std::uint64_t k = 1; k < kSteps; ++k) {
    state.step = k;
    out.write(writer, state);
    if (first_queued == 0 && out.pending()) first_queued = k;
  }
  EXPECT_GT(out.deferred(), 0u) << "no write would have blocked: the test did not exercise the queue";
  EXPECT_GT(first_queued, 1u) << "the first writes should go out directly";
  std::printf("with the reader stopped: step %llu was the first queued, %llu of %llu writes queued\n",
              static_cast<unsigned long long>(first_queued), static_cast<unsigned long long>(out.deferred()),
              static_cast<unsigned long long>(kSteps));
  ASSERT_EQ(::kill(reader.pid(), SIGCONT), 0);
  out.flush(30s);
  EXPECT_FALSE(out.pending());
  EXPECT_EQ(reader.wait(60s), 0) << "the reader did not get every step in order";
}
