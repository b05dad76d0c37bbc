// trustfly-viewer: a live view of a running trustfly flight. Joins the DDS domain as a
// reader of every trustfly topic and serves the samples, raw CDR as received, over the
// Foxglove WebSocket protocol (foxglove.websocket.v1) with our IDL as each channel's
// `omgidl` schema, so Foxglove shows the flight as it does a recorded MCAP file. The same
// port serves a browser page (GET /) with the top view, altitude, tracking error and the
// controller's and learner's state. With --allow-publish, clients may steer: setpoints
// and the ground-effect model (docs/viewer.md).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "steering.hpp"
#include "tf/core/logging.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/foxglove_ws/server.hpp"
#include "tf/service/service_runtime.hpp"
#include "topic_streams.hpp"
#include "web_page.hpp"
#include "tf/service/cli_checks.hpp"

namespace {

using namespace tf;
using Clock = std::chrono::steady_clock;

struct ViewerOptions {
  std::uint32_t domain_id = 0;
  std::string dds_config;
  std::string log_level = "info";
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;
  std::string port_file;
  bool allow_publish = false;
  std::size_t queue_depth = 64;
  std::uint32_t vehicle_id = 1;
  double max_duration_s = 0.0;
  double status_interval_s = 5.0;
  std::string stats_path;
  // Accepted from `trustfly up` like every service (deploy/README.md); the viewer shows
  // whatever flies on the domain and needs none of them.
  std::string scenario, mode;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s, peer_timeout_s;
};

bool is_loopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address == "localhost";
}

/// Publishes checked client messages on DDS. The writers exist from the start, so that
/// discovery has matched the controller's and the disturbance service's readers long
/// before a client publishes (a volatile sample written before the match is lost).
class Steering {
 public:
  Steering(const dds::Participant& participant, std::uint32_t vehicle_id)
      : vehicle_id_(vehicle_id), setpoints_(participant, dds::topic_spec("reference_setpoint")),
        selections_(participant, dds::topic_spec("ground_effect_selection")) {}

  std::optional<std::string> accept_channel(const foxglove_ws::ClientChannel& c) const {
    if (!viewer::is_steering_topic(c.topic))
      return "only trustfly/reference/setpoint and trustfly/disturbance/ground_effect_selection can be published";
    if (c.encoding != "json") return "encoding '" + c.encoding + "': expected json";
    const auto* spec = dds::find_topic_by_name(c.topic);
    if (!c.schema_name.empty() && c.schema_name != spec->type_name)
      return "schemaName '" + c.schema_name + "': expected " + std::string(spec->type_name);
    return std::nullopt;
  }

  std::optional<std::string> publish(const foxglove_ws::ClientPublication& p) {
    try {
      const std::string_view text(reinterpret_cast<const char*>(p.payload.data()), p.payload.size());
      auto message = viewer::parse_steering_json(p.channel->topic, text, vehicle_id_);
      const std::int64_t now = core::wall_time_ns();
      if (auto* s = std::get_if<trustfly_ReferenceSetpoint>(&message)) {
        if (setpoints_.matched_status().current_count == 0)
          throw std::invalid_argument("no reader of trustfly/reference/setpoint on the domain (is a controller running?)");
        s->step = ++setpoints_sent_;
        s->source_wall_time_ns = now;
        setpoints_.write(*s, now);
        spdlog::info("client {}: setpoint #{} for vehicle {}: mode {}, position NED ({}, {}, {}) m", p.client_id,
                     setpoints_sent_, s->vehicle_id, static_cast<int>(s->mode), s->position_ned_m[0],
                     s->position_ned_m[1], s->position_ned_m[2]);
      } else {
        auto& g = std::get<trustfly_GroundEffectSelection>(message);
        g.step = ++selections_sent_;
        g.source_wall_time_ns = now;
        selections_.write(g, now);  // transient-local: a disturbance service started later gets it too
        spdlog::info("client {}: ground-effect model {} for vehicle {}", p.client_id, static_cast<int>(g.model),
                     g.vehicle_id);
      }
      return std::nullopt;
    } catch (const std::invalid_argument& e) {
      ++refused_;
      return e.what();
    }
  }
  std::uint64_t refused() const { return refused_; }
  std::uint64_t published() const { return setpoints_sent_ + selections_sent_; }

 private:
  std::uint32_t vehicle_id_;
  dds::Writer<trustfly_ReferenceSetpoint> setpoints_;
  dds::Writer<trustfly_GroundEffectSelection> selections_;
  std::uint64_t setpoints_sent_ = 0, selections_sent_ = 0, refused_ = 0;
};

