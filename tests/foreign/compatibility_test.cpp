// libs/dds's compatibility watch and discovery helpers: a peer that can never match one
// of our endpoints (incompatible QoS, another type on our topic) produces a warning that
// names the topic, the peer and the mismatch; a compatible peer produces none. The peers
// are plain Cyclone endpoints in a second participant (loopback configuration).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../support/child_process.hpp"
#include "tf/dds/compatibility.hpp"
#include "tf/dds/discovery.hpp"
#include "tf/dds/endpoint.hpp"

using namespace std::chrono_literals;
using tf::dds::EndpointQos;

namespace {

tf::dds::Participant participant(std::uint32_t offset, bool watch = true) {
  tf::dds::ParticipantOptions o;
  o.domain_id = tf::testing::test_domain_id(offset);
  o.watch_compatibility = watch;
  return tf::dds::Participant(o);
}

/// A Cyclone writer outside our layer: any descriptor, any QoS.
tf::dds::Entity raw_writer(const tf::dds::Participant& p, const dds_topic_descriptor_t* descriptor, const char* topic,
                           dds_qos_t* qos, tf::dds::Entity& topic_entity) {
  topic_entity = tf::dds::Entity(tf::dds::check(dds_create_topic(p.handle(), descriptor, topic, nullptr, nullptr), "topic"));
  tf::dds::Entity w(tf::dds::check(dds_create_writer(p.handle(), topic_entity.handle(), qos, nullptr), "writer"));
  return w;
}

template <class Endpoint>
std::vector<tf::dds::CompatibilityWarning> wait_for_warnings(const Endpoint& e, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  auto w = e.compatibility_warnings();
  while (w.empty() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
    w = e.compatibility_warnings();
  }
  return w;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Discovery, CycloneGuidPrefixStartsWithItsVendorId) {
  auto p = participant(40, false);
  dds_guid_t g{};
  ASSERT_EQ(dds_get_guid(p.handle(), &g), DDS_RETCODE_OK);
  const auto guid = tf::dds::Guid::from(g);
  EXPECT_EQ(guid.vendor_id(), 0x0110) << guid.str();
  EXPECT_EQ(tf::dds::vendor_name(0x0110), "Eclipse Cyclone DDS");
  EXPECT_EQ(tf::dds::vendor_name(0x010f), "eProsima Fast DDS");
  EXPECT_EQ(tf::dds::vendor_name(0x7777), "unknown vendor 0x7777");
}

TEST(Discovery, QosMismatchesFollowTheRequestedOfferedRules) {
  EndpointQos writer = EndpointQos::from(nullptr, true);  // DDS defaults: reliable writer
  EndpointQos reader = EndpointQos::from(nullptr, false);  // best-effort reader
  EXPECT_TRUE(tf::dds::qos_mismatches(writer, reader).empty());
  reader.reliability = DDS_RELIABILITY_RELIABLE;
  writer.reliability = DDS_RELIABILITY_BEST_EFFORT;
  auto m = tf::dds::qos_mismatches(writer, reader);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "reliability: offered best-effort, requested reliable");

  writer = EndpointQos::from(nullptr, true);
  writer.durability = DDS_DURABILITY_TRANSIENT_LOCAL;  // stronger than requested: fine
  reader.deadline_ns = DDS_MSECS(10);                  // writer offers none: too weak
  reader.destination_order = DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP;
  m = tf::dds::qos_mismatches(writer, reader);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "deadline: offered inf, requested 10 ms");
  EXPECT_EQ(m[1], "destination order: offered by-reception-timestamp, requested by-source-timestamp");

  writer = EndpointQos::from(nullptr, true);
  reader = EndpointQos::from(nullptr, false);
  writer.data_representation = {DDS_DATA_REPRESENTATION_XCDR2};
  m = tf::dds::qos_mismatches(writer, reader);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "data representation: offered XCDR2, requested XCDR1");
}

