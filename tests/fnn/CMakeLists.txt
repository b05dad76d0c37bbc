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
  DEPS trustfly::fnn
  LABELS unit)