int run(const ViewerOptions& o) {
  if (!is_loopback(o.address))
    spdlog::warn("listening on {} (not loopback): anyone who can reach this address sees the flight{}", o.address,
                 o.allow_publish ? " and can steer it" : "");
  dds::Participant participant({o.domain_id, o.dds_config});
  service::Heartbeat heartbeat(participant, "viewer", o.vehicle_id);
  std::optional<Steering> steering;
  if (o.allow_publish) steering.emplace(participant, o.vehicle_id);

  foxglove_ws::ServerOptions so;
  so.address = o.address;
  so.port = o.port;
  so.per_channel_queue = o.queue_depth;
  so.info.name = "trustfly-viewer";
  if (o.allow_publish) {
    so.info.capabilities = {"clientPublish"};
    so.info.supported_encodings = {"json"};
  }
  so.info.metadata = {{"dds_domain", std::to_string(o.domain_id)}, {"timestamps", "DDS source timestamp, ns"}};
  so.info.session_id = std::to_string(core::wall_time_ns());
  so.http_files = viewer::web_files();
  foxglove_ws::ServerCallbacks callbacks;
  // Client messages are handled on the server's I/O thread only, so Steering needs no lock.
  if (steering) {
    callbacks.on_client_advertise = [&](const foxglove_ws::ClientChannel& c) { return steering->accept_channel(c); };
    callbacks.on_client_message = [&](const foxglove_ws::ClientPublication& p) { return steering->publish(p); };
  }
  foxglove_ws::Server server(so, callbacks);
  viewer::TopicStreams streams(participant, server);

  const std::string url = "ws://" + o.address + ":" + std::to_string(server.port());
  spdlog::info("serving DDS domain {} at {} (Foxglove: Open connection -> Foxglove WebSocket) and http://{}:{}/ {}",
               o.domain_id, url, o.address, server.port(), o.allow_publish ? "(steering allowed)" : "(view only)");
  if (!o.port_file.empty()) {
    const std::string tmp = o.port_file + ".tmp";
    std::ofstream(tmp) << server.port() << "\n";
    std::filesystem::rename(tmp, o.port_file);
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_RUNNING, url);

  const auto started = Clock::now();
  auto last_status = started;
  std::string stop_reason;
  while (stop_reason.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = Clock::now();
    if (service::stop_requested()) stop_reason = "signal";
    if (o.max_duration_s > 0 && std::chrono::duration<double>(now - started).count() >= o.max_duration_s)
      stop_reason = "max duration";
    if (std::chrono::duration<double>(now - last_status).count() >= o.status_interval_s) {
      last_status = now;
      const auto s = server.stats();
      spdlog::info("{} client(s), {} channel(s); {} samples from DDS, {} sent, {} dropped for slow clients", s.clients,
                   streams.advertised(), streams.samples(), s.messages_sent, s.messages_dropped);
    }
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_STOPPING, stop_reason);
  const auto s = server.stats();
  spdlog::info("stopped ({}): {} samples from DDS; {} connection(s), {} messages sent, {} dropped; {} client "
               "message(s) published, {} refused, {} malformed",
               stop_reason, streams.samples(), s.connections, s.messages_sent, s.messages_dropped, (steering ? steering->published() : 0),
               s.client_refused, s.protocol_errors);
  if (!o.stats_path.empty()) {
    std::ofstream(o.stats_path) << "{\"samples\": " << streams.samples() << ", \"connections\": " << s.connections
                                << ", \"messages_sent\": " << s.messages_sent
                                << ", \"messages_dropped\": " << s.messages_dropped
                                << ", \"client_published\": " << (steering ? steering->published() : 0)
                                << ", \"client_refused\": " << s.client_refused
                                << ", \"protocol_errors\": " << s.protocol_errors << "}\n";
  }
  heartbeat.set_state(trustfly_SERVICE_STATE_FINISHED, stop_reason);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-viewer: live view of a trustfly flight for Foxglove (WebSocket) and the browser",
               "trustfly-viewer"};
  ViewerOptions o;
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(tf::service::dds_domain_id())->capture_default_str();
  app.add_option("--dds-config", o.dds_config,
                 "Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or built-in loopback");
  app.add_option("--log-level", o.log_level, "log level: " + tf::core::log_level_names())->capture_default_str();
  app.add_option("--address", o.address,
                 "address to listen on; anything but loopback exposes the flight to the network (a warning)")
      ->capture_default_str();
  app.add_option("--port", o.port, "TCP port of the WebSocket and the page (0: any free port)")->capture_default_str();
  app.add_option("--port-file", o.port_file, "write the port listened on to this file once listening");
  app.add_flag("--allow-publish", o.allow_publish,
               "let clients publish setpoints and the ground-effect model (capability clientPublish)");
  app.add_option("--queue-depth", o.queue_depth, "samples kept per channel for a client that reads slowly")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--vehicle-id", o.vehicle_id, "heartbeat vehicle id; the default vehicle_id of published messages")
      ->capture_default_str();
  app.add_option("--max-duration", o.max_duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)");
  app.add_option("--status-interval", o.status_interval_s, "log client and sample counts this often, s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--stats", o.stats_path, "write the counts as JSON to this file when stopping");
  app.add_option("--scenario", o.scenario, "accepted from trustfly up; not needed");
  app.add_option("--mode", o.mode, "accepted from trustfly up; not needed")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--seed", o.seed, "accepted from trustfly up; not needed");
  app.add_option("--duration", o.duration_s, "accepted from trustfly up; not needed");
  app.add_option("--peer-timeout", o.peer_timeout_s, "accepted from trustfly up; not needed");
  CLI11_PARSE(app, argc, argv);
  tf::core::init_logging("viewer", o.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("viewer", [&] { return run(o); });
}
