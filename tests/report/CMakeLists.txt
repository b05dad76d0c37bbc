# `trustfly sim --out` MCAP logs and `trustfly report` (run the CLI as a user would).
trustfly_test(NAME sim_out_test SOURCES sim_out_test.cpp DEPS trustfly::recording trustfly::idl_text trustfly::mcap trustfly::dds nlohmann_json::nlohmann_json
              LABELS integration TIMEOUT 300)
add_dependencies(sim_out_test trustfly)

trustfly_test(NAME report_test SOURCES report_test.cpp LABELS integration TIMEOUT 300)
add_dependencies(report_test trustfly)

# Headless Chromium loads the report's index.html; skipped (77) only without chromium.
add_test(NAME report_browser_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(report_browser_test PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)

trustfly_test(NAME report_logger_test SOURCES report_logger_test.cpp DEPS trustfly::dds LABELS integration TIMEOUT 300)
add_dependencies(report_logger_test trustfly trustfly-logger trustfly-plant trustfly-disturbance trustfly-controller)

# A fleet's recording (`trustfly up`, two vehicles, one logger): the fleet report, --vehicle,
# and `trustfly replay --vehicle` into a fresh logger.
trustfly_test(NAME fleet_report_test SOURCES fleet_report_test.cpp DEPS trustfly::mcap trustfly::dds nlohmann_json::nlohmann_json
              LABELS integration TIMEOUT 300)
add_dependencies(fleet_report_test trustfly trustfly-logger trustfly-plant trustfly-disturbance trustfly-controller)

# Mistyped command-line values (negative seeds, domains past Cyclone's limit, durations <= 0).
trustfly_test(NAME cli_args_test SOURCES cli_args_test.cpp LABELS integration TIMEOUT 120)
add_dependencies(cli_args_test trustfly trustfly-plant)
