#include "tf/core/logging.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include <spdlog/sinks/stdout_sinks.h>

namespace tf::core {
namespace {
constexpr std::array<std::pair<std::string_view, spdlog::level::level_enum>, 7> kLevels{{
    {"trace", spdlog::level::trace},
    {"debug", spdlog::level::debug},
    {"info", spdlog::level::info},
    {"warn", spdlog::level::warn},
    {"error", spdlog::level::err},
    {"critical", spdlog::level::critical},
    {"off", spdlog::level::off},
}};
}  // namespace

std::string log_level_names() {
  std::string names;
  for (const auto& [name, level] : kLevels) names += (names.empty() ? "" : "|") + std::string(name);
  return names;
}

spdlog::level::level_enum parse_log_level(std::string_view text) {
  for (const auto& [name, level] : kLevels) {
    if (name == text) return level;
  }
  throw std::invalid_argument("log level '" + std::string(text) + "' is not one of " + log_level_names());
}

void init_logging(std::string_view service_name, std::string_view level) {
  const auto parsed = parse_log_level(level);
  // stderr keeps stdout free for results (tables, JSON) that scripts read.
  auto logger = std::make_shared<spdlog::logger>(std::string(service_name),
                                                 std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%f %l [%n] %v");
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(std::move(logger));
}

}  // namespace tf::core
