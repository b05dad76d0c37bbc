# Estimator step cost: ns per IMU tick, and the share of a control period it takes.
add_executable(bench_estimation bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE trustfly::estimation trustfly::sensors benchmark::benchmark)
trustfly_warnings(bench_estimation)
