# Process-level utilities shared by every executable: logging, version, wall clock.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
trustfly_library(NAME core
  SOURCES src/logging.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  DEPS spdlog::spdlog)
