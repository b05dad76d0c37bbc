// The QoS the logger writes into channel metadata reads back as the same QoS; older
// recordings without a key keep the table's value; malformed values name the key.
#include <gtest/gtest.h>

#include "tf/dds/qos_metadata.hpp"

using namespace tf::dds;

namespace {

void expect_same_qos(const TopicSpec& a, const TopicSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type_name, b.type_name);
  EXPECT_EQ(a.reliability, b.reliability) << a.name;
  EXPECT_EQ(a.durability, b.durability) << a.name;
  EXPECT_EQ(a.history_depth, b.history_depth) << a.name;
  EXPECT_EQ(a.deadline, b.deadline) << a.name;
  EXPECT_EQ(a.liveliness_lease, b.liveliness_lease) << a.name;
  EXPECT_EQ(a.destination_order, b.destination_order) << a.name;
}

std::string error_of(const TopicSpec& row, const QosMetadata& m) {
  try {
    spec_from_qos_metadata(row, m, "f.mcap: channel 1");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(QosMetadata, EveryTableRowRoundTrips) {
  for (const auto& row : topic_table()) expect_same_qos(spec_from_qos_metadata(row, qos_metadata(row), "x"), row);
}

TEST(QosMetadata, TheRecordedQosWinsOverTheTable) {
  const TopicSpec& row = topic_spec("state_measured");  // reliable, volatile, keep-last 16, 10 ms, by source
  QosMetadata m = qos_metadata(row);
  m["reliability"] = "best_effort";
  m["durability"] = "transient_local";
  m["history"] = "keep_all";
  m["deadline_ns"] = "0";
  m["liveliness_lease_ns"] = "2500000000";
  m["destination_order"] = "by_reception_timestamp";
  const TopicSpec s = spec_from_qos_metadata(row, m, "x");
  EXPECT_EQ(s.reliability, Reliability::kBestEffort);
  EXPECT_EQ(s.durability, Durability::kTransientLocal);
  EXPECT_EQ(s.history_depth, 0);
  EXPECT_EQ(s.deadline, std::chrono::nanoseconds(0));
  EXPECT_EQ(s.liveliness_lease, std::chrono::milliseconds(2500));
  EXPECT_EQ(s.destination_order, DestinationOrder::kByReceptionTimestamp);
}

TEST(QosMetadata, AnOlderRecordingWithoutAKeyKeepsTheTableValue) {
  const TopicSpec& row = topic_spec("actuator_command");
  QosMetadata m = qos_metadata(row);
  m.erase("destination_order");  // recordings before the key existed
  m.erase("deadline_ns");
  expect_same_qos(spec_from_qos_metadata(row, m, "x"), row);
}

TEST(QosMetadata, MalformedValuesNameTheKey) {
  const TopicSpec& row = topic_spec("state_true");
  auto with = [&](const std::string& key, const std::string& value) {
    QosMetadata m = qos_metadata(row);
    m[key] = value;
    return error_of(row, m);
  };
  EXPECT_EQ(with("reliability", "sometimes"),
            "f.mcap: channel 1: metadata key 'reliability' is 'sometimes'; expected reliable or best_effort");
  EXPECT_NE(with("history_depth", "-3").find("key 'history_depth' is '-3'; expected an integer in 0 .. 2147483647"),
            std::string::npos);
  EXPECT_NE(with("deadline_ns", "10ms").find("key 'deadline_ns' is '10ms'"), std::string::npos);
  EXPECT_NE(with("history_depth", "0").find("at least 1 with history keep_last"), std::string::npos);
  EXPECT_NE(with("type", "trustfly::ActuatorCommand").find("expected 'trustfly::VehicleState'"), std::string::npos);
  EXPECT_NE(with("destination_order", "random").find("key 'destination_order'"), std::string::npos);
}
