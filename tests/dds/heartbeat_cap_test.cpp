// dds::HeartbeatCap: the first max_keys (vehicle, service name, pid) keys are admitted,
// and again later; any further key is refused and counted; bytes after a name's
// terminator do not make it another key.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "tf/dds/heartbeat_cap.hpp"
#include "trustfly.h"

namespace {

trustfly_ServiceHeartbeat beat(const char* name, std::int32_t pid, std::uint32_t vehicle = 1) {
  trustfly_ServiceHeartbeat b{};
  b.vehicle_id = vehicle;
  b.pid = pid;
  std::snprintf(b.service_name, sizeof b.service_name, "%s", name);
  return b;
}

TEST(HeartbeatCap, AdmitsTheFirstKeysAndRefusesFurtherOnes) {
  tf::dds::HeartbeatCap cap(3);
  EXPECT_TRUE(cap.admit(beat("plant", 10)));
  EXPECT_TRUE(cap.admit(beat("controller", 11)));
  EXPECT_TRUE(cap.admit(beat("plant", 12)));  // a restarted plant: another pid
  EXPECT_EQ(cap.keys(), 3u);
  EXPECT_FALSE(cap.admit(beat("flood-1", 13)));
  EXPECT_FALSE(cap.admit(beat("plant", 10, 2)));  // another vehicle
  EXPECT_FALSE(cap.admit(beat("plant", 14)));
  EXPECT_EQ(cap.refused(), 3u);
  // Known keys keep beating.
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(cap.admit(beat("controller", 11)));
  trustfly_ServiceHeartbeat same = beat("plant", 10);
  std::memset(same.service_name + 6, 'x', sizeof same.service_name - 7);  // garbage after the NUL
  EXPECT_TRUE(cap.admit(same));
  EXPECT_EQ(cap.keys(), 3u);
  EXPECT_EQ(cap.refused(), 3u);
}

TEST(HeartbeatCap, NeedsRoomForOneKey) { EXPECT_THROW(tf::dds::HeartbeatCap(0), std::invalid_argument); }

}  // namespace
