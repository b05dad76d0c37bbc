#pragma once
// The Foxglove WebSocket protocol, subprotocol `foxglove.websocket.v1`, as plain data: the
// server's JSON messages (serverInfo, advertise, unadvertise, status), the binary Message
// Data frame, and the client's messages parsed into structs. No sockets, no DDS.
// Field names follow the protocol's spec (foxglove/ws-protocol docs/spec.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace tf::foxglove_ws {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

/// A malformed or unsupported client message; the text says which field and what was expected.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A channel the server advertises.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         ///< e.g. "cdr"
  std::string schema_name;      ///< e.g. "trustfly::VehicleState"
  std::string schema;           ///< schema text (OMG IDL for "omgidl")
  std::string schema_encoding;  ///< e.g. "omgidl"
};

enum class StatusLevel : int { kInfo = 0, kWarning = 1, kError = 2 };

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;         ///< e.g. {"clientPublish"}
  std::vector<std::string> supported_encodings;  ///< for client publishing, e.g. {"json"}
  std::map<std::string, std::string> metadata;
  std::string session_id;
};

std::string server_info_json(const ServerInfo& info);
std::string advertise_json(std::span<const Channel> channels);
std::string unadvertise_json(std::span<const std::uint32_t> channel_ids);
/// `id` empty: no id field (a status that does not replace an earlier one).
std::string status_json(StatusLevel level, std::string_view message, std::string_view id = {});

/// Message Data (server -> client): opcode 0x01, uint32 subscription id, uint64 timestamp
/// in ns, then the payload; integers little endian. The header alone, so the payload can
/// be sent from the one buffer shared by every subscriber.
inline constexpr std::size_t kMessageDataHeaderSize = 13;
std::array<std::byte, kMessageDataHeaderSize> message_data_header(std::uint32_t subscription_id,
                                                                  std::uint64_t timestamp_ns);

// ---- client -> server ------------------------------------------------------------------

struct Subscribe {
  struct Entry {
    std::uint32_t subscription_id;
    std::uint32_t channel_id;
  };
  std::vector<Entry> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
/// A channel the client advertises for publishing (capability clientPublish).
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;
  std::string schema_name;
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
/// An op this server does not implement (parameters, services, ...): named, not an error.
struct UnsupportedOp {
  std::string op;
};
using ClientRequest = std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, UnsupportedOp>;

/// Parses a client text message; throws ProtocolError naming the field that is wrong.
ClientRequest parse_client_text(std::string_view text);

/// Client Message Data: opcode 0x01, uint32 channel id, payload.
struct ClientMessageData {
  std::uint32_t channel_id = 0;
  std::span<const std::byte> payload;
};
/// Parses a client binary message; throws ProtocolError for another opcode or a short frame.
ClientMessageData parse_client_binary(std::span<const std::byte> frame);

}  // namespace tf::foxglove_ws
