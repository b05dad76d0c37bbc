// The protocol's messages as the spec (foxglove/ws-protocol docs/spec.md) lays them out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tf/foxglove_ws/protocol.hpp"

using namespace tf::foxglove_ws;
using nlohmann::json;

TEST(FoxgloveProtocol, ServerInfoNamesCapabilitiesAndEncodings) {
  ServerInfo info{"srv", {"clientPublish"}, {"json"}, {{"k", "v"}}, "42"};
  const json j = json::parse(server_info_json(info));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "srv");
  EXPECT_EQ(j["capabilities"], json::array({"clientPublish"}));
  EXPECT_EQ(j["supportedEncodings"], json::array({"json"}));
  EXPECT_EQ(j["metadata"]["k"], "v");
  EXPECT_EQ(j["sessionId"], "42");
  // No client publishing: no supportedEncodings field.
  EXPECT_FALSE(json::parse(server_info_json(ServerInfo{"srv", {}, {}, {}, ""})).contains("supportedEncodings"));
}

TEST(FoxgloveProtocol, AdvertiseCarriesSchemaAndItsEncoding) {
  const Channel c{7, "trustfly/state/true", "cdr", "trustfly::VehicleState", "module trustfly {};", "omgidl"};
  const json j = json::parse(advertise_json(std::span<const Channel>(&c, 1)));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 1u);
  const json& ch = j["channels"][0];
  EXPECT_EQ(ch["id"], 7);
  EXPECT_EQ(ch["topic"], "trustfly/state/true");
  EXPECT_EQ(ch["encoding"], "cdr");
  EXPECT_EQ(ch["schemaName"], "trustfly::VehicleState");
  EXPECT_EQ(ch["schema"], "module trustfly {};");
  EXPECT_EQ(ch["schemaEncoding"], "omgidl");
  const std::uint32_t ids[] = {3, 4};
  EXPECT_EQ(json::parse(unadvertise_json(ids)), json::parse(R"({"op":"unadvertise","channelIds":[3,4]})"));
}

TEST(FoxgloveProtocol, StatusHasLevelAndOptionalId) {
  const json a = json::parse(status_json(StatusLevel::kWarning, "slow", "drops"));
  EXPECT_EQ(a["op"], "status");
  EXPECT_EQ(a["level"], 1);
  EXPECT_EQ(a["message"], "slow");
  EXPECT_EQ(a["id"], "drops");
  EXPECT_FALSE(json::parse(status_json(StatusLevel::kError, "x")).contains("id"));
  // Invalid UTF-8 from a client's topic name is replaced, not thrown on.
  EXPECT_NO_THROW(json::parse(status_json(StatusLevel::kError, std::string("bad \xff topic"))));
}

TEST(FoxgloveProtocol, MessageDataHeaderIsLittleEndian) {
  const auto h = message_data_header(0x04030201u, 0x0c0b0a0908070605ull);
  const unsigned char expected[] = {0x01, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0a, 0x0b, 0x0c};
  for (std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(std::to_integer<unsigned>(h[i]), expected[i]) << "byte " << i;
}

TEST(FoxgloveProtocol, ParsesClientRequests) {
  const auto s = std::get<Subscribe>(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})"));
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[1].subscription_id, 1u);
  EXPECT_EQ(s.subscriptions[1].channel_id, 5u);
  EXPECT_EQ(std::get<Unsubscribe>(parse_client_text(R"({"op":"unsubscribe","subscriptionIds":[0,1]})")).subscription_ids,
            (std::vector<std::uint32_t>{0, 1}));
  const auto a = std::get<ClientAdvertise>(parse_client_text(
      R"({"op":"advertise","channels":[{"id":2,"topic":"t","encoding":"json","schemaName":"trustfly::ReferenceSetpoint"}]})"));
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].topic, "t");
  EXPECT_EQ(a.channels[0].schema_name, "trustfly::ReferenceSetpoint");
  EXPECT_EQ(std::get<ClientUnadvertise>(parse_client_text(R"({"op":"unadvertise","channelIds":[2]})")).channel_ids,
            (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(std::get<UnsupportedOp>(parse_client_text(R"({"op":"getParameters","parameterNames":[]})")).op,
            "getParameters");
}

void expect_error(const std::string& text, const std::string& names) {
  try {
    parse_client_text(text);
    ADD_FAILURE() << "accepted " << text;
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
  }
}

TEST(FoxgloveProtocol, MalformedClientRequestsNameTheField) {
  expect_error("not json", "not JSON");
  expect_error(R"({"op":"subscribe","subscriptions":[{"id":1e999,"channelId":1}]})", "not JSON");
  expect_error("[1]", "'op'");
  expect_error(R"({"op":"subscribe"})", "subscriptions");
  expect_error(R"({"op":"subscribe","subscriptions":[{"id":0}]})", "subscribe.subscriptions[0]: missing field 'channelId'");
  expect_error(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", "subscribe.subscriptions[0].id");
  expect_error(R"({"op":"unsubscribe","subscriptionIds":[1.5]})", "unsubscribe.subscriptionIds[0]");
  expect_error(R"({"op":"advertise","channels":[{"id":1,"topic":3,"encoding":"json"}]})", "advertise.channels[0].topic");
}

TEST(FoxgloveProtocol, ParsesClientMessageData) {
  const std::byte frame[] = {std::byte{1}, std::byte{2}, std::byte{0}, std::byte{0}, std::byte{0}, std::byte{'{'},
                             std::byte{'}'}};
  const auto d = parse_client_binary(frame);
  EXPECT_EQ(d.channel_id, 2u);
  EXPECT_EQ(d.payload.size(), 2u);
  EXPECT_THROW(parse_client_binary(std::span<const std::byte>(frame, 3)), ProtocolError);
  const std::byte service_call[] = {std::byte{2}, std::byte{0}, std::byte{0}, std::byte{0}, std::byte{0}};
  EXPECT_THROW(parse_client_binary(service_call), ProtocolError);
  EXPECT_THROW(parse_client_binary({}), ProtocolError);
}
