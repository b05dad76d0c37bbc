#include "tf/foxglove_ws/server.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <utility>  // before Boost.Asio: its awaitable.hpp uses std::exchange without including it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <spdlog/spdlog.h>

#include "tf/foxglove_ws/outbound_queue.hpp"

namespace tf::foxglove_ws {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

void ServerOptions::validate() const {
  if (per_channel_queue == 0) throw std::invalid_argument("ServerOptions.per_channel_queue: expected at least 1");
  if (control_queue < 16) throw std::invalid_argument("ServerOptions.control_queue: expected at least 16");
  if (!(drop_report_interval_s > 0.0 && drop_report_interval_s <= 3600.0))
    throw std::invalid_argument("ServerOptions.drop_report_interval_s: expected (0, 3600] s");
  if (max_client_message_bytes < 1024) throw std::invalid_argument("ServerOptions.max_client_message_bytes: expected >= 1024");
  if (max_clients == 0) throw std::invalid_argument("ServerOptions.max_clients: expected at least 1");
  if (socket_send_buffer_bytes < 4096)
    throw std::invalid_argument("ServerOptions.socket_send_buffer_bytes: expected at least 4096");
}

namespace {

/// Whether the comma-separated Sec-WebSocket-Protocol list offers our subprotocol.
bool offers_subprotocol(std::string_view header) {
  std::size_t start = 0;
  while (start <= header.size()) {
    std::size_t end = header.find(',', start);
    if (end == std::string_view::npos) end = header.size();
    std::string_view item = header.substr(start, end - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == kSubprotocol) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

class Session;

struct Server::Impl : std::enable_shared_from_this<Server::Impl> {
  Impl(ServerOptions o, ServerCallbacks c) : options(std::move(o)), callbacks(std::move(c)), acceptor(io), timer(io) {}

  ServerOptions options;
  ServerCallbacks callbacks;
  asio::io_context io;
  tcp::acceptor acceptor;
  asio::steady_timer timer;
  std::thread thread;

  // Everything below is guarded by `mutex` (the I/O thread and publishers share it).
  mutable std::mutex mutex;
  std::map<std::uint32_t, Channel> channels;
  std::map<std::uint64_t, std::shared_ptr<Session>> sessions;
  std::uint64_t next_client_id = 1;
  ServerStats totals;

  void start();
  void accept();
  void report_drops();
  void broadcast_control_locked(const std::string& json);
};

/// One connection: first an HTTP request, then (on upgrade) a WebSocket session.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(std::shared_ptr<Server::Impl> server, tcp::socket socket)
      : server_(std::move(server)), http_stream_(std::move(socket)),
        queue_(server_->options.per_channel_queue, server_->options.control_queue) {}

  void start() {
    http_stream_.expires_after(std::chrono::seconds(30));
    http::async_read(http_stream_, read_buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_request(ec); });
  }

  std::uint64_t id() const noexcept { return id_; }
  std::string remote() const { return remote_; }

  // ---- called with the server mutex held -------------------------------------------
  OutboundQueue& queue_locked() { return queue_; }
  /// The client's subscription to a channel, if any.
  std::optional<std::uint32_t> subscription_of_locked(std::uint32_t channel_id) const {
    const auto it = by_channel_.find(channel_id);
    if (it == by_channel_.end()) return std::nullopt;
    return it->second;
  }
  void drop_channel_locked(std::uint32_t channel_id) {
    if (const auto it = by_channel_.find(channel_id); it != by_channel_.end()) {
      subscriptions_.erase(it->second);
      by_channel_.erase(it);
    }
    queue_.forget_channel(channel_id);
  }
  /// Makes sure the writer runs soon (from any thread).
  void wake_locked() {
    if (writing_ || wake_posted_ || closing_) return;
    wake_posted_ = true;
    asio::post(server_->io, [self = shared_from_this()] {
      {
        std::lock_guard lock(self->server_->mutex);
        self->wake_posted_ = false;
      }
      self->write_next();
    });
  }
  /// Queues a control message; a client too far behind to take one is disconnected.
  void control_locked(std::string json) {
    if (!queue_.push_control(std::move(json))) {
      if (!closing_) spdlog::warn("viewer client {} ({}): not reading; disconnecting", id_, remote_);
      close_locked();
      return;
    }
    wake_locked();
  }
  void close_locked() {
    if (closing_) return;
    closing_ = true;
    asio::post(server_->io, [self = shared_from_this()] { self->shutdown(); });
  }
  std::uint64_t sent_locked() const noexcept { return sent_; }

 private:
  void on_request(beast::error_code ec) {
    if (ec) return;  // closed or timed out before a request: nothing to clean up
    beast::error_code rec;
    const auto endpoint = http_stream_.socket().remote_endpoint(rec);
    remote_ = rec ? "?" : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
    if (websocket::is_upgrade(request_)) {
      upgrade();
      return;
    }
    serve_http();
  }

  void serve_http() {
    auto response = std::make_shared<http::response<http::string_body>>();
    response->version(request_.version());
    response->keep_alive(false);
    response->set(http::field::server, "trustfly-viewer");
    const std::string target(request_.target());
    const std::string path = target.substr(0, target.find('?'));
    const auto& files = server_->options.http_files;
    if (request_.method() != http::verb::get && request_.method() != http::verb::head) {
      response->result(http::status::method_not_allowed);
      response->set(http::field::content_type, "text/plain");
      response->body() = "only GET\n";
    } else if (const auto it = files.find(path); it != files.end()) {
      response->result(http::status::ok);
      response->set(http::field::content_type, it->second.content_type);
      response->set(http::field::cache_control, "no-store");
      if (request_.method() == http::verb::get) response->body() = it->second.body;
    } else {
      response->result(http::status::not_found);
      response->set(http::field::content_type, "text/plain");
      response->body() = "not found: " + path + "\n";
    }
    response->prepare_payload();
    http::async_write(http_stream_, *response,
                      [self = shared_from_this(), response](beast::error_code, std::size_t) {
                        beast::error_code ignored;
                        self->http_stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      });
  }

  void refuse_upgrade(std::string text) {
    auto response = std::make_shared<http::response<http::string_body>>(http::status::bad_request, request_.version());
    response->set(http::field::content_type, "text/plain");
    response->keep_alive(false);
    response->body() = std::move(text);
    response->prepare_payload();
    http::async_write(http_stream_, *response, [self = shared_from_this(), response](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->http_stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  void upgrade() {
    const auto offered = request_[http::field::sec_websocket_protocol];
    if (!offers_subprotocol(std::string_view(offered.data(), offered.size()))) {
      spdlog::warn("viewer: refused a WebSocket from {} that did not offer subprotocol {}", remote_, kSubprotocol);
      refuse_upgrade("expected the WebSocket subprotocol " + std::string(kSubprotocol) + "\n");
      return;
    }
    {
      std::lock_guard lock(server_->mutex);
      if (server_->sessions.size() >= server_->options.max_clients) {
        spdlog::warn("viewer: refused a client from {}: {} clients already", remote_, server_->options.max_clients);
        refuse_upgrade("too many clients\n");
        return;
      }
    }
    http_stream_.expires_never();
    ws_.emplace(std::move(http_stream_));
    ws_->set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_->set_option(websocket::stream_base::decorator([](websocket::response_type& r) {
      r.set(http::field::sec_websocket_protocol, std::string(kSubprotocol));
      r.set(http::field::server, "trustfly-viewer");
    }));
    ws_->read_message_max(server_->options.max_client_message_bytes);
    ws_->async_accept(request_, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void on_accept(beast::error_code ec) {
    if (ec) {
      spdlog::warn("viewer: WebSocket handshake with {} failed: {}", remote_, ec.message());
      return;
    }
    std::lock_guard lock(server_->mutex);
    id_ = server_->next_client_id++;
    server_->sessions.emplace(id_, shared_from_this());
    ++server_->totals.connections;
    queue_.push_control(server_info_json(server_->options.info));
    std::vector<Channel> list;
    for (const auto& [cid, c] : server_->channels) list.push_back(c);
    if (!list.empty()) queue_.push_control(advertise_json(list));
    spdlog::info("viewer client {} connected from {} ({} client(s))", id_, remote_, server_->sessions.size());
    wake_locked();
    read_next();
  }

  void read_next() {
    ws_->async_read(read_buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->shutdown();
        return;
      }
      self->on_message();
      self->read_buffer_.consume(self->read_buffer_.size());
      self->read_next();
    });
  }

  void status(StatusLevel level, const std::string& message) {
    std::lock_guard lock(server_->mutex);
    control_locked(status_json(level, message));
  }

  void on_message() {
    const auto data = read_buffer_.cdata();
    const std::span<const std::byte> bytes(static_cast<const std::byte*>(data.data()), data.size());
    try {
      if (ws_->got_text()) {
        handle(parse_client_text(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())));
      } else {
        handle(parse_client_binary(bytes));
      }
    } catch (const std::exception& e) {  // ProtocolError, or anything else a client's bytes provoked
      {
        std::lock_guard lock(server_->mutex);
        ++server_->totals.protocol_errors;
      }
      spdlog::warn("viewer client {}: {}", id_, e.what());
      status(StatusLevel::kError, e.what());
    }
  }

  void handle(const ClientRequest& request) {
    if (const auto* s = std::get_if<Subscribe>(&request)) {
      std::lock_guard lock(server_->mutex);
      for (const auto& e : s->subscriptions) {
        if (!server_->channels.count(e.channel_id)) {
          control_locked(status_json(StatusLevel::kWarning, "subscribe: no channel " + std::to_string(e.channel_id)));
        } else if (subscriptions_.count(e.subscription_id)) {
          control_locked(status_json(StatusLevel::kError,
                                     "subscribe: subscription id " + std::to_string(e.subscription_id) + " in use"));
        } else if (by_channel_.count(e.channel_id)) {
          control_locked(status_json(StatusLevel::kError,
                                     "subscribe: already subscribed to channel " + std::to_string(e.channel_id)));
        } else {
          subscriptions_[e.subscription_id] = e.channel_id;
          by_channel_[e.channel_id] = e.subscription_id;
        }
      }
    } else if (const auto* u = std::get_if<Unsubscribe>(&request)) {
      std::lock_guard lock(server_->mutex);
      for (const std::uint32_t sub : u->subscription_ids) {
        if (const auto it = subscriptions_.find(sub); it != subscriptions_.end()) drop_channel_locked(it->second);
      }
    } else if (const auto* a = std::get_if<ClientAdvertise>(&request)) {
      advertise(*a);
    } else if (const auto* ua = std::get_if<ClientUnadvertise>(&request)) {
      for (const std::uint32_t id : ua->channel_ids) client_channels_.erase(id);
    } else if (const auto* un = std::get_if<UnsupportedOp>(&request)) {
      status(StatusLevel::kWarning, "op '" + un->op + "' is not supported by this server");
    }
  }

  bool client_publish_allowed() const {
    const auto& caps = server_->options.info.capabilities;
    return std::find(caps.begin(), caps.end(), "clientPublish") != caps.end();
  }

  void refused(const std::string& text) {
    {
      std::lock_guard lock(server_->mutex);
      ++server_->totals.client_refused;
    }
    spdlog::warn("viewer client {}: refused: {}", id_, text);
    status(StatusLevel::kError, text);
  }

  void advertise(const ClientAdvertise& a) {
    for (const ClientChannel& c : a.channels) {
      if (!client_publish_allowed()) {
        refused("advertise of '" + c.topic + "': this viewer does not accept publishing (capability clientPublish off)");
        continue;
      }
      if (client_channels_.size() >= 64 && !client_channels_.count(c.id)) {
        refused("advertise of '" + c.topic + "': too many client channels");
        continue;
      }
      std::optional<std::string> error;
      try {
        if (server_->callbacks.on_client_advertise) error = server_->callbacks.on_client_advertise(c);
      } catch (const std::exception& e) {  // a handler's failure refuses the message, never ends the server
        error = std::string("internal error: ") + e.what();
      }
      if (error) {
        refused("advertise of '" + c.topic + "': " + *error);
        continue;
      }
      client_channels_[c.id] = c;
    }
  }

  void handle(const ClientMessageData& d) {
    const auto it = client_channels_.find(d.channel_id);
    if (it == client_channels_.end()) {
      refused("message on client channel " + std::to_string(d.channel_id) + ", which was not advertised (or refused)");
      return;
    }
    std::optional<std::string> error;
    try {
      if (server_->callbacks.on_client_message) {
        error = server_->callbacks.on_client_message(ClientPublication{id_, &it->second, d.payload});
      } else {
        error = "no handler for client messages";
      }
    } catch (const std::exception& e) {  // a handler's failure refuses the message, never ends the server
      error = std::string("internal error: ") + e.what();
    }
    if (error) {
      refused("message on '" + it->second.topic + "': " + *error);
      return;
    }
    std::lock_guard lock(server_->mutex);
    ++server_->totals.client_messages;
  }

  void write_next() {
    std::unique_lock lock(server_->mutex);
    if (writing_ || closing_ || !ws_) return;
    auto next = queue_.pop();
    if (!next) return;
    writing_ = true;
    in_flight_ = std::move(*next);
    lock.unlock();
    auto done = [self = shared_from_this()](beast::error_code ec, std::size_t) {
      {
        std::lock_guard relock(self->server_->mutex);
        self->writing_ = false;
        if (!ec && std::holds_alternative<DataMessage>(self->in_flight_)) {
          ++self->sent_;
          ++self->server_->totals.messages_sent;
        }
        self->in_flight_ = std::string();
      }
      if (ec) {
        self->shutdown();
        return;
      }
      self->write_next();
    };
    if (auto* text = std::get_if<std::string>(&in_flight_)) {
      ws_->text(true);
      ws_->async_write(asio::buffer(*text), std::move(done));
    } else {
      const auto& m = std::get<DataMessage>(in_flight_);
      header_ = message_data_header(m.subscription_id, m.timestamp_ns);
      const std::array<asio::const_buffer, 2> buffers{asio::buffer(header_), asio::buffer(*m.payload)};
      ws_->binary(true);
      ws_->async_write(buffers, std::move(done));
    }
  }

  /// Leaves the session table; the socket closes when the last handler lets go.
  void shutdown() {
    bool was_registered = false;
    std::size_t left = 0;
    std::uint64_t dropped = 0, sent = 0;
    {
      std::lock_guard lock(server_->mutex);
      closing_ = true;
      was_registered = server_->sessions.erase(id_) > 0;
      left = server_->sessions.size();
      dropped = queue_.total_dropped();
      for (const auto& [channel, n] : queue_.take_new_drops()) server_->totals.messages_dropped += n;
      sent = sent_;
    }
    if (ws_) {
      beast::error_code ignored;
      beast::get_lowest_layer(*ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
      beast::get_lowest_layer(*ws_).socket().close(ignored);
    }
    if (was_registered)
      spdlog::info("viewer client {} ({}) left: {} messages sent, {} dropped ({} client(s) left)", id_, remote_, sent,
                   dropped, left);
  }

  std::shared_ptr<Server::Impl> server_;
  beast::tcp_stream http_stream_;
  std::optional<websocket::stream<beast::tcp_stream>> ws_;
  beast::flat_buffer read_buffer_;
  http::request<http::string_body> request_;
  std::string remote_ = "?";
  std::uint64_t id_ = 0;
  std::map<std::uint32_t, ClientChannel> client_channels_;  // I/O thread only
  Outbound in_flight_;
  std::array<std::byte, kMessageDataHeaderSize> header_{};
  // Guarded by the server mutex:
  OutboundQueue queue_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  // subscription id -> channel id
  std::map<std::uint32_t, std::uint32_t> by_channel_;     // channel id -> subscription id
  bool writing_ = false;
  bool wake_posted_ = false;
  bool closing_ = false;
  std::uint64_t sent_ = 0;
};

void Server::Impl::start() {
  beast::error_code ec;
  const auto address = asio::ip::make_address(options.address, ec);
  if (ec) throw std::runtime_error("viewer address '" + options.address + "': " + ec.message());
  const tcp::endpoint endpoint(address, options.port);
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + options.address + ":" + std::to_string(options.port) + ": " +
                             ec.message());
  accept();
  report_drops();
  thread = std::thread([self = shared_from_this()] { self->io.run(); });
}

void Server::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) {
      socket.set_option(tcp::no_delay(true), ec);
      if (!ec) socket.set_option(asio::socket_base::send_buffer_size(self->options.socket_send_buffer_bytes), ec);
      std::make_shared<Session>(self, std::move(socket))->start();
    }
    self->accept();
  });
}

