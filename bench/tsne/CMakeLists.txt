# t-SNE time for the readout history of a 50 s flight (thesis Fig. 5.7 input: 2500 x
# 6 (N_l N_r + 1) weights at 50 Hz): exact vs Barnes-Hut in the same command, and the
# per-layer reservoir-state embeddings. The flight comes from the test log writer
# (tests/analysis), so this benchmark needs TRUSTFLY_BUILD_TESTS.
if(NOT TARGET trustfly_test_esn_flight_log)
  message(STATUS "bench_tsne skipped: it needs the test log writer (TRUSTFLY_BUILD_TESTS=ON)")
  return()
endif()
add_executable(bench_tsne bench_tsne.cpp)
target_link_libraries(bench_tsne PRIVATE trustfly::tsne trustfly::analysis trustfly::scenario trustfly_test_esn_flight_log)
trustfly_warnings(bench_tsne)
