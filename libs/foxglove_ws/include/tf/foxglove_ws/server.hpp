#pragma once
// A Foxglove WebSocket server (foxglove.websocket.v1) over Boost.Beast, with plain HTTP
// GET for a few static files on the same port (the browser page). One I/O thread owns
// the sockets; publish() may be called from any thread and never waits for a client:
// each client has an OutboundQueue, so a slow or stuck client loses its oldest samples
// per channel (counted, reported to it as a status message every report interval and
// logged) instead of holding the publisher or growing memory.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tf/foxglove_ws/protocol.hpp"

namespace tf::foxglove_ws {

struct HttpFile {
  std::string content_type;  ///< e.g. "text/html; charset=utf-8"
  std::string body;
};

struct ServerOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;  ///< 0: any free port (see Server::port())
  ServerInfo info;
  std::size_t per_channel_queue = 64;  ///< samples per subscription waiting for one client
  std::size_t control_queue = 256;     ///< JSON messages waiting for one client
  double drop_report_interval_s = 1.0;
  std::size_t max_client_message_bytes = 64 * 1024;
  /// Kernel send buffer of each client's socket (SO_SNDBUF). Fixed, not autotuned: what a
  /// stalled client can hold in the kernel stays small (Linux autotunes up to
  /// net.ipv4.tcp_wmem's maximum, 4 MiB, seconds of a flight), so its samples are dropped
  /// by the per-channel queues, counted and reported, instead of piling up there.
  int socket_send_buffer_bytes = 256 * 1024;
  std::size_t max_clients = 16;
  std::map<std::string, HttpFile> http_files;  ///< GET path -> file, e.g. "/"
  void validate() const;
};

/// A message a client published on one of its advertised channels.
struct ClientPublication {
  std::uint64_t client_id = 0;
  const ClientChannel* channel = nullptr;
  std::span<const std::byte> payload;
};

struct ServerCallbacks {
  /// A client advertises a channel: return an error text to refuse it (sent as a status).
  std::function<std::optional<std::string>(const ClientChannel&)> on_client_advertise;
  /// Data on an accepted client channel: return an error text to refuse it.
  std::function<std::optional<std::string>(const ClientPublication&)> on_client_message;
};

struct ServerStats {
  std::size_t clients = 0;
  std::uint64_t connections = 0;         ///< accepted WebSocket sessions, ever
  std::uint64_t messages_sent = 0;       ///< data messages written to sockets
  std::uint64_t messages_dropped = 0;    ///< data messages dropped for slow clients
  std::uint64_t client_messages = 0;     ///< client publications accepted
  std::uint64_t client_refused = 0;      ///< client publications or advertisements refused
  std::uint64_t protocol_errors = 0;     ///< malformed client messages
};

class Server {
 public:
  /// Binds and starts the I/O thread; throws std::runtime_error naming address and port.
  Server(ServerOptions options, ServerCallbacks callbacks);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const noexcept;

  /// Adds a channel (or replaces one with the same id) and tells every client.
  void advertise(const Channel& channel);
  void unadvertise(std::uint32_t channel_id);
  /// Queues the payload for every client subscribed to the channel (copied once).
  void publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::span<const std::byte> payload);
  /// Whether any client subscribes to the channel (lets a producer skip work).
  bool has_subscribers(std::uint32_t channel_id) const;

  ServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace tf::foxglove_ws
