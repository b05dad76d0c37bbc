# Controller updates per second in one process (goal: >= 1e6/s for the adaptive law).
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE trustfly::control trustfly::trajectory trustfly::dynamics
                                            trustfly::math benchmark::benchmark)
trustfly_warnings(bench_control)
# Cost of checking an external setpoint per step, against a control step.
add_executable(bench_setpoint bench_setpoint.cpp)
target_link_libraries(bench_setpoint PRIVATE trustfly::sim trustfly::bridge benchmark::benchmark)
trustfly_warnings(bench_setpoint)
