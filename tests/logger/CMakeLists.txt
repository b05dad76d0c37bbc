# When trustfly-logger stops recording (services/logger/run_end.hpp), without DDS.
trustfly_test(NAME logger_run_end_test SOURCES run_end_test.cpp DEPS trustfly::logger_core)
