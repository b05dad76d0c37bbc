#pragma once
// Command line of trustfly-fastdds-peer (plain argv parsing: the program depends on
// nothing but Fast DDS and the IDL).
#include <cstdint>
#include <optional>
#include <string>

#include "mission.hpp"
#include "security.hpp"

namespace tf::foreign {

struct PeerOptions {
  std::uint32_t domain_id = 0;
  std::string profile_file;                  ///< Fast DDS XML profiles file
  std::string profile_name = "trustfly_foreign";  ///< participant profile in it
  std::string interface_address;             ///< alternative: UDPv4 on this address only
  std::string state_source = "true";         ///< "true" or "measured"
  MissionParams mission;
  double publish_period_s = 0.01;            ///< simulation time between setpoints
  double timeout_s = 120.0;                  ///< wall time for the whole mission
  double state_timeout_s = 10.0;             ///< wall time without a state, once started
  bool require_controller_ack = true;        ///< wait for external_reference_active
  PeerSecurity security;                     ///< --security DIR --identity NAME
  std::string fastdds_log = "error";         ///< Fast DDS log verbosity: error, warning, info
};

/// The default mission: take off to 1.5 m, 1.5 m north, then 1.5 m east and 0.5 m up.
std::vector<Vec3> default_waypoints();

/// Parses the command line; nullopt after printing --help. Throws std::invalid_argument.
std::optional<PeerOptions> parse_options(int argc, char** argv);

}  // namespace tf::foreign