TEST(CompatibilityWatch, BestEffortWriterOnAReliableTopicIsNamedInAWarning) {
  auto ours = participant(41);
  auto theirs = participant(41, false);
  tf::dds::Reader<trustfly_ReferenceSetpoint> reader(ours, tf::dds::topic_spec("reference_setpoint"));
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  tf::dds::Entity topic;
  auto writer = raw_writer(theirs, &trustfly_ReferenceSetpoint_desc, "trustfly/reference/setpoint", qos, topic);
  dds_delete_qos(qos);
  dds_guid_t wguid{};
  ASSERT_EQ(dds_get_guid(writer.handle(), &wguid), DDS_RETCODE_OK);

  const auto warnings = wait_for_warnings(reader, 5s);
  ASSERT_EQ(warnings.size(), 1u);
  const auto& w = warnings[0];
  EXPECT_EQ(w.topic, "trustfly/reference/setpoint");
  EXPECT_TRUE(contains(w.peer, tf::dds::Guid::from(wguid).str())) << w.peer;
  EXPECT_TRUE(contains(w.peer, "Eclipse Cyclone DDS")) << w.peer;
  // The reference topic is open to other vendors: by-reception order, so only the
  // reliability is wrong here.
  EXPECT_EQ(w.mismatch, "reliability: offered best-effort, requested reliable");
  EXPECT_TRUE(contains(w.text, "topic 'trustfly/reference/setpoint'")) << w.text;
  EXPECT_TRUE(contains(w.text, "can never match our reader")) << w.text;
  EXPECT_EQ(reader.matched_status().current_count, 0u);
}

TEST(CompatibilityWatch, AWriterWithDefaultQosIsNamedForItsLivelinessLease) {
  auto ours = participant(44);
  auto theirs = participant(44, false);
  tf::dds::Reader<trustfly_VehicleState> reader(ours, tf::dds::topic_spec("state_true"));
  tf::dds::Entity topic;
  auto writer = raw_writer(theirs, &trustfly_VehicleState_desc, "trustfly/state/true", nullptr, topic);
  const auto warnings = wait_for_warnings(reader, 5s);
  ASSERT_EQ(warnings.size(), 1u);
  // DDS defaults on the writer: an infinite liveliness lease, where the table asks 1 s.
  // Our readers order by reception (a forged future stamp must not push genuine samples
  // out), so the writer's default destination order is no mismatch.
  EXPECT_EQ(warnings[0].mismatch, "liveliness lease: offered inf, requested 1 s");
}

TEST(CompatibilityWatch, AnotherTypeOnOurTopicIsNamedEvenWhenThePeerCameFirst) {
  auto ours = participant(42);
  auto theirs = participant(42, false);
  tf::dds::Entity topic;
  auto writer = raw_writer(theirs, &trustfly_VehicleState_desc, "trustfly/reference/setpoint", nullptr, topic);
  std::this_thread::sleep_for(200ms);  // discovered before our reader exists
  tf::dds::Reader<trustfly_ReferenceSetpoint> reader(ours, tf::dds::topic_spec("reference_setpoint"));
  const auto warnings = wait_for_warnings(reader, 5s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].mismatch,
            "type: peer uses 'trustfly::VehicleState', trustfly uses 'trustfly::ReferenceSetpoint'");
}

TEST(CompatibilityWatch, WriterSideAndCompatiblePeersGiveNoFalseAlarm) {
  auto ours = participant(43);
  auto theirs = participant(43);
  tf::dds::Writer<trustfly_ReferenceSetpoint> writer(ours, tf::dds::topic_spec("reference_setpoint"));
  tf::dds::Reader<trustfly_ReferenceSetpoint> good(theirs, tf::dds::topic_spec("reference_setpoint"));
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  // A reader that asks for more than the table offers: a deadline of 1 ms.
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_deadline(qos, DDS_MSECS(1));
  auto other = participant(43, false);
  tf::dds::Entity topic(dds_create_topic(other.handle(), &trustfly_ReferenceSetpoint_desc, "trustfly/reference/setpoint",
                                         nullptr, nullptr));
  tf::dds::Entity demanding(dds_create_reader(other.handle(), topic.handle(), qos, nullptr));
  dds_delete_qos(qos);
  ASSERT_GT(demanding.handle(), 0);
  const auto warnings = wait_for_warnings(writer, 5s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].mismatch, "deadline: offered inf, requested 1 ms");
  EXPECT_TRUE(contains(warnings[0].text, "can never match our writer")) << warnings[0].text;
  EXPECT_TRUE(good.compatibility_warnings().empty());
}
