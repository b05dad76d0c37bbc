// A slow client's queue: bounded per channel, oldest dropped and counted, order kept.
#include <gtest/gtest.h>

#include "tf/foxglove_ws/outbound_queue.hpp"

using namespace tf::foxglove_ws;

namespace {
DataMessage data(std::uint32_t channel, std::uint64_t t) {
  return DataMessage{channel, channel + 100, t, std::make_shared<const std::vector<std::byte>>(1, std::byte{0})};
}
std::uint64_t pop_time(OutboundQueue& q) { return std::get<DataMessage>(*q.pop()).timestamp_ns; }
}  // namespace

TEST(OutboundQueue, KeepsQueueingOrderAcrossChannels) {
  OutboundQueue q(8, 16);
  q.push_data(data(1, 10));
  q.push_data(data(2, 20));
  q.push_data(data(1, 30));
  EXPECT_EQ(pop_time(q), 10u);
  EXPECT_EQ(pop_time(q), 20u);
  EXPECT_EQ(pop_time(q), 30u);
  EXPECT_FALSE(q.pop());
  EXPECT_TRUE(q.empty());
}

TEST(OutboundQueue, ControlMessagesGoFirst) {
  OutboundQueue q(8, 16);
  q.push_data(data(1, 10));
  ASSERT_TRUE(q.push_control("{\"op\":\"advertise\"}"));
  EXPECT_EQ(std::get<std::string>(*q.pop()), "{\"op\":\"advertise\"}");
  EXPECT_EQ(pop_time(q), 10u);
}

TEST(OutboundQueue, AFullChannelDropsItsOldestAndCountsIt) {
  OutboundQueue q(3, 16);
  for (std::uint64_t t = 1; t <= 10; ++t) EXPECT_EQ(q.push_data(data(1, t)), t <= 3);
  q.push_data(data(2, 100));  // another channel is not crowded out
  EXPECT_EQ(q.queued_data(), 4u);
  EXPECT_EQ(q.total_dropped(), 7u);
  const auto drops = q.take_new_drops();
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops.at(1), 7u);
  EXPECT_TRUE(q.take_new_drops().empty());  // reported once
  EXPECT_EQ(pop_time(q), 8u);  // the newest three of channel 1 are kept
  EXPECT_EQ(pop_time(q), 9u);
  EXPECT_EQ(pop_time(q), 10u);
  EXPECT_EQ(pop_time(q), 100u);
}

TEST(OutboundQueue, ForgettingAChannelDropsItsQueue) {
  OutboundQueue q(8, 16);
  q.push_data(data(1, 1));
  q.push_data(data(2, 2));
  q.forget_channel(1);
  EXPECT_EQ(q.queued_data(), 1u);
  EXPECT_EQ(pop_time(q), 2u);
}

TEST(OutboundQueue, ControlOverflowIsRefused) {
  OutboundQueue q(8, 2);
  EXPECT_TRUE(q.push_control("a"));
  EXPECT_TRUE(q.push_control("b"));
  EXPECT_FALSE(q.push_control("c"));
  EXPECT_THROW(OutboundQueue(0, 1), std::invalid_argument);
}
