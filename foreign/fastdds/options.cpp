#include "options.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>

namespace tf::foreign {
namespace {

constexpr const char* kUsage = R"(usage: trustfly-fastdds-peer [options]
A Fast DDS participant that checks trustfly's vehicle state and flies waypoints through
trustfly/reference/setpoint.
  --domain N              DDS domain id (default 0)
  --profile FILE          Fast DDS XML profiles file (e.g. a UDPv4 transport with an interface whitelist)
  --profile-name NAME     participant profile in FILE (default trustfly_foreign)
  --interface-address A   instead of a profile: UDPv4 on this address only, no built-in transports
  --state true|measured   which state topic to check and fly on (default true)
  --waypoints "x,y,z;..." NED waypoints in m (default "0,0,-1.5;1.5,0,-1.5;1.5,1.5,-2")
  --tolerance M           reached when within M metres (default 0.2)
  --speed V               peak speed of each leg, m/s (default 1.0)
  --publish-period S      simulation seconds between setpoints (default 0.01)
  --timeout S             wall seconds for the whole mission (default 120)
  --state-timeout S       wall seconds without a state before giving up (default 10)
  --no-controller-ack     do not wait for the controller's external_reference_active
  --security DIR          join a secured domain with an identity of DIR (`trustfly security init`)
  --identity NAME         that identity (an operator's, e.g. `--operators NAME` of security init)
  --fastdds-log LEVEL     Fast DDS's own log: error (default), warning, info (e.g. to see why a
                          secured endpoint does not match)
)";

double number(std::string_view flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v == v)) throw std::invalid_argument(std::string(flag) + ": '" + text + "' is not a number");
  return v;
}

double positive(std::string_view flag, const std::string& text) {
  const double v = number(flag, text);
  if (!(v > 0)) throw std::invalid_argument(std::string(flag) + ": expected a positive number, got " + text);
  return v;
}

}  // namespace

std::vector<Vec3> default_waypoints() { return {{0.0, 0.0, -1.5}, {1.5, 0.0, -1.5}, {1.5, 1.5, -2.0}}; }

std::optional<PeerOptions> parse_options(int argc, char** argv) {
  PeerOptions o;
  o.mission.waypoints_ned_m = default_waypoints();
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(flag) + ": expected a value");
      return argv[++i];
    };
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      return std::nullopt;
    } else if (flag == "--domain") {
      const double d = number(flag, value());
      if (d < 0 || d > 232 || d != static_cast<double>(static_cast<std::uint32_t>(d)))
        throw std::invalid_argument("--domain: expected an integer in [0, 232]");
      o.domain_id = static_cast<std::uint32_t>(d);
    } else if (flag == "--profile") {
      o.profile_file = value();
    } else if (flag == "--profile-name") {
      o.profile_name = value();
    } else if (flag == "--interface-address") {
      o.interface_address = value();
    } else if (flag == "--state") {
      o.state_source = value();
      if (o.state_source != "true" && o.state_source != "measured")
        throw std::invalid_argument("--state: expected 'true' or 'measured', got '" + o.state_source + "'");
    } else if (flag == "--waypoints") {
      o.mission.waypoints_ned_m = parse_waypoints(value());
    } else if (flag == "--tolerance") {
      o.mission.tolerance_m = positive(flag, value());
    } else if (flag == "--speed") {
      o.mission.cruise_speed_mps = positive(flag, value());
    } else if (flag == "--publish-period") {
      o.publish_period_s = positive(flag, value());
    } else if (flag == "--timeout") {
      o.timeout_s = positive(flag, value());
    } else if (flag == "--state-timeout") {
      o.state_timeout_s = positive(flag, value());
    } else if (flag == "--no-controller-ack") {
      o.require_controller_ack = false;
    } else if (flag == "--security") {
      o.security.dir = value();
    } else if (flag == "--identity") {
      o.security.identity = value();
    } else if (flag == "--fastdds-log") {
      o.fastdds_log = value();
      if (o.fastdds_log != "error" && o.fastdds_log != "warning" && o.fastdds_log != "info")
        throw std::invalid_argument("--fastdds-log: expected error, warning or info, got '" + o.fastdds_log + "'");
    } else {
      throw std::invalid_argument("unknown option '" + std::string(flag) + "' (see --help)");
    }
  }
  if (!o.security.identity.empty() && !o.security.enabled())
    throw std::invalid_argument("--identity: only with --security DIR");
  o.mission.validate();
  return o;
}

}  // namespace tf::foreign
