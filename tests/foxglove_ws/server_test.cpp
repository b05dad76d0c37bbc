// The server against a real WebSocket client (Boost.Beast) over loopback: the handshake
// with the subprotocol, serverInfo and advertise, subscriptions and Message Data frames,
// a stuck client that costs drops instead of blocking, client publishing, and HTTP GET.
#include <gtest/gtest.h>

#include <utility>  // before Boost.Asio (its awaitable.hpp needs std::exchange)

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "tf/foxglove_ws/server.hpp"

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;
using namespace tf::foxglove_ws;

namespace {

class Client {
 public:
  explicit Client(std::uint16_t port, std::string subprotocol = std::string(kSubprotocol)) : ws_(io_) {
    ws_.next_layer().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    ws_.set_option(websocket::stream_base::decorator(
        [subprotocol](websocket::request_type& r) { r.set(http::field::sec_websocket_protocol, subprotocol); }));
    websocket::response_type response;
    ws_.handshake(response, "127.0.0.1", "/");
    accepted_subprotocol = std::string(response[http::field::sec_websocket_protocol]);
  }
  /// The next message: (is_text, bytes).
  std::pair<bool, std::string> read() {
    beast::flat_buffer b;
    ws_.read(b);
    return {ws_.got_text(), beast::buffers_to_string(b.data())};
  }
  json read_json() {
    auto [text, bytes] = read();
    EXPECT_TRUE(text);
    return json::parse(bytes);
  }
  /// Reads until a JSON message with this op.
  json read_op(const std::string& op) {
    while (true) {
      auto [text, bytes] = read();
      if (!text) continue;
      json j = json::parse(bytes);
      if (j["op"] == op) return j;
    }
  }
  void send_text(const std::string& s) {
    ws_.text(true);
    ws_.write(asio::buffer(s));
  }
  void send_binary(const std::string& s) {
    ws_.binary(true);
    ws_.write(asio::buffer(s));
  }
  std::string accepted_subprotocol;

