trustfly_test(NAME mcap_test SOURCES mcap_roundtrip_test.cpp mcap_errors_test.cpp mcap_recover_test.cpp mcap_metadata_test.cpp mcap_recover_metadata_test.cpp
              mcap_writer_memory_test.cpp
              DEPS trustfly::mcap)
trustfly_test(NAME mcap_fuzz_regression_test SOURCES mcap_fuzz_regression_test.cpp DEPS trustfly::mcap)  # inputs of tests/fuzz
target_sources(mcap_test PRIVATE mcap_log_time_order_test.cpp)  # replay's log-time merge
add_subdirectory(../fuzz fuzz)  # the MCAP reader fuzz test (clang + libFuzzer, label fuzz; tests/fuzz)
