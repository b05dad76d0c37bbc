# The Foxglove WebSocket protocol (foxglove.websocket.v1) and a server for it over
# Boost.Beast: framing, JSON messages, per-client bounded queues. No DDS; the viewer
# service (services/viewer) feeds it raw CDR samples.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
trustfly_library(NAME foxglove_ws
  SOURCES src/protocol.cpp src/outbound_queue.cpp src/server.cpp
  DEPS Threads::Threads
  PRIVATE_DEPS Boost::headers nlohmann_json::nlohmann_json spdlog::spdlog)
