# Controller updates per second in one process (goal: >= 1e6/s for the adaptive law).
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE trustfly::control trustfly::trajectory trustfly::dynamics
                                            trustfly::math benchmark::benchmark)
trustfly_warnings(bench_control)
