add_executable(trustfly main.cpp cmd_topics.cpp cmd_sim.cpp cmd_up.cpp cmd_status.cpp supervisor.cpp run_monitor.cpp)
target_link_libraries(trustfly PRIVATE trustfly::core trustfly::dds trustfly::idl_text trustfly::scenario trustfly::deploy trustfly::bridge CLI11::CLI11)
trustfly_warnings(trustfly)
install(TARGETS trustfly RUNTIME DESTINATION bin)
target_sources(trustfly PRIVATE cmd_log.cpp)  # trustfly log info|recover
target_link_libraries(trustfly PRIVATE trustfly::mcap)
target_sources(trustfly PRIVATE cmd_dataset.cpp dataset_log.cpp)  # trustfly dataset (Ch. 3 data sets)
target_link_libraries(trustfly PRIVATE trustfly::dataset)
