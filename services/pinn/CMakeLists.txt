# trustfly-pinn: `model train --kind dnn|pinn` and `reproduce table-3.3` (thesis Ch. 3),
# the only executable besides tests/benchmarks that links libtorch (through
# trustfly::pinn). `trustfly` execs it from its own directory or, in the build tree,
# from build/services/pinn.
add_executable(trustfly-pinn main.cpp model_train_torch.cpp reproduce_table_3_3.cpp cce_plot.cpp)
target_link_libraries(trustfly-pinn PRIVATE trustfly::core trustfly::pinn trustfly::dataset trustfly::scenario CLI11::CLI11)
target_link_libraries(trustfly-pinn PRIVATE trustfly::cli)  # main(): parse and run (services/common)
trustfly_warnings(trustfly-pinn)
install(TARGETS trustfly-pinn RUNTIME DESTINATION bin)
