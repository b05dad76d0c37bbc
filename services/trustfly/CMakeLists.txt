add_executable(trustfly main.cpp cmd_topics.cpp cmd_sim.cpp sim_fleet.cpp cmd_status.cpp)
target_sources(trustfly PRIVATE cmd_up.cpp up_setup.cpp up_run.cpp up_summary.cpp run_monitor.cpp)  # trustfly up
target_link_libraries(trustfly PRIVATE trustfly::launch)
target_link_libraries(trustfly PRIVATE trustfly::core trustfly::dds trustfly::idl_text trustfly::scenario trustfly::deploy trustfly::bridge CLI11::CLI11)
trustfly_warnings(trustfly)
target_sources(trustfly PRIVATE cmd_replay.cpp replay_plan.cpp replay_player.cpp)  # trustfly replay
install(TARGETS trustfly RUNTIME DESTINATION bin)
target_sources(trustfly PRIVATE cmd_log.cpp)  # trustfly log info|recover
target_link_libraries(trustfly PRIVATE trustfly::mcap)
target_link_libraries(trustfly PRIVATE trustfly::runlog)  # sim --out, dataset, report, analyze, model train
target_sources(trustfly PRIVATE cmd_report.cpp)  # trustfly report
target_link_libraries(trustfly PRIVATE trustfly::report)
target_sources(trustfly PRIVATE cmd_analyze.cpp)  # trustfly analyze
target_link_libraries(trustfly PRIVATE trustfly::analysis trustfly::tsne)
target_sources(trustfly PRIVATE cmd_model.cpp model_train_fnn.cpp model_train_esn.cpp residual_dataset.cpp)  # trustfly model train
target_link_libraries(trustfly PRIVATE trustfly::fnn)
target_sources(trustfly PRIVATE cmd_dataset.cpp)  # trustfly dataset (Ch. 3 data sets)
target_link_libraries(trustfly PRIVATE trustfly::dataset)
# trustfly model train --kind dnn|pinn, trustfly reproduce table-3.3 (Ch. 3): exec
# trustfly-pinn (services/pinn), so trustfly does not link libtorch
target_sources(trustfly PRIVATE cmd_reproduce.cpp pinn_exec.cpp exec_program.cpp)
target_link_libraries(trustfly PRIVATE trustfly::cli)  # main(): parse and run (services/common)
target_link_libraries(trustfly PRIVATE trustfly::service)  # up: the lockstep streams' QoS for its state reader
target_sources(trustfly PRIVATE cmd_view.cpp)  # trustfly view: execs trustfly-viewer (services/viewer)
target_sources(trustfly PRIVATE cmd_security.cpp)  # trustfly security init|check (DDS Security material)
target_link_libraries(trustfly PRIVATE trustfly::security)
