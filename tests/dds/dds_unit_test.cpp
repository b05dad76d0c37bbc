// In-process checks of the DDS layer: the table, QoS, errors and the built-in config.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "tf/dds/endpoint.hpp"
#include "tf/dds/type_dispatch.hpp"
#include "tf/idl/idl_text.hpp"

namespace tfd = tf::dds;

TEST(TopicTable, EveryRowHasAKnownTypeAndUniqueNames) {
  std::set<std::string> names, ids;
  for (const auto& spec : tfd::topic_table()) {
    EXPECT_NE(tfd::descriptor_for_type(spec.type_name), nullptr) << spec.type_name;
    EXPECT_TRUE(names.insert(std::string(spec.name)).second) << spec.name;
    EXPECT_TRUE(ids.insert(std::string(spec.id)).second) << spec.id;
    EXPECT_EQ(std::string(tfd::descriptor_for_type(spec.type_name)->m_typename),
              std::string(spec.type_name));
  }
  EXPECT_EQ(&tfd::topic_spec("state_measured"), tfd::find_topic_by_name("trustfly/state/measured"));
}

TEST(TopicTable, UnknownIdNamesTheKnownOnes) {
  try {
    (void)tfd::topic_spec("state_mesured");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("state_measured"), std::string::npos) << e.what();
  }
}

TEST(TopicTable, FormattedTableListsEveryTopic) {
  const std::string text = tfd::format_topic_table();
  for (const auto& spec : tfd::topic_table()) {
    EXPECT_NE(text.find(std::string(spec.name)), std::string::npos) << spec.name;
  }
}

TEST(Qos, FollowsTheTableAndTheOverrides) {
  const auto& spec = tfd::topic_spec("esn_weights");
  auto qos = tfd::make_qos(spec);
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &rel, &blocking));
  EXPECT_EQ(rel, DDS_RELIABILITY_RELIABLE);
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(qos.get(), &dur));
  EXPECT_EQ(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t hist;
  int32_t depth;
  ASSERT_TRUE(dds_qget_history(qos.get(), &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);
  dds_duration_t deadline;
  ASSERT_TRUE(dds_qget_deadline(qos.get(), &deadline));
  EXPECT_EQ(deadline, DDS_SECS(1));

  tfd::QosOverrides lockstep;
  lockstep.deadline = std::chrono::nanoseconds(0);
  lockstep.history_depth = 0;
  auto q2 = tfd::make_qos(spec, lockstep);
  ASSERT_TRUE(dds_qget_deadline(q2.get(), &deadline));
  EXPECT_EQ(deadline, DDS_INFINITY);
  ASSERT_TRUE(dds_qget_history(q2.get(), &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_ALL);
}

TEST(Errors, CarryTheReturnCodeTextAndWhat) {
  try {
    tfd::check(DDS_RETCODE_TIMEOUT, "waiting on topic 'x'");
    FAIL();
  } catch (const tfd::DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_TIMEOUT);
    const std::string what = e.what();
    EXPECT_NE(what.find("waiting on topic 'x'"), std::string::npos) << what;
    EXPECT_NE(what.find(dds_strretcode(DDS_RETCODE_TIMEOUT)), std::string::npos) << what;
  }
}

TEST(Endpoints, WrongTypeForATopicIsRefused) {
  tfd::Participant participant({177, {}});
  EXPECT_THROW(tfd::Writer<trustfly_ActuatorCommand>(participant, tfd::topic_spec("state_true")),
               std::invalid_argument);
}

TEST(Endpoints, InProcessWriteAndTake) {
  tfd::Participant participant({178, {}});
  tfd::Reader<trustfly_ActuatorCommand> reader(participant, tfd::topic_spec("actuator_command"));
  tfd::Writer<trustfly_ActuatorCommand> writer(participant, tfd::topic_spec("actuator_command"));
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(5)));
  trustfly_ActuatorCommand cmd{};
  cmd.step = 17;
  cmd.thrust_N = 12.5;
  writer.write(cmd);
  ASSERT_TRUE(reader.wait(std::chrono::seconds(5)));
  auto got = reader.take_latest();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->step, 17u);
  EXPECT_EQ(got->thrust_N, 12.5);
}

TEST(BuiltinConfig, IsTheLoopbackFileWithoutProlog) {
  const auto& xml = tfd::builtin_loopback_config();
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\""), std::string::npos);
  EXPECT_EQ(xml.find("<?xml"), std::string::npos);
}

TEST(IdlText, IsEmbeddedAndDeclaresEveryTableType) {
  const std::string idl(tf::idl::trustfly_idl_text());
  for (const auto& spec : tfd::topic_table()) {
    const std::string type(spec.type_name.substr(spec.type_name.rfind(':') + 1));
    EXPECT_NE(idl.find("struct " + type + " {"), std::string::npos) << type;
  }
}
