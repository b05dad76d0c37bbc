# trustfly::fnn: the offline residual model of thesis 5.6.4 (the FNN baseline): a
# cascade-forward network (MATLAB cascadeforwardnet) with mapminmax normalisation,
# Levenberg-Marquardt training with early stopping (Ceres Solver), a versioned model
# file, and allocation-free inference. Pure math plus the model file codec; no DDS.
trustfly_library(NAME fnn
  SOURCES
    src/cascade_network.cpp
    src/min_max_scaler.cpp
    src/lm_training.cpp
    src/model_file.cpp
    src/predictor.cpp
  DEPS trustfly::params Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres)