void Server::Impl::report_drops() {
  timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.drop_report_interval_s)));
  timer.async_wait([self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    {
      std::lock_guard lock(self->mutex);
      for (auto& [id, session] : self->sessions) {
        const auto drops = session->queue_locked().take_new_drops();
        if (drops.empty()) continue;
        std::string text = "client not keeping up: dropped";
        std::uint64_t total = 0;
        for (const auto& [channel, n] : drops) {
          const auto c = self->channels.find(channel);
          text += " " + std::to_string(n) + " on " + (c != self->channels.end() ? c->second.topic : "?") + ";";
          total += n;
        }
        text += " (" + std::to_string(session->queue_locked().total_dropped()) + " in all; the newest " +
                std::to_string(self->options.per_channel_queue) + " per channel are kept)";
        self->totals.messages_dropped += total;
        spdlog::warn("viewer client {} ({}): {}", id, session->remote(), text);
        session->control_locked(status_json(StatusLevel::kWarning, text, "trustfly.viewer.dropped"));
      }
    }
    self->report_drops();
  });
}

void Server::Impl::broadcast_control_locked(const std::string& json) {
  for (auto& [id, session] : sessions) session->control_locked(json);
}

Server::Server(ServerOptions options, ServerCallbacks callbacks) {
  options.validate();
  impl_ = std::make_shared<Impl>(std::move(options), std::move(callbacks));
  impl_->start();
}

