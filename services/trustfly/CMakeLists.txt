add_executable(trustfly main.cpp cmd_topics.cpp cmd_sim.cpp cmd_log.cpp)
target_link_libraries(trustfly PRIVATE trustfly::core trustfly::dds trustfly::idl_text trustfly::scenario trustfly::mcap CLI11::CLI11)
trustfly_warnings(trustfly)
install(TARGETS trustfly RUNTIME DESTINATION bin)
