# FNN baseline figures: LM training time on a scenario-B flight, and inference per
# control step (p50/p99) against the ESN compensator step measured in the same run.
add_executable(bench_fnn bench_fnn.cpp)
target_link_libraries(bench_fnn PRIVATE trustfly::fnn trustfly::esn trustfly::scenario trustfly::sim)
trustfly_warnings(bench_fnn)