Server::~Server() {
  asio::post(impl_->io, [impl = impl_] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    impl->timer.cancel();
    std::vector<std::shared_ptr<Session>> open;
    {
      std::lock_guard lock(impl->mutex);
      for (auto& [id, s] : impl->sessions) open.push_back(s);
    }
    for (auto& s : open) {
      std::lock_guard lock(impl->mutex);
      s->close_locked();
    }
  });
  // Let the closes run briefly, then stop whatever is still pending.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
  // Break the session <-> server cycle left by handlers that never ran.
  std::lock_guard lock(impl_->mutex);
  impl_->sessions.clear();
}

std::uint16_t Server::port() const noexcept {
  beast::error_code ec;
  const auto endpoint = impl_->acceptor.local_endpoint(ec);
  return ec ? 0 : endpoint.port();
}

void Server::advertise(const Channel& channel) {
  std::lock_guard lock(impl_->mutex);
  impl_->channels[channel.id] = channel;
  impl_->broadcast_control_locked(advertise_json(std::span<const Channel>(&channel, 1)));
}

void Server::unadvertise(std::uint32_t channel_id) {
  std::lock_guard lock(impl_->mutex);
  if (impl_->channels.erase(channel_id) == 0) return;
  for (auto& [id, session] : impl_->sessions) session->drop_channel_locked(channel_id);
  impl_->broadcast_control_locked(unadvertise_json(std::span<const std::uint32_t>(&channel_id, 1)));
}

bool Server::has_subscribers(std::uint32_t channel_id) const {
  std::lock_guard lock(impl_->mutex);
  for (const auto& [id, session] : impl_->sessions)
    if (session->subscription_of_locked(channel_id)) return true;
  return false;
}

void Server::publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::span<const std::byte> payload) {
  std::lock_guard lock(impl_->mutex);
  SharedPayload shared;
  for (auto& [id, session] : impl_->sessions) {
    const auto sub = session->subscription_of_locked(channel_id);
    if (!sub) continue;
    if (!shared) shared = std::make_shared<const std::vector<std::byte>>(payload.begin(), payload.end());
    session->queue_locked().push_data(DataMessage{channel_id, *sub, timestamp_ns, shared});
    session->wake_locked();
  }
}

ServerStats Server::stats() const {
  std::lock_guard lock(impl_->mutex);
  ServerStats s = impl_->totals;
  s.clients = impl_->sessions.size();
  return s;
}

}  // namespace tf::foxglove_ws