 private:
  asio::io_context io_;
  websocket::stream<tcp::socket> ws_;
};

ServerOptions local_options() {
  ServerOptions o;
  o.port = 0;
  o.info.name = "test";
  o.drop_report_interval_s = 0.05;
  return o;
}

Channel channel(std::uint32_t id, std::string topic) {
  return Channel{id, std::move(topic), "cdr", "trustfly::VehicleState", "module trustfly {};", "omgidl"};
}

std::string payload_of(std::uint64_t i) { return "sample-" + std::to_string(i); }
std::span<const std::byte> bytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

/// Publishes until the server has handed `count` messages to sockets (the client's
/// subscription reaches the server asynchronously: samples before it are not for it).
void wait_until_subscribed(Server& server, std::uint32_t channel) {
  while (!server.has_subscribers(channel)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace

TEST(FoxgloveServer, HandshakeServerInfoAdvertiseAndData) {
  Server server(local_options(), {});
  server.advertise(channel(1, "trustfly/state/true"));
  Client c(server.port());
  EXPECT_EQ(c.accepted_subprotocol, kSubprotocol);
  const json info = c.read_json();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array());
  const json adv = c.read_json();
  EXPECT_EQ(adv["op"], "advertise");
  EXPECT_EQ(adv["channels"][0]["topic"], "trustfly/state/true");
  c.send_text(R"({"op":"subscribe","subscriptions":[{"id":9,"channelId":1}]})");
  wait_until_subscribed(server, 1);
  for (std::uint64_t i = 0; i < 20; ++i) server.publish(1, 1000 + i, bytes(payload_of(i)));
  for (std::uint64_t i = 0; i < 20; ++i) {
    auto [text, frame] = c.read();
    ASSERT_FALSE(text);
    ASSERT_EQ(frame.size(), kMessageDataHeaderSize + payload_of(i).size());
    EXPECT_EQ(frame[0], '\x01');
    std::uint32_t sub = 0;
    std::uint64_t ts = 0;
    for (int k = 0; k < 4; ++k) sub |= std::uint32_t{static_cast<unsigned char>(frame[1 + k])} << (8 * k);
    for (int k = 0; k < 8; ++k) ts |= std::uint64_t{static_cast<unsigned char>(frame[5 + k])} << (8 * k);
    EXPECT_EQ(sub, 9u);
    EXPECT_EQ(ts, 1000 + i);
    EXPECT_EQ(frame.substr(kMessageDataHeaderSize), payload_of(i));
  }
  server.unadvertise(1);
  EXPECT_EQ(c.read_op("unadvertise")["channelIds"], json::array({1}));
  EXPECT_FALSE(server.has_subscribers(1));
}

TEST(FoxgloveServer, RefusesAWebSocketWithoutTheSubprotocol) {
  Server server(local_options(), {});
  EXPECT_THROW(Client(server.port(), "other.protocol"), boost::system::system_error);
  Client ok(server.port());  // the server is still fine
  EXPECT_EQ(ok.read_json()["op"], "serverInfo");
}

TEST(FoxgloveServer, AStuckClientGetsDropsAndAStatusNotABlockedPublisher) {
  ServerOptions o = local_options();
  o.per_channel_queue = 8;
  Server server(o, {});
  server.advertise(channel(1, "a"));
  Client stuck(server.port());
  stuck.read_op("advertise");
  stuck.send_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  wait_until_subscribed(server, 1);
  // Far more than the socket buffers hold: the client reads nothing meanwhile.
  const std::string big(16 * 1024, 'x');
  constexpr std::uint64_t kPublished = 4000;
  for (std::uint64_t i = 0; i < kPublished; ++i) server.publish(1, i, bytes(big));
  // Every publish returned. The client now reads: a status names the drops.
  const json status = stuck.read_op("status");
  EXPECT_EQ(status["level"], 1);
  EXPECT_EQ(status["id"], "trustfly.viewer.dropped");
  EXPECT_NE(status["message"].get<std::string>().find("dropped"), std::string::npos);
  const ServerStats s = server.stats();
  EXPECT_GT(s.messages_dropped, 0u);
  // What is not dropped was sent or is still queued: at most the queue depth.
  EXPECT_LE(kPublished - s.messages_dropped - s.messages_sent, o.per_channel_queue + 1);
}

TEST(FoxgloveServer, ClientPublishOnlyWithTheCapability) {
  std::vector<std::string> received;
  ServerCallbacks cb;
  cb.on_client_advertise = [](const ClientChannel& c) -> std::optional<std::string> {
    if (c.topic != "ok") return "not this topic";
    return std::nullopt;
  };
  cb.on_client_message = [&](const ClientPublication& p) -> std::optional<std::string> {
    std::string text(reinterpret_cast<const char*>(p.payload.data()), p.payload.size());
    if (text == "bad") return "bad payload";
    if (text == "throw") throw std::runtime_error("handler failed");
    received.push_back(text);
    return std::nullopt;
  };
  {
    Server off(local_options(), cb);
    Client c(off.port());
    c.read_json();
    c.send_text(R"({"op":"advertise","channels":[{"id":1,"topic":"ok","encoding":"json","schemaName":""}]})");
    const json st = c.read_op("status");
    EXPECT_EQ(st["level"], 2);
    EXPECT_NE(st["message"].get<std::string>().find("clientPublish"), std::string::npos);
    EXPECT_EQ(off.stats().client_refused, 1u);
  }
  ServerOptions o = local_options();
  o.info.capabilities = {"clientPublish"};
  o.info.supported_encodings = {"json"};
  Server on(o, cb);
  Client c(on.port());
  EXPECT_EQ(c.read_json()["capabilities"], json::array({"clientPublish"}));
  c.send_text(R"({"op":"advertise","channels":[{"id":1,"topic":"ok","encoding":"json"},{"id":2,"topic":"no","encoding":"json"}]})");
  EXPECT_NE(c.read_op("status")["message"].get<std::string>().find("not this topic"), std::string::npos);
  c.send_binary(std::string("\x01\x01\x00\x00\x00", 5) + "good");
  c.send_binary(std::string("\x01\x01\x00\x00\x00", 5) + "bad");
  EXPECT_NE(c.read_op("status")["message"].get<std::string>().find("bad payload"), std::string::npos);
  c.send_binary(std::string("\x01\x01\x00\x00\x00", 5) + "throw");  // refused; the server lives on
  EXPECT_NE(c.read_op("status")["message"].get<std::string>().find("internal error: handler failed"), std::string::npos);
  c.send_binary(std::string("\x01\x02\x00\x00\x00", 5) + "on the refused channel");
  EXPECT_NE(c.read_op("status")["message"].get<std::string>().find("not advertised"), std::string::npos);
  c.send_text("{\"op\":\"subscribe\"}");
  EXPECT_NE(c.read_op("status")["message"].get<std::string>().find("subscriptions"), std::string::npos);
  // Client messages are handled in order on the server's thread: all are in by now.
  ASSERT_EQ(received, std::vector<std::string>{"good"});
  const ServerStats s = on.stats();
  EXPECT_EQ(s.client_messages, 1u);
  EXPECT_EQ(s.client_refused, 4u);  // advertise "no", "bad", "throw", channel 2
  EXPECT_EQ(s.protocol_errors, 1u);
}

TEST(FoxgloveServer, ServesHttpFilesAndNotFound) {
  ServerOptions o = local_options();
  o.http_files["/"] = HttpFile{"text/html; charset=utf-8", "<html>hi</html>"};
  Server server(o, {});
  auto get = [&](const std::string& target) {
    asio::io_context io;
    beast::tcp_stream s(io);
    s.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), server.port()));
    http::request<http::empty_body> req(http::verb::get, target, 11);
    req.set(http::field::host, "127.0.0.1");
    http::write(s, req);
    beast::flat_buffer b;
    http::response<http::string_body> res;
    http::read(s, b, res);
    return res;
  };
  const auto page = get("/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_EQ(page.body(), "<html>hi</html>");
  EXPECT_EQ(page[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_EQ(get("/nope").result(), http::status::not_found);
}

TEST(FoxgloveServer, BindErrorNamesAddressAndPort) {
  Server first(local_options(), {});
  ServerOptions o = local_options();
  o.port = first.port();
  try {
    Server second(o, {});
    ADD_FAILURE() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
}
