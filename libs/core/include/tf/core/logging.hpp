#pragma once
// One logging set-up for every trustfly executable: one line per event, ISO time,
// level, and the service name in every line, e.g.
//   2026-12-12T04:30:00.123456 info [plant] step 1000 t=20.000 s
#include <string>
#include <string_view>

#include <spdlog/spdlog.h>

namespace tf::core {

/// Parses "trace|debug|info|warn|error|critical|off"; throws std::invalid_argument
/// naming the accepted values.
spdlog::level::level_enum parse_log_level(std::string_view text);

/// Makes the default spdlog logger write to stderr with the service name in each line.
void init_logging(std::string_view service_name, std::string_view level = "info");

/// The accepted level names, for --help texts.
std::string log_level_names();

}  // namespace tf::core
