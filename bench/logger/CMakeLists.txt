# Logger sustained rate against raw DDS throughput, in one command (not a test).
add_executable(bench_logger bench_logger.cpp)
target_link_libraries(bench_logger PRIVATE trustfly::dds trustfly::mcap)
target_compile_definitions(bench_logger PRIVATE TRUSTFLY_LOGGER_EXE="$<TARGET_FILE:trustfly-logger>")
add_dependencies(bench_logger trustfly-logger)
trustfly_warnings(bench_logger)
