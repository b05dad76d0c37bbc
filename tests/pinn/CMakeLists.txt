# libs/pinn: schedule, loss, CCE, linearised model, training (libtorch, CPU, seeded).
trustfly_test(NAME pinn_test SOURCES pinn_test.cpp DEPS trustfly::pinn LABELS pinn TIMEOUT 600)
# Reduced Table 3.3 pipeline (REDUCED: 30 % of D1, 20 epochs, 2 seeds); robust checks only.
trustfly_test(NAME pinn_reduced_grid_test SOURCES reduced_grid_test.cpp DEPS trustfly::pinn LABELS pinn TIMEOUT 900)
# The CLI end to end, every model of Table 3.2 on all three data sets (REDUCED, 30 % of
# each flight): the table, the per-seed CSV and the CCE plots must appear.
add_test(NAME pinn_reproduce_reduced_cli
  COMMAND ${CMAKE_COMMAND} -DTRUSTFLY=$<TARGET_FILE:trustfly> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reproduce-reduced -P ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_reduced.cmake)
set_tests_properties(pinn_reproduce_reduced_cli PROPERTIES LABELS pinn TIMEOUT 1500)
# trustfly must not link libtorch (the Ch. 3 commands run in trustfly-pinn), and
# `trustfly model train --kind pinn --help` must reach trustfly-pinn's own options.
add_test(NAME pinn_cli_separate_executable
  COMMAND ${CMAKE_COMMAND} -DTRUSTFLY=$<TARGET_FILE:trustfly> -DTRUSTFLY_PINN=$<TARGET_FILE:trustfly-pinn>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/separate_executable.cmake)
set_tests_properties(pinn_cli_separate_executable PROPERTIES LABELS pinn TIMEOUT 120)
