# Unit tests of trustfly::fnn: backprop against finite differences and an independent
# forward pass, LM on known functions, early stopping on noise, the model file codec.
trustfly_test(NAME fnn_test
  SOURCES
    cascade_network_test.cpp
    min_max_scaler_test.cpp
    lm_training_test.cpp
    model_file_test.cpp
  DEPS trustfly::fnn
  LABELS unit)
# Separate binary: it replaces the global allocation functions to count heap use.
trustfly_test(NAME fnn_alloc_test
  SOURCES allocation_test.cpp
  DEPS trustfly::fnn trustfly::sim
  LABELS unit)
# Offline training from a log: dataset (labels identical to the ESN's), errors, and the
# fnn controller loading a model. Uses the CLI's log reader sources directly.
set(cli_dir ${PROJECT_SOURCE_DIR}/services/trustfly)
trustfly_test(NAME fnn_train_test
  SOURCES model_train_test.cpp ${cli_dir}/residual_dataset.cpp
  DEPS trustfly::fnn trustfly::scenario trustfly::sim trustfly::mcap trustfly::dds trustfly::bridge
       trustfly::runlog  # the run-log writer and reader
  LABELS unit
  TIMEOUT 600)
target_include_directories(fnn_train_test PRIVATE ${cli_dir})
# The CLI end to end (record, train, fly, refuse a non-model file).
add_test(NAME fnn_model_cli_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/model_cli_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(fnn_model_cli_test PROPERTIES TIMEOUT 600 LABELS unit)
# The frozen-readout ESN (`esn-offline`) through the CLI: train, fly, refuse a foreign file.
add_test(NAME esn_offline_cli_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/esn_offline_cli_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(esn_offline_cli_test PROPERTIES TIMEOUT 600 LABELS unit)
