# trustfly-logger: records trustfly topics as raw CDR into an indexed MCAP file.
# The recorder and the rules of when a recording ends, apart from main() so that tests
# link them (tests/logger).
add_library(trustfly_logger_core STATIC recorder.cpp topic_filter.cpp run_end.cpp status_report.cpp)
target_include_directories(trustfly_logger_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trustfly_logger_core PUBLIC trustfly::service trustfly::recording trustfly::mcap trustfly::idl_text
                      PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json)
trustfly_warnings(trustfly_logger_core)
add_library(trustfly::logger_core ALIAS trustfly_logger_core)
add_executable(trustfly-logger main.cpp)
target_link_libraries(trustfly-logger PRIVATE trustfly::logger_core)
trustfly_warnings(trustfly-logger)
install(TARGETS trustfly-logger RUNTIME DESTINATION bin)
