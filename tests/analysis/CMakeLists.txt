# Post-hoc analysis (thesis 5.5): the log -> FlightLog decoding and the reservoir replay
# against what the controller computed in flight, and `trustfly analyze` end to end on a
# log written from an embedded esn flight (esn_flight_log.cpp, until `trustfly sim --out`
# writes MCAP).
add_library(trustfly_test_esn_flight_log STATIC esn_flight_log.cpp)
target_include_directories(trustfly_test_esn_flight_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trustfly_test_esn_flight_log PUBLIC trustfly::sim trustfly::dds trustfly::bridge
                      trustfly::mcap trustfly::idl_text trustfly::esn
                      trustfly::runlog)  # the logger's channels and the snapshot message
trustfly_warnings(trustfly_test_esn_flight_log)

# A log for manual runs and the docs: write_esn_flight_log SCENARIO OUT.mcap [RUN_SEED] [DURATION_S]
add_executable(write_esn_flight_log write_esn_flight_log.cpp)
target_link_libraries(write_esn_flight_log PRIVATE trustfly_test_esn_flight_log trustfly::scenario)
trustfly_warnings(write_esn_flight_log)

trustfly_test(NAME analysis_test
  SOURCES replay_test.cpp wind_test.cpp wind_neighbours_test.cpp esp_settling_test.cpp
  DEPS trustfly_test_esn_flight_log trustfly::analysis trustfly::scenario trustfly::runlog
  TIMEOUT 300)

trustfly_test(NAME analyze_cli_test
  SOURCES analyze_cli_test.cpp
  DEPS trustfly_test_esn_flight_log trustfly::analysis trustfly::scenario
  LABELS cli
  TIMEOUT 600)
add_dependencies(analyze_cli_test trustfly write_esn_flight_log)
