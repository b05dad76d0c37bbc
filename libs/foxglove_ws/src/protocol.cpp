#include "tf/foxglove_ws/protocol.hpp"

#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

namespace tf::foxglove_ws {
namespace {

using nlohmann::json;

const json& field(const json& object, std::string_view name, std::string_view where) {
  const auto it = object.find(name);
  if (it == object.end())
    throw ProtocolError(std::string(where) + ": missing field '" + std::string(name) + "'");
  return *it;
}

std::uint32_t u32_field(const json& object, std::string_view name, std::string_view where) {
  const json& v = field(object, name, where);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    throw ProtocolError(std::string(where) + "." + std::string(name) + ": expected an integer 0..4294967295, got " +
                        v.dump());
  return v.get<std::uint32_t>();
}

std::string string_field(const json& object, std::string_view name, std::string_view where) {
  const json& v = field(object, name, where);
  if (!v.is_string()) throw ProtocolError(std::string(where) + "." + std::string(name) + ": expected a string");
  return v.get<std::string>();
}

const json& array_field(const json& object, std::string_view name, std::string_view where) {
  const json& v = field(object, name, where);
  if (!v.is_array()) throw ProtocolError(std::string(where) + "." + std::string(name) + ": expected an array");
  return v;
}

std::vector<std::uint32_t> id_array(const json& object, std::string_view name, std::string_view op) {
  std::vector<std::uint32_t> out;
  const json& a = array_field(object, name, op);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string where = std::string(op) + "." + std::string(name) + "[" + std::to_string(i) + "]";
    if (!a[i].is_number_unsigned() || a[i].get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
      throw ProtocolError(where + ": expected an integer 0..4294967295, got " + a[i].dump());
    out.push_back(a[i].get<std::uint32_t>());
  }
  return out;
}

}  // namespace

std::string server_info_json(const ServerInfo& info) {
  json j{{"op", "serverInfo"}, {"name", info.name}, {"capabilities", info.capabilities}};
  if (!info.supported_encodings.empty()) j["supportedEncodings"] = info.supported_encodings;
  j["metadata"] = info.metadata;
  if (!info.session_id.empty()) j["sessionId"] = info.session_id;
  return j.dump();
}

std::string advertise_json(std::span<const Channel> channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string unadvertise_json(std::span<const std::uint32_t> channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", std::vector<std::uint32_t>(channel_ids.begin(), channel_ids.end())}}
      .dump();
}

std::string status_json(StatusLevel level, std::string_view message, std::string_view id) {
  json j{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}};
  if (!id.empty()) j["id"] = id;
  // Text from the wire (a topic a client named) may be invalid UTF-8: replace, never throw.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::array<std::byte, kMessageDataHeaderSize> message_data_header(std::uint32_t subscription_id,
                                                                  std::uint64_t timestamp_ns) {
  std::array<std::byte, kMessageDataHeaderSize> h{};
  h[0] = std::byte{0x01};
  for (int i = 0; i < 4; ++i) h[1 + i] = static_cast<std::byte>((subscription_id >> (8 * i)) & 0xffu);
  for (int i = 0; i < 8; ++i) h[5 + i] = static_cast<std::byte>((timestamp_ns >> (8 * i)) & 0xffu);
  return h;
}

ClientRequest parse_client_text(std::string_view text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    throw ProtocolError(std::string("client message: not JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw ProtocolError("client message: expected a JSON object with an 'op' field");
  const std::string op = string_field(j, "op", "client message");
  if (op == "subscribe") {
    Subscribe s;
    const json& a = array_field(j, "subscriptions", op);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = "subscribe.subscriptions[" + std::to_string(i) + "]";
      if (!a[i].is_object()) throw ProtocolError(where + ": expected an object {id, channelId}");
      s.subscriptions.push_back({u32_field(a[i], "id", where), u32_field(a[i], "channelId", where)});
    }
    return s;
  }
  if (op == "unsubscribe") return Unsubscribe{id_array(j, "subscriptionIds", op)};
  if (op == "advertise") {
    ClientAdvertise adv;
    const json& a = array_field(j, "channels", op);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = "advertise.channels[" + std::to_string(i) + "]";
      if (!a[i].is_object()) throw ProtocolError(where + ": expected an object {id, topic, encoding, schemaName}");
      ClientChannel c;
      c.id = u32_field(a[i], "id", where);
      c.topic = string_field(a[i], "topic", where);
      c.encoding = string_field(a[i], "encoding", where);
      c.schema_name = a[i].contains("schemaName") ? string_field(a[i], "schemaName", where) : std::string();
      adv.channels.push_back(std::move(c));
    }
    return adv;
  }
  if (op == "unadvertise") return ClientUnadvertise{id_array(j, "channelIds", op)};
  return UnsupportedOp{op};
}

ClientMessageData parse_client_binary(std::span<const std::byte> frame) {
  if (frame.empty()) throw ProtocolError("client binary message: empty");
  const auto opcode = std::to_integer<unsigned>(frame[0]);
  if (opcode != 0x01)
    throw ProtocolError("client binary message: opcode " + std::to_string(opcode) +
                        " not supported (expected 1, Client Message Data)");
  if (frame.size() < 5) throw ProtocolError("client binary message: shorter than its 5-byte header");
  ClientMessageData d;
  for (int i = 0; i < 4; ++i) d.channel_id |= std::to_integer<std::uint32_t>(frame[1 + i]) << (8 * i);
  d.payload = frame.subspan(5);
  return d;
}

}  // namespace tf::foxglove_ws
