# Shared by the service executables: options, heartbeat, stop handling, lockstep waits.
add_library(trustfly_service STATIC src/service_runtime.cpp)
target_include_directories(trustfly_service PUBLIC include)
target_link_libraries(trustfly_service PUBLIC trustfly::dds trustfly::bridge trustfly::scenario trustfly::core CLI11::CLI11)
trustfly_warnings(trustfly_service)
add_library(trustfly::service ALIAS trustfly_service)
