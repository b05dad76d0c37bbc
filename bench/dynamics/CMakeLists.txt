# Plant throughput: physics steps per second on one core (goal >= 1e6 with motors and drag on).
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE trustfly::dynamics benchmark::benchmark)
trustfly_warnings(bench_dynamics)
