# The Foxglove WebSocket protocol library: messages, per-client queues, and the server
# against a real WebSocket client (Boost.Beast) over loopback.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
trustfly_test(NAME foxglove_ws_test SOURCES protocol_test.cpp outbound_queue_test.cpp server_test.cpp
              DEPS trustfly::foxglove_ws Boost::headers nlohmann_json::nlohmann_json TIMEOUT 120)
# The viewer's checks of what clients publish (services/viewer/steering.cpp).
trustfly_test(NAME viewer_steering_test SOURCES steering_test.cpp DEPS trustfly::viewer_steering)
# The shipped Foxglove layout names only our topics and their fields.
trustfly_test(NAME foxglove_layout_test SOURCES layout_test.cpp DEPS trustfly::dds trustfly::idl_text nlohmann_json::nlohmann_json)
