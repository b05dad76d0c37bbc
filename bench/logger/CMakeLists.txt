# Logger sustained rate against raw DDS throughput, in one command (not a test).
add_executable(bench_logger bench_logger.cpp)
target_link_libraries(bench_logger PRIVATE trustfly::dds trustfly::mcap)
target_compile_definitions(bench_logger PRIVATE TRUSTFLY_LOGGER_EXE="$<TARGET_FILE:trustfly-logger>")
add_dependencies(bench_logger trustfly-logger)
trustfly_warnings(bench_logger)
# What the MCAP writer keeps in memory per chunk (no DDS): the logger's growth per hour.
add_executable(bench_writer_memory bench_writer_memory.cpp)
target_link_libraries(bench_writer_memory PRIVATE trustfly::mcap)
trustfly_warnings(bench_writer_memory)
