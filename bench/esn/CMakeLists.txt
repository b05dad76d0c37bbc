# Learner step time (reservoir update + buffer + exact retrain) against reservoir size
# and window; goals: Table 5.1 with N_b = 20 at most 20 us median, 1000 units with a
# 200-sample window at most 1 ms (retrained every step at 1 kHz).
add_executable(bench_esn bench_esn.cpp)
target_link_libraries(bench_esn PRIVATE trustfly::esn benchmark::benchmark)
trustfly_warnings(bench_esn)
