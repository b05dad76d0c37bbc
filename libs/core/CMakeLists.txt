# Process-level utilities shared by every executable: logging, version, wall clock, JSON output.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
trustfly_library(NAME core
  SOURCES src/logging.cpp src/json_text.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  DEPS spdlog::spdlog nlohmann_json::nlohmann_json)
