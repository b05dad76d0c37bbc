# Shared by the service executables: options, heartbeat, stop handling, lockstep waits.
add_library(trustfly_service STATIC src/service_runtime.cpp src/listener_steps.cpp src/node.cpp src/peer_waits.cpp src/security_options.cpp)
target_include_directories(trustfly_service PUBLIC include)
target_link_libraries(trustfly_service PUBLIC trustfly::dds trustfly::bridge trustfly::sim trustfly::scenario trustfly::core CLI11::CLI11
                      PRIVATE trustfly::security spdlog::spdlog)
trustfly_warnings(trustfly_service)
add_library(trustfly::service ALIAS trustfly_service)

# Shared by every writer of trustfly MCAP logs (the logger, `trustfly sim --out`) and by
# the controller service: channel/schema registration, controller-side messages, run logs.
add_library(trustfly_recording STATIC src/mcap_channels.cpp src/step_messages.cpp src/run_log.cpp src/run_log_reader.cpp)
target_include_directories(trustfly_recording PUBLIC include)
target_link_libraries(trustfly_recording PUBLIC trustfly::dds trustfly::bridge trustfly::sim trustfly::scenario trustfly::mcap trustfly::idl_text)
trustfly_warnings(trustfly_recording)
add_library(trustfly::recording ALIAS trustfly_recording)

# The parse-and-run tail of the command-line executables' main() (trustfly, trustfly-pinn).
add_library(trustfly_cli STATIC src/cli_main.cpp)
target_include_directories(trustfly_cli PUBLIC include)
target_link_libraries(trustfly_cli PUBLIC CLI11::CLI11)
trustfly_warnings(trustfly_cli)
add_library(trustfly::cli ALIAS trustfly_cli)
