# Replay rate against raw DDS throughput, in one command (not a test).
add_executable(bench_replay bench_replay.cpp)
target_link_libraries(bench_replay PRIVATE trustfly::dds trustfly::mcap trustfly::idl_text)
target_compile_definitions(bench_replay PRIVATE TRUSTFLY_EXE="$<TARGET_FILE:trustfly>")
add_dependencies(bench_replay trustfly)
trustfly_warnings(bench_replay)
