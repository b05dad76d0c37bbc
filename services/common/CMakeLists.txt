# Shared by the service executables: options, heartbeat, stop handling, lockstep waits.
add_library(trustfly_service STATIC src/service_runtime.cpp src/listener_steps.cpp src/node.cpp src/peer_waits.cpp src/security_options.cpp)
target_include_directories(trustfly_service PUBLIC include)
target_link_libraries(trustfly_service PUBLIC trustfly::dds trustfly::bridge trustfly::sim trustfly::scenario trustfly::core CLI11::CLI11
                      PRIVATE trustfly::security spdlog::spdlog)
trustfly_warnings(trustfly_service)
add_library(trustfly::service ALIAS trustfly_service)

# The services' names for libs/runlog (run logs, MCAP channels) and libs/bridge's
# controller-side messages (forwarding headers, so the services' includes stay).
add_library(trustfly_recording INTERFACE)
target_include_directories(trustfly_recording INTERFACE include)
target_link_libraries(trustfly_recording INTERFACE trustfly::runlog trustfly::bridge)
add_library(trustfly::recording ALIAS trustfly_recording)

# The parse-and-run tail of the command-line executables' main() (trustfly, trustfly-pinn).
add_library(trustfly_cli STATIC src/cli_main.cpp)
target_include_directories(trustfly_cli PUBLIC include)
target_link_libraries(trustfly_cli PUBLIC CLI11::CLI11)
trustfly_warnings(trustfly_cli)
add_library(trustfly::cli ALIAS trustfly_cli)
