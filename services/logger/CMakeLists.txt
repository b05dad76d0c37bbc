# trustfly-logger: records trustfly topics as raw CDR into an indexed MCAP file.
add_executable(trustfly-logger main.cpp recorder.cpp topic_filter.cpp cdr_peek.cpp)
target_link_libraries(trustfly-logger PRIVATE trustfly::service trustfly::recording trustfly::mcap trustfly::idl_text)
trustfly_warnings(trustfly-logger)
install(TARGETS trustfly-logger RUNTIME DESTINATION bin)
